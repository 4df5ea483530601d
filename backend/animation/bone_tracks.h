// An animation as the rigid motion of each bone, for the players that
// animate a bone hierarchy (glTF, the HTML viewer): per frame, each bone's
// rotation relative to rest in its parent's rest-aligned frame (the BVH's
// convention: at rest every joint frame is aligned with the world), and
// the root joint's world position. Quaternions are kept on one hemisphere
// from frame to frame, so that interpolating two frames takes the short way.
#pragma once

#include <vector>

#include "backend/animation/animation.h"
#include "backend/skeleton/model.h"

namespace zebc::animation {

struct BoneTracks {
  // rotations[bone]: x, y, z, w per frame (glTF's order).
  skeleton::PerBone<std::vector<float>> rotations;
  // The root joint's world position per frame (x, y, z), in metres.
  std::vector<float> root_path;
};

BoneTracks bone_tracks(const skeleton::Model& model, const Animation& animation);

// Each bone's joint at rest relative to its parent's (the root's: its world
// position), in metres.
skeleton::PerBone<Eigen::Vector3d> rest_offsets(const skeleton::Model& model);

}  // namespace zebc::animation
