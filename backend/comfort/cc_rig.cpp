#include "backend/comfort/cc_rig.h"

#include <cmath>

#include <fmt/format.h>

namespace zebc::comfort {
namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
}

std::string cc_name(const char* part, int side) {
  if (side < 0) return fmt::format("CC_Base_{}", part);
  return fmt::format("CC_Base_{}_{}", side == 0 ? "L" : "R", part);
}

std::optional<CcRig> find_cc_rig(const bvh::Bvh& doc, std::string& missing) {
  CcRig rig;
  auto get = [&](const std::string& name, bvh::JointId& out) {
    if (!missing.empty()) return;
    auto id = doc.find(name);
    if (!id) missing = name;
    else out = *id;
  };
  missing.clear();
  get(cc_name("Hip"), rig.hip);
  get(cc_name("Waist"), rig.waist);
  get(cc_name("Spine01"), rig.spine01);
  get(cc_name("Spine02"), rig.spine02);
  get(cc_name("NeckTwist01"), rig.neck);
  for (int s = 0; s < 2; ++s) {
    get(cc_name("Clavicle", s), rig.clavicle[s]);
    get(cc_name("Upperarm", s), rig.upperarm[s]);
    get(cc_name("Forearm", s), rig.forearm[s]);
    get(cc_name("Hand", s), rig.hand[s]);
  }
  if (!missing.empty()) return std::nullopt;
  return rig;
}

std::vector<bool> rig_mask(const bvh::Bvh& doc, const CcRig& rig) {
  std::vector<bvh::JointId> joints = {rig.hip, rig.waist, rig.spine01, rig.spine02, rig.neck};
  for (int s = 0; s < 2; ++s) joints.insert(joints.end(), {rig.clavicle[s], rig.upperarm[s], rig.forearm[s], rig.hand[s]});
  return bvh::with_ancestors(doc, joints);
}

bool is_t_pose(const CcRig& rig, const bvh::Pose& pose) {
  auto dir = [&](bvh::JointId a, bvh::JointId b) -> Eigen::Vector3d {
    Eigen::Vector3d d = pose.world_position[b] - pose.world_position[a];
    double n = d.norm();
    return n > 0 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::Zero();
  };
  const double horizontal = std::sin(1.0 * kDegree), straight = std::cos(1.0 * kDegree);
  std::array<Eigen::Vector3d, 2> arm;
  for (int s = 0; s < 2; ++s) {
    Eigen::Vector3d upper = dir(rig.upperarm[s], rig.forearm[s]);
    Eigen::Vector3d fore = dir(rig.forearm[s], rig.hand[s]);
    if (std::abs(upper.y()) > horizontal || std::abs(fore.y()) > horizontal) return false;
    if (upper.dot(fore) < straight) return false;
    arm[s] = upper;
  }
  // Opposite within the two arms' allowances.
  if (arm[0].dot(arm[1]) > -std::cos(2.0 * kDegree)) return false;
  Eigen::Vector3d spine = dir(rig.hip, rig.neck);
  return spine.y() > std::cos(5.0 * kDegree);
}

}  // namespace zebc::comfort
