// The arm before the fingers (subproblems.h, stage_hands): a handshape whose
// finger targets are world directions (the IR substitutes the palm's
// targets) is solved by the arm, then by the fingers alone; and a target
// rigid in another finger moves the hand only (constraint_dofs).
#include <gtest/gtest.h>

#include <algorithm>

#include "backend/solver/subproblems.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

bool is_finger_dof(const skeleton::Model& m, skeleton::DofId k) {
  const std::string& name = m.dofs[k].name;
  for (const char* finger : {"index", "middle", "ring", "little", "thumb", "scaphoid"}) {
    if (name.rfind(finger, 0) == 0) return true;
  }
  return false;
}

solver::ConstraintGroup whole(const skeleton::Model& m, const solver::Problem& p) {
  const auto groups = solver::split_problem(m, p, true, true);
  EXPECT_EQ(groups.size(), 1u);
  return groups.front();
}

// The right palm placed and fully oriented, and index and middle phalanges
// aimed at the known posture's world directions.
solver::Problem flat_hand(const KnownPosture& known, bool palm_direction) {
  solver::Problem p;
  p.constraints = {known.place("PA(r)"), known.along_nrm("palm(r)")};
  if (palm_direction) p.constraints.push_back(known.along_dir("palm(r)"));
  for (const char* phalanx : {"index(r,1)", "index(r,2)", "middle(r,1)", "middle(r,2)"}) {
    p.constraints.push_back(known.along_dir(phalanx));
  }
  return p;
}

TEST(HandStages, FingersAimedInTheWorldFollowThePalm) {
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture known(m, random_posture(m, 5));
  const solver::Problem p = flat_hand(known, true);
  const auto staged = solver::stage_hands(m, p, whole(m, p), nullptr);
  ASSERT_TRUE(staged.has_value());
  EXPECT_EQ(staged->arm.constraints, (std::vector<std::size_t>{0, 1, 2}));
  for (skeleton::DofId k : staged->arm.dofs) EXPECT_FALSE(is_finger_dof(m, k)) << m.dofs[k].name;
  ASSERT_EQ(staged->hands.size(), 1u);
  EXPECT_EQ(staged->hands[0].constraints, (std::vector<std::size_t>{3, 4, 5, 6}));
  ASSERT_FALSE(staged->hands[0].dofs.empty());
  for (skeleton::DofId k : staged->hands[0].dofs) EXPECT_TRUE(is_finger_dof(m, k)) << m.dofs[k].name;

  const solver::Solution s = solver::solve(m, p, solver::SolverParams{});
  EXPECT_EQ(s.stats.subproblems, 2);  // the arm, then the right hand's fingers
  for (const solver::ConstraintResult& c : s.constraints) EXPECT_TRUE(c.met) << c.label << " " << c.residual;
  EXPECT_TRUE(dependencies::within_ranges(m, s.posture));
}

TEST(HandStages, StagesThatDoNotMeetTheGroupFallBackToTheWholeGroup) {
  // The index straight back along the palm's direction: past its range
  // once the arm's stage has set the palm, so the stages leave it unmet and
  // the whole group is solved again from the start, the better of the two
  // kept.
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture known(m, random_posture(m, 5));
  solver::Problem p = flat_hand(known, true);
  p.constraints.resize(3);  // the palm placed and oriented
  const skeleton::BoneAxes palm = bone_axes(m, "palm(r)");
  const skeleton::BoneAxes index = bone_axes(m, "index(r,1)");
  p.constraints.push_back(solver::orient_along(
      solver::Subject::direction(index), solver::Target::fixed(-kinematics::bone_direction(known.data, palm)),
      "index backwards"));
  ASSERT_TRUE(solver::stage_hands(m, p, whole(m, p), nullptr).has_value());
  const solver::Solution s = solver::solve(m, p, solver::SolverParams{});
  EXPECT_FALSE(s.accepted);
  EXPECT_EQ(s.stats.subproblems, 2);  // the stages; the whole-group retry is not a sub-problem
  // The retry is the solve without stages (the same group, seed and start),
  // and here it scores at least as high as the stages: its posture is the
  // result, after the stages' exploration.
  solver::SolverParams unsplit;
  unsplit.split_subproblems = false;
  const solver::Solution whole_solve = solver::solve(m, p, unsplit);
  EXPECT_EQ(s.posture, whole_solve.posture);
  EXPECT_EQ(s.ik_score, whole_solve.ik_score);
  EXPECT_GT(s.stats.explored, whole_solve.stats.explored);
  EXPECT_TRUE(dependencies::within_ranges(m, s.posture));
}

TEST(HandStages, APalmOrientedByItsNormalAloneIsNotStaged) {
  // The fingers' world directions then decide where the palm points: the
  // group stays whole ([PLUIE]).
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture known(m, random_posture(m, 5));
  const solver::Problem p = flat_hand(known, false);
  EXPECT_FALSE(solver::stage_hands(m, p, whole(m, p), nullptr).has_value());
  const solver::Solution s = solver::solve(m, p, solver::SolverParams{});
  EXPECT_EQ(s.stats.subproblems, 1);
  for (const solver::ConstraintResult& c : s.constraints) EXPECT_TRUE(c.met) << c.label << " " << c.residual;
}

TEST(HandStages, AFingertipPlacedOnTheBodyKeepsItsFingerWithTheArm) {
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture known(m, random_posture(m, 5));
  solver::Problem p = flat_hand(known, true);
  p.constraints.push_back(known.place("I_TIP(r)"));  // 7: moves the index with the arm
  const auto staged = solver::stage_hands(m, p, whole(m, p), nullptr);
  ASSERT_TRUE(staged.has_value());
  EXPECT_EQ(staged->arm.constraints, (std::vector<std::size_t>{0, 1, 2, 3, 4, 7}));
  ASSERT_EQ(staged->hands.size(), 1u);
  EXPECT_EQ(staged->hands[0].constraints, (std::vector<std::size_t>{5, 6}));  // the middle finger's
  for (skeleton::DofId k : staged->hands[0].dofs) {
    EXPECT_EQ(m.dofs[k].name.rfind("middle", 0), 0u) << m.dofs[k].name;
  }
}

TEST(HandStages, AThumbPadOnTheIndexPadMovesTheHandOnly) {
  // Both ends move rigidly with the palm, their common ancestor: the arm's
  // DOFs cannot change their distance.
  const skeleton::Model& m = stdlib_skeleton();
  const solver::Constraint c =
      solver::place(m, site_id(m, "T_PAD(r)"), solver::Target::site_of(m, site_id(m, "I_PAD(r)")), "pinch");
  const solver::DofList dofs = solver::constraint_dofs(m, c);
  ASSERT_FALSE(dofs.empty());
  for (skeleton::DofId k : dofs) EXPECT_TRUE(is_finger_dof(m, k)) << m.dofs[k].name;
  EXPECT_TRUE(std::any_of(dofs.begin(), dofs.end(), [&](skeleton::DofId k) {
    return m.dofs[k].name.rfind("index", 0) == 0;
  }));
}

}  // namespace
}  // namespace zebc::testing
