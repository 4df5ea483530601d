#include "backend/animation/bone_tracks.h"

#include <Eigen/Geometry>

#include "backend/kinematics/forward_kinematics.h"

namespace zebc::animation {

BoneTracks bone_tracks(const skeleton::Model& model, const Animation& animation) {
  const std::size_t bones = model.bone_name.size();
  const double metres = model.unit_cm / 100.0;
  BoneTracks out;
  out.rotations.assign(bones, {});
  kinematics::Data rest(model), data(model);
  kinematics::forward_kinematics(model, rest, skeleton::rest_posture(model));
  skeleton::PerBone<Eigen::Quaterniond> world(bones), previous(bones, Eigen::Quaterniond::Identity());
  for (const Frame& frame : animation.frames) {
    kinematics::forward_kinematics(model, data, frame.posture);
    for (skeleton::BoneId i : model.bones()) {
      world[i] = data.joint_rotation[i] * rest.joint_rotation[i].conjugate();
      const skeleton::BoneId parent = model.bone_parent[i];
      Eigen::Quaterniond local = parent.valid() ? world[parent].conjugate() * world[i] : world[i];
      local.normalize();
      if (local.dot(previous[i]) < 0) local.coeffs() = -local.coeffs();
      previous[i] = local;
      for (double c : {local.x(), local.y(), local.z(), local.w()}) out.rotations[i].push_back(static_cast<float>(c));
      if (parent.valid()) continue;
      for (int k = 0; k < 3; ++k) out.root_path.push_back(static_cast<float>(data.joint_position[i][k] * metres));
    }
  }
  return out;
}

skeleton::PerBone<Eigen::Vector3d> rest_offsets(const skeleton::Model& model) {
  kinematics::Data rest(model);
  kinematics::forward_kinematics(model, rest, skeleton::rest_posture(model));
  skeleton::PerBone<Eigen::Vector3d> out;
  for (skeleton::BoneId i : model.bones()) {
    const skeleton::BoneId parent = model.bone_parent[i];
    Eigen::Vector3d at = rest.joint_position[i];
    if (parent.valid()) at -= rest.joint_position[parent];
    out.push_back(at * (model.unit_cm / 100.0));
  }
  return out;
}

}  // namespace zebc::animation
