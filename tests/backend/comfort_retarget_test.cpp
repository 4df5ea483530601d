// Retargeting: a synthetic CC_Base take built in memory from postures whose
// angles we set (through our skeleton's forward kinematics, the rig's own bone
// frames and an added T-pose first frame) is retargeted back to the same
// angles within 0.01 degree.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "backend/bvh/kinematics.h"
#include "backend/comfort/cc_rig.h"
#include "backend/comfort/retarget.h"
#include "backend/dependencies/shoulder_complex.h"
#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/skeleton/load.h"

namespace zebc::comfort {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Quaterniond rot(double deg, const Vector3d& axis) { return Quaterniond(AngleAxisd(deg * kDeg, axis.normalized())); }

const skeleton::Model& model() {
  static const skeleton::Model m = skeleton::load_model(std::string(ZEBC_SOURCE_DIR) + "/stdlib/skeleton.json");
  return m;
}

// The angles of one synthetic frame: spine DOFs, and per side the shoulder
// complex totals, the axial rotation, elbow and wrist.
struct Angles {
  std::map<std::string, double> spine;  // "belly.flexion" -> degrees
  double antepulsion[2], elevation[2], rotation[2], flexion[2], pronosupination[2], wrist_flexion[2],
      wrist_deviation[2];
};

skeleton::Posture posture_of(const Angles& a) {
  const auto& m = model();
  skeleton::Posture p = skeleton::rest_posture(m);
  auto set = [&](const std::string& name, double v) { p[skeleton::find_dof(m, name)->index] = v; };
  for (const auto& [name, v] : a.spine) set(name, v);
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "_l" : "_r";
    auto split = dependencies::distribute_shoulder_complex({a.antepulsion[s], a.elevation[s]});
    set("clavicle" + side + ".elevation", split.clavicle_elevation);
    set("clavicle" + side + ".antepulsion", split.clavicle_antepulsion);
    set("shoulder" + side + ".elevation", split.shoulder_elevation);
    set("shoulder" + side + ".antepulsion", split.shoulder_antepulsion);
    set("shoulder" + side + ".rotation", a.rotation[s]);
    set("elbow" + side + ".flexion", a.flexion[s]);
    set("elbow" + side + ".pronosupination", a.pronosupination[s]);
    set("wrist" + side + ".flexion", a.wrist_flexion[s]);
    set("wrist" + side + ".deviation", a.wrist_deviation[s]);
  }
  return p;
}

std::vector<Angles> frames() {
  std::vector<Angles> f;
  f.push_back({{{"belly.flexion", 10}, {"belly.bend", 5}, {"belly.rotation", -8},
                {"waist.flexion", -5}, {"waist.bend", 3}, {"waist.rotation", 12},
                {"thorax.flexion", 8}, {"thorax.bend", -4}, {"thorax.rotation", 6}},
               {30, -10}, {40, 70}, {20, -35}, {45, 100}, {30, -50}, {10, -20}, {-5, 15}});
  f.push_back({{{"belly.flexion", 25}, {"belly.bend", -12}, {"belly.rotation", 15},
                {"waist.flexion", 20}, {"waist.bend", -18}, {"waist.rotation", -15},
                {"thorax.flexion", -8}, {"thorax.bend", 10}, {"thorax.rotation", -18}},
               {20, 120}, {150, 25}, {-60, 70}, {5, 140}, {-65, 75}, {-40, 60}, {30, -15}});
  f.push_back({{{"belly.flexion", 1}, {"belly.bend", -1}, {"belly.rotation", 2}},
               {2, -3}, {5, 3}, {1, -2}, {10, 3}, {0.5, -1}, {0, 2}, {1, 0}});
  f.push_back({{{"waist.flexion", -9}, {"thorax.rotation", 14}},
               {-40, 15}, {10, 95}, {80, 45}, {90, 20}, {60, -30}, {50, -60}, {-18, 35}});
  return f;
}

// A CC_Base-like rig: every bone along its local +Y (as the iClone rig), with
// frames of its own (twists, tilts) that differ from our skeleton's.
struct SyntheticTake {
  bvh::Bvh doc;
  CcRig rig;
  std::map<std::string, Quaterniond> t_pose_world;  // rig joint -> world rotation at the T-pose
};

