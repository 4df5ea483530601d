#include "backend/animation/bvh_export.h"

#include <Eigen/Geometry>

#include "backend/animation/euler_zyx.h"
#include "backend/bvh/writer.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::animation {
namespace {

// The BVH's joints are the model's bones, in the same order.
bvh::JointId joint_of(skeleton::BoneId b) { return bvh::JointId{b.index}; }

// Angles (z, y, x) in degrees with r = Rz * Ry * Rx, of the two solutions
// (each up to whole turns) the one nearest `previous` (also (z, y, x)).
Eigen::Vector3d zyx_angles_near(const Eigen::Quaterniond& r, const Eigen::Vector3d& previous) {
  const auto solutions = zyx_solutions(r, previous[2]);
  Eigen::Vector3d best;
  double best_distance = 0;
  for (std::size_t s = 0; s < solutions.size(); ++s) {
    const Eigen::Vector3d zyx(solutions[s][2], solutions[s][1], solutions[s][0]);
    Eigen::Vector3d a;
    for (int k = 0; k < 3; ++k) a[k] = nearest_turn(zyx[k], previous[k]);
    const double d = (a - previous).squaredNorm();
    if (s == 0 || d < best_distance) {
      best = a;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace

bvh::Bvh to_bvh(const skeleton::Model& model, const Animation& animation) {
  using bvh::Channel;
  const double cm = model.unit_cm;
  kinematics::Data rest(model);
  kinematics::forward_kinematics(model, rest, skeleton::rest_posture(model));

  bvh::Bvh doc;
  // Joint i of the BVH is bone i.
  for (skeleton::BoneId b : model.bones()) {
    const skeleton::BoneId parent = model.bone_parent[b];
    const Eigen::Vector3d at = rest.joint_position[b];
    if (!parent.valid()) {
      bvh::add_joint(doc, model.bone_name[b], bvh::JointId(), at * cm,
                     {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                      Channel::Yrotation, Channel::Xrotation});
    } else {
      bvh::add_joint(doc, model.bone_name[b], joint_of(parent), (at - rest.joint_position[parent]) * cm,
                     {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation});
    }
  }
  skeleton::PerBone<bool> leaf(model.bone_name.size(), true);
  for (skeleton::BoneId b : model.bones()) {
    if (model.bone_parent[b].valid()) leaf[model.bone_parent[b]] = false;
  }
  for (skeleton::BoneId b : model.bones()) {
    if (!leaf[b]) continue;
    doc.joints[joint_of(b)].end_site = (kinematics::bone_end(model, rest, b) - kinematics::joint_position(rest, b)) * cm;
  }

  doc.frame_time = animation.frame_time_s;
  doc.frame_count = animation.frames.size();
  doc.values.assign(doc.frame_count * doc.channel_count, 0.0);
  kinematics::Data data(model);
  skeleton::PerBone<Eigen::Vector3d> previous(model.bone_name.size(), Eigen::Vector3d::Zero());
  skeleton::PerBone<Eigen::Quaterniond> world(model.bone_name.size());
  for (std::size_t f = 0; f < animation.frames.size(); ++f) {
    kinematics::forward_kinematics(model, data, animation.frames[f].posture);
    auto row = doc.frame(f);
    for (skeleton::BoneId i : model.bones()) {
      // The bone's world rotation relative to its rest orientation.
      world[i] = data.joint_rotation[i] * rest.joint_rotation[i].conjugate();
      const skeleton::BoneId parent = model.bone_parent[i];
      const Eigen::Quaterniond local = parent.valid() ? world[parent].conjugate() * world[i] : world[i];
      const bvh::Joint& joint = doc.joints[joint_of(i)];
      std::size_t column = joint.first_channel;
      if (!parent.valid()) {
        const Eigen::Vector3d moved = (data.joint_position[i] - rest.joint_position[i]) * cm;
        for (int k = 0; k < 3; ++k) row[column++] = moved[k];
      }
      previous[i] = zyx_angles_near(local, previous[i]);
      for (int k = 0; k < 3; ++k) row[column++] = previous[i][k];
    }
  }
  return doc;
}

std::string write_bvh(const skeleton::Model& model, const Animation& animation) {
  return bvh::write_bvh_text(to_bvh(model, animation));
}

}  // namespace zebc::animation
