#include "backend/kinematics/forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace zebc::kinematics {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

Eigen::Vector3d unit_axis(skeleton::Axis a) { return Eigen::Vector3d::Unit(static_cast<int>(a)); }

// A rotation of `degrees` about a unit coordinate axis, built directly.
Eigen::Quaterniond axis_rotation(skeleton::Axis a, double degrees) {
  const double half = 0.5 * degrees * kRadPerDeg;
  Eigen::Quaterniond q(std::cos(half), 0, 0, 0);
  q.vec()[static_cast<int>(a)] = std::sin(half);
  return q;
}
}  // namespace

Eigen::Quaterniond local_rotation(const Model& model, const Posture& posture, BoneId bone) {
  Eigen::Quaterniond q = model.bone_rest[bone];
  for (skeleton::DofId k : model.bone_dofs[bone]) {
    const skeleton::Dof& dof = model.dofs[k];
    q = q * axis_rotation(dof.axis, dof.sign * posture[k.index]);
  }
  return q;
}

namespace {
// One bone's frame from its parent's and its DOFs (data.posture).
void bone_frame(const Model& model, Data& data, BoneId b) {
  const BoneId p = model.bone_parent[b];
  Eigen::Quaterniond q;
  if (!p.valid()) {
    q = model.bone_rest[b];
    data.joint_position[b] = model.bone_offset[b];
  } else {
    q = data.joint_rotation[p] * model.bone_rest[b];
    data.joint_position[b] = data.joint_position[p] + data.joint_rotation[p] * model.bone_offset[b];
  }
  // Each DOF turns about its axis as carried by the rotations before it
  // (q_rest * qZ * qY * qX): record that world axis for the Jacobians.
  for (skeleton::DofId k : model.bone_dofs[b]) {
    const skeleton::Dof& dof = model.dofs[k];
    data.dof_axis.col(k.index) = q * (dof.sign * unit_axis(dof.axis));
    q = q * axis_rotation(dof.axis, dof.sign * data.posture[k.index]);
  }
  data.joint_rotation[b] = q.normalized();
}
}  // namespace

void forward_kinematics(const Model& model, Data& data) {
  for (BoneId b : model.bones()) bone_frame(model, data, b);
  data.computed = data.posture;
  std::fill(data.recomputed.begin(), data.recomputed.end(), 1);
  std::fill(data.stale.begin(), data.stale.end(), 0);
}

void forward_kinematics(const Model& model, Data& data, const Posture& posture) {
  static const skeleton::PerBone<char> all;
  forward_kinematics(model, data, posture, all);
}

void forward_kinematics(const Model& model, Data& data, const Posture& posture, const skeleton::PerBone<char>& bones) {
  if (posture.size() != model.dof_count() || data.joint_position.size() != model.bone_name.size() ||
      (!bones.empty() && bones.size() != model.bone_name.size())) {
    throw std::invalid_argument("forward_kinematics: the posture or the data was not made for this model");
  }
  data.posture = posture;
  if (data.computed.size() != posture.size()) {
    forward_kinematics(model, data);  // the first call: every bone
    return;
  }
  // Bones come parents first: a bone changes when one of its DOFs changed,
  // its parent changed, or it was stale.
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (BoneId b : model.bones()) {
    const BoneId parent = model.bone_parent[b];
    bool changed = data.stale[b] || (parent.valid() && data.recomputed[parent]);
    for (skeleton::DofId k : model.bone_dofs[b]) {
      if (changed) break;
      changed = !(posture[k.index] == data.computed[k.index]);
    }
    data.recomputed[b] = changed ? 1 : 0;
    if (!changed) continue;
    if (bones.empty() || bones[b]) {
      bone_frame(model, data, b);
      data.stale[b] = 0;
    } else if (!data.stale[b]) {
      data.stale[b] = 1;
      data.joint_rotation[b].coeffs().setConstant(kNaN);
      data.joint_position[b].setConstant(kNaN);
      for (skeleton::DofId k : model.bone_dofs[b]) data.dof_axis.col(k.index).setConstant(kNaN);
    }
  }
  data.computed = posture;
}

Eigen::Vector3d joint_position(const Data& data, BoneId bone) { return data.joint_position[bone]; }
Eigen::Quaterniond joint_rotation(const Data& data, BoneId bone) { return data.joint_rotation[bone]; }

Eigen::Vector3d bone_end(const Model& model, const Data& data, BoneId bone) {
  return data.joint_position[bone] +
         data.joint_rotation[bone] * Eigen::Vector3d(model.bone_length[bone], 0, 0);
}

Eigen::Vector3d site_position(const Model& model, const Data& data, SiteId site) {
  const skeleton::Site& s = model.site(site);
  return data.joint_position[s.bone] + data.joint_rotation[s.bone] * s.offset;
}

Eigen::Vector3d bone_vector(const Data& data, BoneId bone, const Eigen::Vector3d& local) {
  return data.joint_rotation[bone] * local;
}
Eigen::Vector3d bone_direction(const Data& data, BoneId bone) {
  return bone_vector(data, bone, Eigen::Vector3d::UnitX());
}
Eigen::Vector3d bone_normal(const Data& data, BoneId bone) {
  return bone_vector(data, bone, Eigen::Vector3d::UnitY());
}
Eigen::Vector3d bone_direction(const Data& data, const skeleton::BoneAxes& ref) {
  return bone_vector(data, ref.bone, ref.dir);
}
Eigen::Vector3d bone_normal(const Data& data, const skeleton::BoneAxes& ref) {
  return bone_vector(data, ref.bone, ref.nrm);
}

}  // namespace zebc::kinematics
