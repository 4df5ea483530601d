// Forward kinematics over a BVH document: the local rotation a joint's
// channels describe in one frame, and the world orientation and position of
// every joint. BVH convention: channels apply in file order as intrinsic
// rotations (`Zrotation Yrotation Xrotation` is Rz * Ry * Rx), and a joint's
// world transform is parent * translate(offset + position channels) * rotation.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "backend/bvh/bvh.h"

namespace zebc::bvh {

// The world orientation and position of every joint in one frame, indexed
// like `Bvh::joints`. Reusable across frames (no reallocation).
struct Pose {
  PerJoint<Eigen::Quaterniond> world_rotation;
  PerJoint<Eigen::Vector3d> world_position;
};

Eigen::Quaterniond local_rotation(const Bvh& doc, JointId joint, std::size_t frame);
Eigen::Vector3d local_translation(const Bvh& doc, JointId joint, std::size_t frame);

void forward_kinematics(const Bvh& doc, std::size_t frame, Pose& out);

// The joints and all their ancestors, as a mask over `doc.joints`.
std::vector<bool> with_ancestors(const Bvh& doc, const std::vector<JointId>& joints);
// Forward kinematics of the masked joints only (the mask must hold every
// masked joint's parent, as with_ancestors gives); others are left as they are.
void forward_kinematics(const Bvh& doc, std::size_t frame, Pose& out, const std::vector<bool>& mask);

// Writes `rotation` into the joint's rotation channels of one frame, as
// Euler angles in the joint's own channel order (the inverse of
// local_rotation). The joint needs three rotation channels about distinct
// axes; false (nothing written) otherwise.
bool set_local_rotation(Bvh& doc, JointId joint, std::size_t frame, const Eigen::Quaterniond& rotation);

// The rotation taking `descendant`'s frame to `ancestor`'s (the product of
// local rotations along the path), from the world orientations of a pose.
Eigen::Quaterniond relative_rotation(const Pose& pose, JointId ancestor, JointId descendant);

}  // namespace zebc::bvh
