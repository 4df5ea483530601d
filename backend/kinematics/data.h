// The mutable workspace of one solving thread (docs/architecture.md, "Data"): the
// posture and the frames forward kinematics caches from it. Built once from a
// model and reused: no algorithm allocates on it after construction, but for
// the first forward_kinematics, which sizes `computed`.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "backend/skeleton/model.h"

namespace zebc::kinematics {

using skeleton::Posture;

struct Data {
  explicit Data(const skeleton::Model& model);

  Posture posture;  // degrees, indexed by DofId; starts at the rest pose (all 0)

  // Filled by forward_kinematics, per bone: the world frame of its joint.
  skeleton::PerBone<Eigen::Quaterniond> joint_rotation;
  skeleton::PerBone<Eigen::Vector3d> joint_position;
  // Per DOF: its world rotation axis (unit, sign included) through the joint
  // of its bone, for the Jacobians.
  Eigen::Matrix3Xd dof_axis;

  // The posture the frames above were computed for (empty until the first
  // forward_kinematics), per bone whether the last call changed its frame
  // (recomputed it, or left it stale), and whether its frame is stale (left
  // out by a call restricted to some bones): what the incremental
  // forward_kinematics compares against.
  Posture computed;
  skeleton::PerBone<char> recomputed;
  skeleton::PerBone<char> stale;
};

}  // namespace zebc::kinematics
