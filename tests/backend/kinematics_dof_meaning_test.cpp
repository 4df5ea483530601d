// One check per DOF (docs/anatomy.md 1.2): a positive angle is the anatomical
// movement its name says, on both sides. Every DOF of the skeleton must have
// a rule here, so a new DOF without a tested meaning fails the suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>

#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using Eigen::Vector3d;
using zebc::kinematics::Data;
using zebc::testing::stdlib_skeleton;

struct Probe {
  const zebc::skeleton::Model& m;
  Data rest, moved;
  std::string side;  // "l", "r" or ""
  double lateral;    // +1 on the left (+X), -1 on the right

  Vector3d site(const Data& d, const std::string& name) const {
    return zebc::kinematics::site_position(m, d, zebc::testing::site_id(m, name));
  }
  Vector3d joint(const Data& d, const std::string& bone) const {
    return zebc::kinematics::joint_position(d, zebc::testing::bone_id(m, bone));
  }
  std::string sided(const std::string& site_name) const { return site_name + "(" + side + ")"; }
  Vector3d moved_site(const std::string& s) const { return site(moved, s) - site(rest, s); }
  Vector3d palm_normal() const {  // at rest
    return zebc::kinematics::bone_normal(rest, zebc::testing::bone_id(m, "wrist_" + side));
  }
};

using Check = std::function<void(const Probe&)>;

const char* kLetters = "TIMRL";
const std::string kFingers[] = {"thumb", "index", "middle", "ring", "little"};

std::string tip_of(const std::string& finger, const std::string& side) {
  const auto i = static_cast<std::size_t>(std::find(std::begin(kFingers), std::end(kFingers), finger) - std::begin(kFingers));
  return std::string(1, kLetters[i]) + "_TIP(" + side + ")";
}

