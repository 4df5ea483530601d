// Upright first (SolverParams::upright_first): the trunk stays at rest when
// the arms alone settle the key posture, and bends only when they cannot.
#include <gtest/gtest.h>

#include "solver_fixture.h"

namespace zebc::testing {
namespace {

double largest_trunk_angle(const skeleton::Model& m, const skeleton::Posture& q) {
  double largest = 0;
  for (const char* bone : {"belly", "waist", "thorax"}) {
    for (const char* dof : {"flexion", "bend", "rotation"}) {
      const auto k = m.dof_index.find(std::string(bone) + "." + dof);
      if (k != m.dof_index.end()) largest = std::max(largest, std::abs(q[k->second.index]));
    }
  }
  return largest;
}

// The right palm 3.5 units (25 cm) in front of the right shoulder: within
// the arm's reach.
solver::Problem palm_in_front(const skeleton::Model& m, double forward) {
  kinematics::Data rest(m);
  kinematics::forward_kinematics(m, rest, skeleton::rest_posture(m));
  const Eigen::Vector3d shoulder = kinematics::site_position(m, rest, site_id(m, "SH(r)"));
  solver::Problem p;
  p.constraints = {solver::place(m, site_id(m, "PA(r)"), solver::Target::fixed(shoulder + Eigen::Vector3d(0, -1, forward)),
                                 "palm in front")};
  return p;
}

TEST(SolverUpright, TheTrunkStaysAtRestWhenTheArmReaches) {
  const skeleton::Model& m = stdlib_skeleton();
  const solver::Solution upright = solver::solve(m, palm_in_front(m, 3.5), solver::SolverParams{});
  ASSERT_TRUE(upright.accepted);
  EXPECT_EQ(largest_trunk_angle(m, upright.posture), 0.0);
  solver::SolverParams free_trunk;
  free_trunk.upright_first = false;
  free_trunk.natural = false;  // nor the least effort, which keeps the trunk stiff
  const solver::Solution free = solver::solve(m, palm_in_front(m, 3.5), free_trunk);
  ASSERT_TRUE(free.accepted);
  // Without the upright attempt the descent moves the trunk as freely as the arm.
  EXPECT_GT(largest_trunk_angle(m, free.posture), 0.5);
}

TEST(SolverUpright, TheTrunkBendsWhenTheArmAloneCannotReach) {
  // 12 units (84 cm) in front of the shoulder: past the arm's length (under
  // 12 units from the shoulder joint to the palm), within reach by leaning.
  const skeleton::Model& m = stdlib_skeleton();
  const solver::Solution s = solver::solve(m, palm_in_front(m, 12.0), solver::SolverParams{});
  EXPECT_TRUE(s.accepted);
  EXPECT_GT(largest_trunk_angle(m, s.posture), 5.0);
  EXPECT_TRUE(dependencies::within_ranges(m, s.posture));
}

// 10 units (70 cm) in front of the shoulder: just past what the arm alone
// reaches (9.5 is reached upright). The trunk leans by the least angle: no
// trunk angle over 1 degree (the first of kTrunkBoxesDeg), met exactly.
TEST(SolverUpright, JustOutOfTheArmsReachTheTrunkLeansByTheLeastBox) {
  const skeleton::Model& m = stdlib_skeleton();
  for (std::uint64_t seed : {1, 2, 3}) {
    solver::SolverParams params;
    params.seed = seed;
    const solver::Solution s = solver::solve(m, palm_in_front(m, 10.0), params);
    EXPECT_TRUE(s.accepted) << "seed " << seed;
    EXPECT_GE(s.ik_score, params.acceptance) << "seed " << seed;
    EXPECT_GT(largest_trunk_angle(m, s.posture), 0.0) << "seed " << seed;
    EXPECT_LE(largest_trunk_angle(m, s.posture), 1.0 + 1e-9) << "seed " << seed;
  }
}

}  // namespace
}  // namespace zebc::testing

