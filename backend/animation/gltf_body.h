// The signer's body as one skinned glTF mesh (docs/output.md, "glTF"): each
// collision capsule of the model (the torso's six, the neck, the head, the
// upper arms, forearms and palms: solver/collision.h), the collarbones
// (2 cm thick, drawn only) and each finger and thumb phalanx, drawn as an
// octagonal prism with a rounded cap at each end, bound rigidly to its
// bone, and a face (two dark eyes and a nose at the
// sites EYE and NO) so that the head shows where it looks. At rest, in metres, in the model's world
// axes (+Y up, +Z forward, +X the signer's left: glTF's own). Faces are flat
// (every face has its own vertices and normal); the vertex colours say the
// side, as the SVG sheets do (the right blue, the left orange, the spine and
// head grey). A skeleton without those capsules has each of its bones drawn
// as a phalanx to its children's joints and its own end; the mesh is empty
// only for a skeleton of one bone without length.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "backend/skeleton/model.h"

namespace zebc::animation {

// One part of the body: the capsule from `a` to `b` (a == b: a sphere) of
// `radius`, rigidly bound to `bone`; at rest, in thesis units, world axes.
struct BodyPart {
  skeleton::BoneId bone;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0;
  Eigen::Vector3d color = Eigen::Vector3d::Zero();  // linear RGB, 0..1
};

struct BodyMesh {
  std::vector<float> positions, normals, colors;  // 3 per vertex
  std::vector<std::uint8_t> joints;               // 4 per vertex: the bone, then 0s
  std::vector<float> weights;                     // 4 per vertex: 1, 0, 0, 0
  std::vector<std::uint16_t> indices;             // 3 per triangle
};

// The radius of a finger or thumb phalanx (thesis units; docs/skeleton.md:
// 0.10-0.13).
inline constexpr double kPhalanxRadius = 0.11;

// The parts the body is drawn with (the list above), in drawing order.
std::vector<BodyPart> body_parts(const skeleton::Model& model);

// The parts as one mesh of flat-shaded prisms, in metres. Throws std::invalid_argument when the model has more bones than a byte of
// JOINTS_0 can index (256) or the mesh more vertices than 16-bit indices.
BodyMesh body_mesh(const skeleton::Model& model);

}  // namespace zebc::animation
