#include "backend/bvh/kinematics.h"

#include <array>
#include <cmath>

namespace zebc::bvh {
namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
}

Eigen::Quaterniond local_rotation(const Bvh& doc, JointId joint, std::size_t frame) {
  const Joint& j = doc.joint(joint);
  const double* row = doc.values.data() + frame * doc.channel_count + j.first_channel;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    if (!is_rotation(j.channels[c])) continue;
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(row[c] * kDegree, Eigen::Vector3d::Unit(channel_axis(j.channels[c]))));
  }
  return q;
}

Eigen::Vector3d local_translation(const Bvh& doc, JointId joint, std::size_t frame) {
  const Joint& j = doc.joint(joint);
  const double* row = doc.values.data() + frame * doc.channel_count + j.first_channel;
  Eigen::Vector3d t = j.offset;
  for (std::size_t c = 0; c < j.channels.size(); ++c)
    if (!is_rotation(j.channels[c])) t[channel_axis(j.channels[c])] += row[c];
  return t;
}

void forward_kinematics(const Bvh& doc, std::size_t frame, Pose& out) {
  forward_kinematics(doc, frame, out, std::vector<bool>(doc.joints.size(), true));
}

std::vector<bool> with_ancestors(const Bvh& doc, const std::vector<JointId>& joints) {
  std::vector<bool> mask(doc.joints.size(), false);
  for (JointId j : joints)
    for (JointId cur = j; cur.valid() && !mask[cur.index]; cur = doc.joint(cur).parent) mask[cur.index] = true;
  return mask;
}

void forward_kinematics(const Bvh& doc, std::size_t frame, Pose& out, const std::vector<bool>& mask) {
  const std::size_t n = doc.joints.size();
  if (out.world_rotation.size() != n) out.world_rotation.assign(n, Eigen::Quaterniond::Identity());
  if (out.world_position.size() != n) out.world_position.assign(n, Eigen::Vector3d::Zero());
  for (JointId i : doc.joints.ids()) {
    if (!mask[i.index]) continue;
    const Joint& j = doc.joints[i];
    Eigen::Quaterniond local = local_rotation(doc, i, frame);
    Eigen::Vector3d t = local_translation(doc, i, frame);
    if (!j.parent.valid()) {
      out.world_rotation[i] = local;
      out.world_position[i] = t;
    } else {
      const JointId p = j.parent;  // parents come first: already computed
      out.world_rotation[i] = out.world_rotation[p] * local;
      out.world_position[i] = out.world_position[p] + out.world_rotation[p] * t;
    }
  }
}

bool set_local_rotation(Bvh& doc, JointId joint, std::size_t frame, const Eigen::Quaterniond& rotation) {
  const Joint& j = doc.joint(joint);
  std::array<std::size_t, 3> column{};
  std::array<int, 3> axis{};
  int found = 0;
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    if (!is_rotation(j.channels[c])) continue;
    if (found == 3) return false;
    column[static_cast<std::size_t>(found)] = c;
    axis[static_cast<std::size_t>(found)] = channel_axis(j.channels[c]);
    ++found;
  }
  if (found != 3 || axis[0] == axis[1] || axis[1] == axis[2] || axis[0] == axis[2]) return false;
  // R = R_a0(e0) R_a1(e1) R_a2(e2), as the channels apply.
  const Eigen::Vector3d e = rotation.normalized().toRotationMatrix().eulerAngles(axis[0], axis[1], axis[2]);
  double* row = doc.values.data() + frame * doc.channel_count + j.first_channel;
  for (int k = 0; k < 3; ++k) row[column[static_cast<std::size_t>(k)]] = e[k] / kDegree;
  return true;
}

Eigen::Quaterniond relative_rotation(const Pose& pose, JointId ancestor, JointId descendant) {
  return pose.world_rotation[ancestor].conjugate() * pose.world_rotation[descendant];
}

}  // namespace zebc::bvh
