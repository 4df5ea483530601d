// Joint dependencies applied to postures: simple ranges, the dynamic finger
// abduction range in cascade, the distributions and their inverses, the
// priority of ranges over distributions, and circular dynamic ranges.
#include <gtest/gtest.h>

#include <cmath>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/dependencies/shoulder_complex.h"
#include "backend/skeleton/load.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using zebc::dependencies::apply_all_dependencies;
using zebc::dependencies::apply_dependencies;
using zebc::dependencies::dof_bounds;
using zebc::skeleton::Posture;
using zebc::testing::dof_id;
using zebc::testing::stdlib_skeleton;

struct Rules : ::testing::Test {
  const zebc::skeleton::Model& m = stdlib_skeleton();
  Posture q = zebc::skeleton::rest_posture(m);
  double& at(const char* dof) { return q[dof_id(m, dof).index]; }
  void set(const char* dof, double value) {
    at(dof) = value;
    apply_dependencies(m, q, dof_id(m, dof));
  }
};

TEST_F(Rules, SimpleRangesClampToTheNearestBound) {
  set("elbow_l.flexion", 200);
  EXPECT_EQ(at("elbow_l.flexion"), 160);
  set("elbow_l.flexion", -50);
  EXPECT_EQ(at("elbow_l.flexion"), -6);
  set("scaphoid_r.opposition", 50);
  EXPECT_EQ(at("scaphoid_r.opposition"), 42);
  set("wrist_r.deviation", -30);
  EXPECT_EQ(at("wrist_r.deviation"), -20);
}

TEST_F(Rules, AbductionShrinksAsTheFingerFlexes) {
  set("index_1_l.abduction", 20);
  EXPECT_EQ(at("index_1_l.abduction"), 20);  // straight finger: full spread
  set("index_1_l.flexion", 45);              // the cascade re-checks the abduction
  EXPECT_NEAR(at("index_1_l.abduction"), 10, 1e-12);
  set("index_1_l.flexion", 90);
  EXPECT_NEAR(at("index_1_l.abduction"), 0, 1e-12);
  set("index_1_l.abduction", -15);
  EXPECT_NEAR(at("index_1_l.abduction"), 0, 1e-12);
  const auto b = dof_bounds(m, q, dof_id(m, "little_1_r.abduction"));
  EXPECT_EQ(b.min, -20);
  EXPECT_EQ(b.max, 20);
}

TEST_F(Rules, DipFollowsTwoThirdsOfPipAndBack) {
  set("middle_2_r.flexion", 60);
  EXPECT_NEAR(at("middle_3_r.flexion"), 40, 1e-12);
  set("middle_3_r.flexion", 30);  // an IK step on the DIP: mapped back to the PIP
  EXPECT_NEAR(at("middle_2_r.flexion"), 45, 1e-12);
  EXPECT_NEAR(at("middle_3_r.flexion"), 30, 1e-12);
  set("middle_3_r.flexion", 85);  // PIP would be 127.5: clamped to 110, DIP follows
  EXPECT_NEAR(at("middle_2_r.flexion"), 110, 1e-12);
  EXPECT_NEAR(at("middle_3_r.flexion"), 110 * 2.0 / 3.0, 1e-12);
}

TEST_F(Rules, ShoulderComplexIsRedistributedFromItsTotal) {
  set("shoulder_l.elevation", 80);  // total elevation 80, antepulsion 0
  EXPECT_NEAR(at("clavicle_l.elevation"), 0.2514 * 80 + 91.076 - 90, 1e-9);
  EXPECT_NEAR(at("shoulder_l.elevation"), 80 - (0.2514 * 80 + 1.076), 1e-9);
  set("shoulder_l.antepulsion", 40);  // total antepulsion 40
  EXPECT_NEAR(at("clavicle_l.antepulsion"), 8, 1e-9);
  EXPECT_NEAR(at("shoulder_l.antepulsion"), 32, 1e-9);
  const double total_phi = at("clavicle_l.elevation") + at("shoulder_l.elevation");
  EXPECT_NEAR(total_phi, 80, 1e-9);
  const auto split = zebc::dependencies::distribute_shoulder_complex({40, 80});
  EXPECT_NEAR(at("clavicle_l.elevation"), split.clavicle_elevation, 1e-9);
}

TEST_F(Rules, ShoulderComplexBeyondItsRangeIsClampedAfterTheSplit) {
  // A total elevation of 220 (clavicle 40 + shoulder 180): Badler's clavicle
  // share still fits its range, the gleno-humeral rest (189) is clamped.
  at("clavicle_r.elevation") = 40;
  set("shoulder_r.elevation", 180);  // total 220: b1 = 121.0, clavicle 31.0
  EXPECT_NEAR(at("clavicle_r.elevation"), -0.035 * 220 + 128.7 - 90, 1e-9);
  EXPECT_EQ(at("shoulder_r.elevation"), 180);  // 189 asked, clamped
}

TEST_F(Rules, ClampedClavicleLeavesTheRestToTheShoulder) {
  // Total antepulsion 40 + 170 = 210: Badler asks the clavicle for 42, its
  // range allows 40, and the gleno-humeral joint takes the other 170.
  at("clavicle_l.antepulsion") = 40;
  set("shoulder_l.antepulsion", 170);
  EXPECT_EQ(at("clavicle_l.antepulsion"), 40);
  EXPECT_NEAR(at("shoulder_l.antepulsion"), 170, 1e-9);
  // Total 40 + 180 = 220 asks 44 and 176: clavicle clamped, shoulder 180.
  set("shoulder_l.antepulsion", 180);
  EXPECT_EQ(at("clavicle_l.antepulsion"), 40);
  EXPECT_NEAR(at("shoulder_l.antepulsion"), 180, 1e-9);
}