SyntheticTake build_rig() {
  using bvh::Channel;
  SyntheticTake t;
  bvh::Bvh& d = t.doc;
  const std::vector<Channel> rot3 = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
  auto add = [&](const std::string& name, bvh::JointId parent, Vector3d offset,
                 std::vector<Channel> ch, Quaterniond world) {
    auto id = bvh::add_joint(d, name, parent, offset, std::move(ch));
    t.t_pose_world[name] = world;
    return id;
  };
  const Vector3d X = Vector3d::UnitX(), Y = Vector3d::UnitY(), Z = Vector3d::UnitZ();
  // The subject faces a direction of its own: the hips turned 25 degrees.
  auto hip = add(cc_name("Hip"), bvh::JointId(), Vector3d(0, 100, 0),
                 {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation, Channel::Yrotation,
                  Channel::Xrotation},
                 rot(25, Y) * rot(3, X));
  const Quaterniond facing = rot(25, Y);
  auto waist = add(cc_name("Waist"), hip, Vector3d(0, 8, 1.4), rot3, facing * rot(12, X) * rot(7, Y));
  auto spine01 = add(cc_name("Spine01"), waist, Vector3d(0, 4.6, 1.7), rot3, facing * rot(-4, X) * rot(-9, Y));
  auto spine02 = add(cc_name("Spine02"), spine01, Vector3d(0, 14.7, -1.9), rot3, facing * rot(-8, X) * rot(5, Y));
  auto neck = add(cc_name("NeckTwist01"), spine02, Vector3d(0, 27.4, -0.1), rot3, facing * rot(10, X));
  d.joints[neck].end_site = Vector3d(0, 10, 0);
  for (int s = 0; s < 2; ++s) {
    const double m = s == 0 ? 1 : -1;  // left arm towards the facing's +X
    const Quaterniond lateral = facing * rot(-90 * m, Z);  // local +Y -> the side
    auto clav = add(cc_name("Clavicle", s), spine02, Vector3d(5.6 * m, 21, 0), rot3, lateral * rot(40 * m, Y) * rot(6, X));
    auto upper = add(cc_name("Upperarm", s), clav, Vector3d(0.4 * m, 13, 0.77), rot3, lateral * rot(17 * m, Y));
    auto twist = add(cc_name("UpperarmTwist01", s), upper, Vector3d(0, 0, 0), rot3, lateral * rot(9 * m, Y));
    d.joints[twist].end_site = Vector3d(0, 12, 0);
    auto fore = add(cc_name("Forearm", s), upper, Vector3d(-0.8 * m, 25.2, -0.24), rot3, lateral * rot(-23 * m, Y));
    auto ftwist = add(cc_name("ForearmTwist01", s), fore, Vector3d(0, 0, 0), rot3, lateral * rot(-30 * m, Y));
    d.joints[ftwist].end_site = Vector3d(0, 12, 0);
    auto hand = add(cc_name("Hand", s), fore, Vector3d(-0.7 * m, 25.7, -0.3), rot3, lateral * rot(-5 * m, Y));
    d.joints[hand].end_site = Vector3d(0, 10, 0);
  }
  // Straighten the bones: with these frames, each offset must lie along the
  // parent's +Y so that the arms are straight and horizontal at the T-pose.
  for (auto& j : d.joints)
    if (j.parent.valid() && j.offset.norm() > 0) j.offset = Vector3d(0, j.offset.norm(), 0);
  std::string missing;
  t.rig = *find_cc_rig(d, missing);
  return t;
}

// Writes world rotations (per rig joint name) as the channels of `frame`.
void write_frame(SyntheticTake& t, std::size_t frame, const std::map<std::string, Quaterniond>& world) {
  bvh::Pose pose;
  for (bvh::JointId i : t.doc.joints.ids()) {
    const auto& j = t.doc.joints[i];
    const Quaterniond parent = j.parent.valid() ? pose.world_rotation[j.parent] : Quaterniond::Identity();
    pose.world_rotation.push_back(world.at(j.name));
    ASSERT_TRUE(bvh::set_local_rotation(t.doc, i, frame,
                                        parent.conjugate() * world.at(j.name)));
  }
}

