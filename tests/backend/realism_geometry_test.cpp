// The geometry of the realism benchmark (bench/mocap_realism.cpp): the arm's
// swivel angle, the signing space on the stdlib skeleton, the palm problem
// and the posture comparison, the frame selection and the held-out comfort
// fit on the shared CMU takes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>

#include "backend/comfort/fit_takes.h"
#include "backend/dependencies/shoulder_complex.h"
#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/realism/arm_swivel.h"
#include "backend/realism/mocap_frames.h"
#include "backend/realism/palm_problem.h"
#include "backend/realism/posture_comparison.h"
#include "backend/realism/signing_space.h"
#include "backend/solver/solve.h"
#include "tests/backend/skeleton_fixture.h"

namespace zebc::realism {
namespace {

using Eigen::AngleAxisd;
using Eigen::Vector3d;
namespace fs = std::filesystem;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A left arm reaching forward: shoulder at the origin, wrist ahead.
const Vector3d kShoulder(0, 0, 0), kWrist(0, 0, 4);

TEST(ArmSwivel, ElbowDownIsZeroAndElbowOutIsNinety) {
  EXPECT_NEAR(swivel_angle_deg(kShoulder, Vector3d(0, -2, 2), kWrist), 0.0, 1e-9);
  EXPECT_NEAR(swivel_angle_deg(kShoulder, Vector3d(2, 0, 2), kWrist), 90.0, 1e-9);  // out to the left
  EXPECT_NEAR(std::abs(swivel_angle_deg(kShoulder, Vector3d(0, 2, 2), kWrist)), 180.0, 1e-9);  // elbow up
  // Outward is positive on both sides: the right elbow out is towards -X.
  EXPECT_NEAR(outward_swivel_deg(0, kShoulder, Vector3d(2, 0, 2), kWrist), 90.0, 1e-9);
  EXPECT_NEAR(outward_swivel_deg(1, kShoulder, Vector3d(-2, 0, 2), kWrist), 90.0, 1e-9);
  EXPECT_NEAR(outward_swivel_deg(1, kShoulder, Vector3d(0, -2, 2), kWrist), 0.0, 1e-9);
}

// Turning the elbow about the shoulder-wrist axis by t turns the swivel by
// t; moving it along the axis, or away from it in the same plane, does not.
TEST(ArmSwivel, FollowsTheElbowAboutTheAxisAndNothingElse) {
  const Vector3d shoulder(1.0, 2.0, -0.5), wrist(3.0, -1.5, 3.5);
  const Vector3d axis = (wrist - shoulder).normalized();
  const Vector3d elbow0 = shoulder + 0.4 * (wrist - shoulder) + 1.5 * axis.cross(Vector3d::UnitX()).normalized();
  const double a0 = swivel_angle_deg(shoulder, elbow0, wrist);
  for (double t : {-170.0, -90.0, -33.0, 0.0, 12.5, 90.0, 179.0}) {
    const Vector3d elbow = shoulder + AngleAxisd(t * kDeg, axis) * (elbow0 - shoulder);
    EXPECT_NEAR(angle_difference_deg(swivel_angle_deg(shoulder, elbow, wrist), a0), t, 1e-9) << t;
  }
  const Vector3d offset = elbow0 - shoulder - (elbow0 - shoulder).dot(axis) * axis;
  EXPECT_NEAR(swivel_angle_deg(shoulder, elbow0 + 0.7 * axis, wrist), a0, 1e-9);
  EXPECT_NEAR(swivel_angle_deg(shoulder, elbow0 + 0.5 * offset, wrist), a0, 1e-9);
  // Nor moving or scaling the whole arm.
  const Vector3d move(-4, 7, 2);
  EXPECT_NEAR(swivel_angle_deg(shoulder + move, elbow0 + move, wrist + move), a0, 1e-9);
  EXPECT_NEAR(swivel_angle_deg(2.0 * shoulder, 2.0 * elbow0, 2.0 * wrist), a0, 1e-9);
}

TEST(ArmSwivel, StraightArmIsUndefinedAndVerticalAxisFallsBackToBackwards) {
  EXPECT_TRUE(std::isnan(swivel_angle_deg(kShoulder, Vector3d(0, 0, 2), kWrist)));
  // Hand straight below the shoulder: measured from -Z, the elbow behind is 0, out to the left 90.
  const Vector3d below(0, -4, 0);
  EXPECT_NEAR(swivel_angle_deg(kShoulder, Vector3d(0, -2, -1), below), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(swivel_angle_deg(kShoulder, Vector3d(1, -2, 0), below)), 90.0, 1e-9);
}

TEST(ArmSwivel, DifferencesWrapToTheShortWay) {
  EXPECT_NEAR(angle_difference_deg(170, -170), -20, 1e-12);
  EXPECT_NEAR(angle_difference_deg(-170, 170), 20, 1e-12);
  EXPECT_NEAR(angle_difference_deg(10, 30), -20, 1e-12);
  EXPECT_NEAR(angle_between_deg(Vector3d::UnitX(), Vector3d::UnitY()), 90, 1e-12);
}

// The left hand under a few postures of the stdlib skeleton.
HandPlacement left_hand(std::initializer_list<std::pair<const char*, double>> angles) {
  const skeleton::Model& m = testing::stdlib_skeleton();
  skeleton::Posture p = skeleton::rest_posture(m);
  for (const auto& [dof, deg] : angles) p[testing::dof_id(m, dof).index] = deg;
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, p);
  return SigningSpace(m).place(data, 0);
}

TEST(SigningSpace, HandsHangingAtRestAreOutside) {
  const HandPlacement h = left_hand({});
  EXPECT_FALSE(h.in_front);
  EXPECT_FALSE(h.above_waist);
  EXPECT_TRUE(h.below_crown);
  EXPECT_NEAR(h.reach_fraction, 1.0, 1e-9);  // the straight arm defines the reach
  EXPECT_FALSE(h.inside());
}

TEST(SigningSpace, ForearmForwardIsInside) {
  const HandPlacement h = left_hand({{"elbow_l.flexion", 90}});
  EXPECT_TRUE(h.in_front);
  EXPECT_TRUE(h.above_waist);
  EXPECT_TRUE(h.below_crown);
  EXPECT_LT(h.reach_fraction, 0.8);
  EXPECT_TRUE(h.inside());
  // Hand before the face.
  EXPECT_TRUE(left_hand({{"shoulder_l.antepulsion", 60}, {"elbow_l.flexion", 120}}).inside());
}

TEST(SigningSpace, StretchedOverheadOrBehindIsOutside) {
  const HandPlacement stretched = left_hand({{"shoulder_l.antepulsion", 90}});  // arm straight ahead
  EXPECT_TRUE(stretched.in_front);
  EXPECT_FALSE(stretched.within_reach);
  EXPECT_FALSE(stretched.inside());
  const HandPlacement overhead = left_hand({{"shoulder_l.antepulsion", 170}, {"elbow_l.flexion", 30}});
  EXPECT_FALSE(overhead.below_crown);
  const HandPlacement behind = left_hand({{"shoulder_l.antepulsion", -40}, {"elbow_l.flexion", 90}});
  EXPECT_FALSE(behind.in_front);
}

// A posture meets its own palm problem exactly, compares with itself as
// zeros, and the solver started from it keeps it.
TEST(PalmProblem, APostureMeetsItsOwnProblemAndComparesAsZero) {
  const skeleton::Model& m = testing::stdlib_skeleton();
  skeleton::Posture p = skeleton::rest_posture(m);
  // The shoulder complexes split the Badler way (the solver applies the distribution to its start).
  for (const auto& [side, antepulsion, elevation] : {std::tuple{"l", 40.0, 20.0}, {"r", 30.0, 0.0}}) {
    const auto split = dependencies::distribute_shoulder_complex({antepulsion, elevation});
    const std::string s = side;
    p[testing::dof_id(m, "clavicle_" + s + ".elevation").index] = split.clavicle_elevation;
    p[testing::dof_id(m, "clavicle_" + s + ".antepulsion").index] = split.clavicle_antepulsion;
    p[testing::dof_id(m, "shoulder_" + s + ".elevation").index] = split.shoulder_elevation;
    p[testing::dof_id(m, "shoulder_" + s + ".antepulsion").index] = split.shoulder_antepulsion;
  }
  for (const auto& [dof, deg] : {std::pair{"elbow_l.flexion", 90.0}, {"elbow_l.pronosupination", 30.0},
                                 {"wrist_l.flexion", 10.0}, {"elbow_r.flexion", 70.0}})
    p[testing::dof_id(m, dof).index] = deg;
  kinematics::Data person(m), solved(m);
  kinematics::forward_kinematics(m, person, p);
  const solver::Problem problem = PalmProblem(m).build(person, {true, true}, 0);
  ASSERT_EQ(problem.constraints.size(), 6u);  // per hand: PA placed, DIR and NRM along
  for (const solver::Constraint& c : problem.constraints) {
    const auto v = solver::evaluate(m, person, c, c.target.evaluate(m, person));
    EXPECT_NEAR(v.residual, 0.0, 1e-9) << c.label;
  }
  const PostureComparer comparer(m);
  const PostureComparison self = comparer.compare(person, person, {true, true});
  for (int s = 0; s < 2; ++s) {
    ASSERT_TRUE(self.arms[s].has_value());
    EXPECT_EQ(self.arms[s]->elbow_cm, 0.0);
    EXPECT_EQ(self.arms[s]->swivel_error_deg, 0.0);
  }
  EXPECT_NEAR(self.trunk_deg, 0.0, 1e-6);
  solver::Problem from_person = problem;
  from_person.start = p;
  solver::SolverParams params;
  params.exploration_count = 0;
  params.refine_count = 1;
  const solver::Solution s = solver::solve(m, from_person, params);
  kinematics::forward_kinematics(m, solved, s.posture);
  const PostureComparison kept = comparer.compare(person, solved, {true, true});
  EXPECT_LT(kept.arms[0]->elbow_cm, 0.5);
  EXPECT_LT(std::abs(kept.arms[0]->swivel_error_deg), 1.0);
}

TEST(MocapFrames, SubjectsAndExclusionsComeFromTheFileNames) {
  EXPECT_EQ(subject_of("001_01.bvh"), 1);
  EXPECT_EQ(subject_of("007_12.bvh"), 7);
  EXPECT_EQ(subject_of("take.bvh"), -1);
  EXPECT_EQ(subject_of("_01.bvh"), -1);
  const comfort::TakeExclusion exclude{{"001_", "005_"}};
  EXPECT_TRUE(exclude.excludes("001_08.bvh"));
  EXPECT_TRUE(exclude.excludes("005_01.bvh"));
  EXPECT_FALSE(exclude.excludes("002_01.bvh"));
  EXPECT_FALSE(comfort::TakeExclusion{}.excludes("001_01.bvh"));
}

const fs::path kData = fs::path(ZEBC_SHARED_DIR) / "data/mocap/cmu-iclone";

// On the shared takes: the held-out fit leaves exactly the subject's takes
// out, and every selected frame has an upright trunk and a hand in the space.
TEST(MocapFrames, HeldOutFitAndSelectionOnTheSharedTakes) {
  if (!fs::is_directory(kData)) GTEST_SKIP() << "no CMU motion capture folder " << kData;
  const skeleton::Model& m = testing::stdlib_skeleton();
  const comfort::RetargetedTakes takes = comfort::retarget_takes(m, kData);  // a DataError fails the test
  const comfort::FitReport all = comfort::fit_comfort_model(m, takes, "test");
  const comfort::FitReport held_out = comfort::fit_comfort_model(m, takes, "test", {{"001_"}});
  std::size_t subject1 = 0;
  for (const auto& t : takes.takes) subject1 += subject_of(t.file) == 1 ? t.postures.size() : 0;
  EXPECT_GT(subject1, 0u);
  EXPECT_EQ(held_out.model.provenance.frames + subject1, all.model.provenance.frames);
  for (const auto& t : held_out.model.provenance.takes) EXPECT_NE(subject_of(t.file), 1) << t.file;

  const SigningSpace space(m);
  FrameSelection selection;
  selection.stride = 50;
  selection.subjects = {2, 3};
  const SelectedFrames selected = select_frames(m, space, takes, selection);
  ASSERT_FALSE(selected.frames.empty());
  EXPECT_EQ(selected.per_subject.size(), 2u);
  kinematics::Data data(m);
  for (const MocapFrame& f : selected.frames) {
    EXPECT_TRUE(f.subject == 2 || f.subject == 3);
    EXPECT_LE(takes.takes[f.take].trunk_tilt_deg[f.posture], selection.max_trunk_tilt_deg);
    kinematics::forward_kinematics(m, data, takes.takes[f.take].postures[f.posture]);
    EXPECT_TRUE(f.hands[0] || f.hands[1]);
    for (int s = 0; s < 2; ++s) EXPECT_EQ(f.hands[s], space.contains(data, s));
  }
}

}  // namespace
}  // namespace zebc::realism
