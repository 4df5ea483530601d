// Signs as glTF 2.0 (issue 16; docs/output.md, "glTF"), the format every 3D
// tool and web viewer reads:
//  - one node per skeleton bone, named like the bone, in the model's order
//    (node i is bone i), each translated from its parent's joint to its own
//    at rest, in metres, with no rotation at rest: the bind pose is the rest
//    pose, every joint frame aligned with the world (+Y up, +Z forward, +X
//    the signer's left, which are glTF's own axes: the signer faces +Z);
//  - a skin over those nodes (inverse bind matrices: the rest translations
//    undone) and one skinned mesh, the body (gltf_body.h), on a node of its
//    own at the scene's root, as glTF asks of skinned meshes;
//  - per sign one animation named like the sign: a rotation channel per
//    bone (the bone's rotation relative to rest in its parent's rest-aligned
//    frame, as the BVH's, quaternions kept on one hemisphere from frame to
//    frame) and the root bone's translation, sampled LINEAR at the
//    animation's frames (1/fps apart); its `extras` give the frame rate and
//    the key postures (number, start and hold in seconds) as markers.
// `.gltf` embeds the buffer as a base64 data: URI (one self-contained
// file); `.glb` is the binary container of the same document.
#pragma once

#include <string>
#include <vector>

#include "backend/animation/animation.h"
#include "backend/skeleton/model.h"

namespace zebc::animation {

struct GltfKeyPosture {
  double start_s = 0;  // when it is reached
  double hold_s = 0;   // how long it holds
};

struct GltfSign {
  std::string name;
  const Animation* animation = nullptr;
  std::vector<GltfKeyPosture> key_postures;
};

struct GltfOptions {
  std::string generator = "zebc";  // asset.generator
};

// The document as JSON text, the buffer embedded. Throws
// std::invalid_argument for no sign, a sign without frames, or a body the
// format's indices cannot hold.
std::string write_gltf(const skeleton::Model& model, const std::vector<GltfSign>& signs, const GltfOptions& options = {});

// The same document as a GLB file (bytes).
std::string write_glb(const skeleton::Model& model, const std::vector<GltfSign>& signs, const GltfOptions& options = {});

}  // namespace zebc::animation