TEST(ComfortRetarget, RecoversTheAnglesOfASyntheticTake) {
  const auto& m = model();
  const RetargetTargets targets = find_targets(m);
  const skeleton::Posture ours_t = t_pose(m, targets);
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, ours_t);
  std::map<std::string, Quaterniond> ours_t_world;  // rig joint -> our bone's world rotation at T
  std::map<std::string, skeleton::BoneId> mapped = {
      {cc_name("Waist"), targets.belly}, {cc_name("Spine01"), targets.waist}, {cc_name("Spine02"), targets.thorax}};
  for (int s = 0; s < 2; ++s) {
    mapped[cc_name("Upperarm", s)] = targets.shoulder[s];
    mapped[cc_name("Forearm", s)] = targets.elbow[s];
    mapped[cc_name("Hand", s)] = targets.wrist[s];
  }
  for (const auto& [name, b] : mapped) ours_t_world[name] = kinematics::joint_rotation(data, b);

  SyntheticTake take = build_rig();
  const std::vector<Angles> angles = frames();
  take.doc.frame_count = angles.size() + 1;
  take.doc.frame_time = 1.0 / 60;
  take.doc.values.assign(take.doc.frame_count * take.doc.channel_count, 0.0);
  write_frame(take, 0, take.t_pose_world);
  for (std::size_t f = 0; f < angles.size(); ++f) {
    kinematics::forward_kinematics(m, data, posture_of(angles[f]));
    const Quaterniond turn = rot(40.0 * static_cast<double>(f), Vector3d::UnitY());  // the subject turns around
    std::map<std::string, Quaterniond> world;
    for (const auto& [name, w_t] : take.t_pose_world) {
      auto it = mapped.find(name);
      if (it != mapped.end())
        world[name] = turn * kinematics::joint_rotation(data, it->second) * ours_t_world[name].conjugate() * w_t;
    }
    world[cc_name("Hip")] = turn * take.t_pose_world[cc_name("Hip")];
    // Unmapped joints keep their T-pose local rotation (the clavicle is constant in
    // the takes), except the twist bones, which get a twist of their own.
    for (const auto& j : take.doc.joints) {
      if (world.count(j.name)) continue;
      const Quaterniond parent_t = take.t_pose_world[take.doc.joint(j.parent).name];
      Quaterniond local = parent_t.conjugate() * take.t_pose_world[j.name];
      if (j.name.find("Twist") != std::string::npos && j.name.find("Neck") == std::string::npos)
        local = local * rot(15.0 + 10.0 * static_cast<double>(f), Vector3d::UnitY());
      world[j.name] = world.at(take.doc.joint(j.parent).name) * local;
    }
    write_frame(take, f + 1, world);
  }

  bvh::Pose pose;
  bvh::forward_kinematics(take.doc, 0, pose);
  ASSERT_TRUE(is_t_pose(take.rig, pose)) << "the synthetic first frame is a T-pose";
  Retargeter retargeter(m, take.doc, take.rig, 0);
  HingeEstimate hinge(retargeter, take.rig, pose);
  for (std::size_t f = 1; f < take.doc.frame_count; ++f) {
    bvh::forward_kinematics(take.doc, f, pose);
    EXPECT_FALSE(is_t_pose(take.rig, pose)) << f;
    hinge.add(take.rig, pose);
  }
  for (int s = 0; s < 2; ++s) EXPECT_NEAR(retargeter.align_elbow_hinge(s, hinge.axis(s)), 0.0, 1e-6);

  RetargetStats stats;
  skeleton::Posture p = skeleton::rest_posture(m);
  for (std::size_t f = 1; f < take.doc.frame_count; ++f) {
    bvh::forward_kinematics(take.doc, f, pose);
    retargeter.retarget(take.rig, pose, p, stats);
    const skeleton::Posture expected = posture_of(angles[f - 1]);
    for (const auto& v : comfort_variables()) {
      const int k = skeleton::find_dof(m, v.dof)->index;
      EXPECT_NEAR(p[k], expected[k], 0.01) << "frame " << f << " " << v.dof;
    }
    for (const char* w : {"wrist_l.flexion", "wrist_l.deviation", "wrist_r.flexion", "wrist_r.deviation"}) {
      const int k = skeleton::find_dof(m, w)->index;
      EXPECT_NEAR(p[k], expected[k], 0.01) << "frame " << f << " " << w;
    }
  }
  EXPECT_EQ(stats.frames, angles.size());
  EXPECT_EQ(stats.unconverged, 0u);
  EXPECT_LT(stats.max_elbow_residual, 1e-4);
}

TEST(ComfortRetarget, TheTPoseHasHorizontalArmsAndARestSpine) {
  const auto& m = model();
  const RetargetTargets t = find_targets(m);
  const skeleton::Posture p = t_pose(m, t);
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, p);
  for (int s = 0; s < 2; ++s) {
    Vector3d arm = kinematics::bone_direction(data, t.elbow[s]);
    EXPECT_NEAR(arm.x(), s == 0 ? 1.0 : -1.0, 1e-9);
    EXPECT_NEAR(p[t.elbow_flexion[s].index], 0.0, 1e-12);
    // The Badler split: about a quarter of the 90 degrees in the clavicle.
    EXPECT_GT(p[t.clavicle_elevation[s].index], 15.0);
    EXPECT_LT(p[t.clavicle_elevation[s].index], 30.0);
  }
  EXPECT_EQ(p[skeleton::find_dof(m, "belly.flexion")->index], 0.0);
}

TEST(ComfortRetarget, TheVariablesAreTheThesisTwentyThree) {
  const auto& v = comfort_variables();
  ASSERT_EQ(v.size(), 23u);
  EXPECT_EQ(v.front().dof, "belly.rotation");
  EXPECT_EQ(v.front().variable, "CMF_x^belly");
  EXPECT_EQ(v.back().dof, "elbow_r.flexion");
  EXPECT_EQ(v.back().variable, "CMF_z^right_elbow");
  for (const auto& x : v) EXPECT_TRUE(skeleton::find_dof(model(), x.dof)) << x.dof;
}

}  // namespace
}  // namespace zebc::comfort
