#include "backend/animation/bvh_export.h"

#include <Eigen/Geometry>

#include "backend/animation/euler_zyx.h"
#include "backend/bvh/writer.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::animation {
namespace {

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
  for (int b = 0; b < model.bone_count(); ++b) {
    const int parent = model.bone_parent[static_cast<std::size_t>(b)];
    const Eigen::Vector3d at = rest.joint_position[static_cast<std::size_t>(b)];
    if (parent < 0) {
      bvh::add_joint(doc, model.bone_name[static_cast<std::size_t>(b)], std::nullopt, at * cm,
                     {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                      Channel::Yrotation, Channel::Xrotation});
    } else {
      bvh::add_joint(doc, model.bone_name[static_cast<std::size_t>(b)], bvh::JointId{static_cast<std::uint32_t>(parent)},
                     (at - rest.joint_position[static_cast<std::size_t>(parent)]) * cm,
                     {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation});
    }
  }
  std::vector<bool> leaf(static_cast<std::size_t>(model.bone_count()), true);
  for (int b = 0; b < model.bone_count(); ++b) {
    if (model.bone_parent[static_cast<std::size_t>(b)] >= 0) leaf[static_cast<std::size_t>(model.bone_parent[static_cast<std::size_t>(b)])] = false;
  }
  for (int b = 0; b < model.bone_count(); ++b) {
    if (!leaf[static_cast<std::size_t>(b)]) continue;
    const skeleton::BoneId id(b);
    doc.joints[static_cast<std::size_t>(b)].end_site =
        (kinematics::bone_end(model, rest, id) - kinematics::joint_position(rest, id)) * cm;
  }

  doc.frame_time = animation.frame_time_s;
  doc.frame_count = animation.frames.size();
  doc.values.assign(doc.frame_count * doc.channel_count, 0.0);
  kinematics::Data data(model);
  std::vector<Eigen::Vector3d> previous(static_cast<std::size_t>(model.bone_count()), Eigen::Vector3d::Zero());
  std::vector<Eigen::Quaterniond> world(static_cast<std::size_t>(model.bone_count()));
  for (std::size_t f = 0; f < animation.frames.size(); ++f) {
    kinematics::forward_kinematics(model, data, animation.frames[f].posture);
    auto row = doc.frame(f);
    for (int b = 0; b < model.bone_count(); ++b) {
      const auto i = static_cast<std::size_t>(b);
      // The bone's world rotation relative to its rest orientation.
      world[i] = data.joint_rotation[i] * rest.joint_rotation[i].conjugate();
      const int parent = model.bone_parent[i];
      const Eigen::Quaterniond local = parent < 0 ? world[i] : world[static_cast<std::size_t>(parent)].conjugate() * world[i];
      const bvh::Joint& joint = doc.joints[i];
      std::size_t column = joint.first_channel;
      if (parent < 0) {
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
