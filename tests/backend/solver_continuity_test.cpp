// Continuity: a group that the previous key posture already meets is left
// as it is (solve.cpp, step 0): a kept handshape does not move, and nothing
// is explored or refined for it.
#include <gtest/gtest.h>

#include "solver_fixture.h"

namespace zebc::testing {
namespace {

TEST(SolverContinuity, AKeyPostureAlreadyMetByThePreviousOneIsLeftAsItIs) {
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture known(m, random_posture(m, 11));
  solver::Problem p;
  p.constraints = {known.place("PA(r)"), known.along_nrm("palm(r)"), known.along_dir("palm(r)"),
                   known.along_dir("index(r,1)"), known.along_dir("index(r,2)")};
  const std::vector<solver::Solution> s = solver::solve_sequence(m, {p, p}, solver::SolverParams{});
  ASSERT_EQ(s.size(), 2u);
  ASSERT_TRUE(s[0].accepted);
  EXPECT_GT(s[0].stats.refined, 0);
  // The second key posture asks for the same: the first one's posture, untouched.
  EXPECT_EQ(s[1].posture, s[0].posture);
  EXPECT_EQ(s[1].stats.refined, 0);
  EXPECT_EQ(s[1].stats.iterations, 0);
  EXPECT_EQ(s[1].stats.explored, s[1].stats.subproblems);  // the start posture only, per group
  EXPECT_TRUE(s[1].stats.from_exploration);
}

TEST(SolverContinuity, AGroupNotMetAtTheStartIsSolvedAsUsual) {
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture first(m, random_posture(m, 11));
  const KnownPosture second(m, random_posture(m, 12));
  solver::Problem a, b;
  a.constraints = {first.place("PA(r)")};
  b.constraints = {second.place("PA(r)")};
  const std::vector<solver::Solution> s = solver::solve_sequence(m, {a, b}, solver::SolverParams{});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[1].accepted);
  EXPECT_GT(s[1].stats.explored, 1);
  EXPECT_GT(s[1].stats.refined, 0);
}

}  // namespace
}  // namespace zebc::testing