// The rule for a DOF, from its bone and movement; nullptr if none.
Check rule_for(const std::string& bone, const std::string& movement, const std::string& base) {
  const bool spine = base == "belly" || base == "waist" || base == "thorax" || base == "neck" || base == "head";
  if (spine && movement == "flexion") return [](const Probe& p) { EXPECT_GT(p.moved_site("HEAD").z(), 0.05); };
  if (spine && movement == "bend") return [](const Probe& p) { EXPECT_GT(p.moved_site("HEAD").x(), 0.05); };
  if (spine && movement == "rotation") return [](const Probe& p) { EXPECT_GT(p.moved_site("NO").x(), 0.05); };
  if (base == "clavicle" && movement == "elevation")
    return [](const Probe& p) { EXPECT_GT(p.moved_site(p.sided("SH")).y(), 0.1); };
  if (base == "clavicle" && movement == "antepulsion")
    return [](const Probe& p) { EXPECT_GT(p.moved_site(p.sided("SH")).z(), 0.1); };
  if (base == "shoulder" && movement == "antepulsion") return [](const Probe& p) {
    const Vector3d d = p.joint(p.moved, "elbow_" + p.side) - p.joint(p.rest, "elbow_" + p.side);
    EXPECT_GT(d.z(), 0.5);  // the arm rises forward
    EXPECT_GT(d.y(), 0.0);
  };
  if (base == "shoulder" && movement == "elevation") return [](const Probe& p) {
    const Vector3d d = p.joint(p.moved, "elbow_" + p.side) - p.joint(p.rest, "elbow_" + p.side);
    EXPECT_GT(p.lateral * d.x(), 0.5);  // the arm rises sideways, away from the body
    EXPECT_GT(d.y(), 0.0);
  };
  if (base == "shoulder" && movement == "rotation") return [](const Probe& p) {
    // With the forearm pointing forward (see below), external rotation swings the wrist outwards.
    const Vector3d d = p.joint(p.moved, "wrist_" + p.side) - p.joint(p.rest, "wrist_" + p.side);
    EXPECT_GT(p.lateral * d.x(), 0.5);
  };
  if (base == "elbow" && movement == "flexion") return [](const Probe& p) {
    const auto gap = [&](const Data& d) { return (p.joint(d, "wrist_" + p.side) - p.joint(d, "shoulder_" + p.side)).norm(); };
    EXPECT_LT(gap(p.moved), gap(p.rest) - 0.1);
  };
  if (base == "elbow" && movement == "pronosupination") return [](const Probe& p) {
    // Supination turns the palm, facing the thigh at rest, forwards.
    EXPECT_GT(zebc::kinematics::bone_normal(p.moved, zebc::testing::bone_id(p.m, "wrist_" + p.side)).z(), 0.2);
  };
  if (base == "wrist" && movement == "flexion")
    return [](const Probe& p) { EXPECT_GT(p.moved_site(p.sided("M_TIP")).dot(p.palm_normal()), 0.2); };
  if (base == "wrist" && movement == "deviation")  // ulnar: towards the little finger, backwards at rest
    return [](const Probe& p) { EXPECT_LT(p.moved_site(p.sided("M_TIP")).z(), -0.2); };
  for (const std::string f : {"index", "middle", "ring", "little"}) {
    if (base != f) continue;
    if (movement == "flexion") return [f](const Probe& p) {
      EXPECT_GT(p.moved_site(tip_of(f, p.side)).dot(p.palm_normal()), 0.05);  // towards the palm
    };
    if (movement == "abduction") return [f](const Probe& p) {
      // Away from the middle finger (the middle finger: towards the thumb), in the palm's plane.
      const double radial = (f == "index" || f == "middle") ? 1.0 : -1.0;
      const Vector3d d = p.moved_site(tip_of(f, p.side));
      EXPECT_GT(radial * d.z(), 0.1);
      EXPECT_NEAR(d.dot(p.palm_normal()), 0.0, 1e-9);
    };
  }
  if (base == "scaphoid" && movement == "opposition") return [](const Probe& p) {
    const auto gap = [&](const Data& d) { return (p.site(d, p.sided("T_TIP")) - p.site(d, p.sided("L_TIP"))).norm(); };
    EXPECT_LT(gap(p.moved), gap(p.rest) - 0.1);
    EXPECT_GT(p.moved_site(p.sided("T_TIP")).dot(p.palm_normal()), 0.1);
  };
  if (base == "scaphoid" && movement == "flexion")  // swings the thumb towards the little-finger side
    return [](const Probe& p) { EXPECT_LT(p.moved_site(p.sided("T_TIP")).z(), -0.1); };
  if (base == "thumb" && movement == "flexion") return [](const Probe& p) {
    EXPECT_LT(p.moved_site(p.sided("T_TIP")).z(), -0.05);  // the tip curls across the palm
  };
  (void)bone;
  return nullptr;
}

TEST(KinematicsDofMeaning, EveryPositiveDofIsItsAnatomicalMovement) {
  const auto& m = stdlib_skeleton();
  for (zebc::skeleton::DofId k : m.dofs.ids()) {
    const auto& dof = m.dofs[k];
    const std::string bone = m.bone_name[dof.bone];
    std::string side;
    std::string base = bone;
    if (bone.size() > 2 && (bone.substr(bone.size() - 2) == "_l" || bone.substr(bone.size() - 2) == "_r")) {
      side = bone.substr(bone.size() - 1);
      base = bone.substr(0, bone.size() - 2);
    }
    if (const auto u = base.find('_'); u != std::string::npos) base = base.substr(0, u);  // index_2 -> index
    SCOPED_TRACE(dof.name);
    const Check check = rule_for(bone, dof.movement, base);
    ASSERT_TRUE(check) << "no anatomical rule for DOF " << dof.name;
    Probe p{m, Data(m), Data(m), side, side == "r" ? -1.0 : 1.0};
    if (base == "shoulder" && dof.movement == "rotation") {
      // Forearm forward: elbow flexed 90 degrees in both postures.
      const auto elbow = zebc::testing::dof_id(m, "elbow_" + side + ".flexion");
      p.rest.posture[elbow.index] = p.moved.posture[elbow.index] = 90;
    }
    p.moved.posture[k.index] += std::min(20.0, dof.max_deg);
    zebc::kinematics::forward_kinematics(m, p.rest);
    zebc::kinematics::forward_kinematics(m, p.moved);
    check(p);
  }
}

}  // namespace