TEST_F(Rules, SpineDistributionKeepsTheTotalWithItsWeights) {
  set("waist.flexion", 20);  // the trunk's total flexion is now 20
  EXPECT_NEAR(at("belly.flexion"), 8, 1e-12);
  EXPECT_NEAR(at("waist.flexion"), 7, 1e-12);
  EXPECT_NEAR(at("thorax.flexion"), 5, 1e-12);
  set("thorax.rotation", 10);
  EXPECT_NEAR(at("belly.rotation"), 2, 1e-12);
  EXPECT_NEAR(at("waist.rotation"), 3, 1e-12);
  EXPECT_NEAR(at("thorax.rotation"), 5, 1e-12);
}

TEST_F(Rules, ApplyAllMakesARandomPostureConsistent) {
  for (zebc::skeleton::DofId k : m.dofs.ids()) q[k.index] = 200.0 * std::sin(k.index * 1.7);  // far out of range
  apply_all_dependencies(m, q);
  EXPECT_TRUE(zebc::dependencies::within_ranges(m, q));
  EXPECT_NEAR(at("index_3_l.flexion"), at("index_2_l.flexion") * 2.0 / 3.0, 1e-9);
}

// A hand-built skeleton for the priority rule and circular dynamic ranges.
const char* kTwoFingers = R"({
 "format": "zebc-skeleton", "version": 1, "name": "two", "unit": {"centimetres": 7},
 "blocks": [
  {"name": "hand", "parent": null, "entry": "palm"},
  {"name": "palm", "parent": "hand", "connections": ["a", "b", "c"],
   "bone": {"offset": [0, 0, 0], "frame": {"x": [0, -1, 0], "z": [0, 0, 1]}, "length": 1,
            "dofs": [{"name": "flexion", "axis": "z", "min": 0, "max": 100}]}},
  {"name": "a", "parent": "hand", "bone": {"offset": [0, -1, 0], "frame": {"x": [0, -1, 0], "z": [0, 0, 1]},
   "length": 1, "dofs": [{"name": "flexion", "axis": "z", "min": 0, "max": 100}]}},
  {"name": "b", "parent": "hand", "bone": {"offset": [0, -1, 0.2], "frame": {"x": [0, -1, 0], "z": [0, 0, 1]},
   "length": 1, "dofs": [{"name": "flexion", "axis": "z", "min": 0, "max": 100}]}},
  {"name": "c", "parent": "hand", "bone": {"offset": [0, -1, 0.4], "frame": {"x": [0, -1, 0], "z": [0, 0, 1]},
   "length": 1, "dofs": [{"name": "flexion", "axis": "z", "min": 0, "max": 100}]}}
 ],
 "dynamic_ranges": [
  {"dof": "a.flexion", "driver": "palm.flexion", "driver_range": [0, 100], "min": [0, 0], "max": [100, 10]},
  {"dof": "b.flexion", "driver": "c.flexion", "driver_range": [0, 100], "min": [0, 90], "max": [100, 100]},
  {"dof": "c.flexion", "driver": "b.flexion", "driver_range": [0, 100], "min": [0, 90], "max": [100, 100]}
 ],
 "distributions": [{"name": "ab", "kind": "ratio", "source": "palm.flexion", "target": "a.flexion", "ratio": 0.6}],
 "vocabulary": {"sites": {}, "bones": {}}
})";

TEST(DependencyPriority, TheDynamicRangeWinsOverADistribution) {
  const auto m = zebc::skeleton::load_model_from_string(kTwoFingers);
  Posture q = zebc::skeleton::rest_posture(m);
  const auto palm = *zebc::skeleton::find_dof(m, "palm.flexion");
  const auto a = *zebc::skeleton::find_dof(m, "a.flexion");
  q[palm.index] = 50;
  apply_dependencies(m, q, palm);
  // The distribution asks a = 0.6 * 50 = 30; the palm's range allows 100 - 0.9 * 50 = 55: kept.
  EXPECT_NEAR(q[a.index], 30, 1e-12);
  q[palm.index] = 100;
  apply_dependencies(m, q, palm);
  // The distribution asks 60; the dynamic range caps a at 10: the range wins.
  EXPECT_NEAR(q[a.index], 10, 1e-12);
}

TEST(DependencyPriority, CircularDynamicRangesTerminate) {
  const auto m = zebc::skeleton::load_model_from_string(kTwoFingers);
  Posture q = zebc::skeleton::rest_posture(m);
  const auto b = *zebc::skeleton::find_dof(m, "b.flexion");
  const auto c = *zebc::skeleton::find_dof(m, "c.flexion");
  // b >= 0.9 c and c >= 0.9 b: raising one drags the other up, in cascade.
  q[b.index] = 100;
  apply_dependencies(m, q, b);
  EXPECT_NEAR(q[c.index], 90, 1e-9);
  EXPECT_EQ(q[b.index], 100);
  q[c.index] = 0;  // now c pulls b down to its new range and b pushes c back up
  apply_dependencies(m, q, c);
  EXPECT_TRUE(std::isfinite(q[b.index]) && std::isfinite(q[c.index]));
  EXPECT_TRUE(zebc::dependencies::within_ranges(m, q, 1e-6));
}

}  // namespace
