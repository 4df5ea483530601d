// Least effort (issue 15): references are held (a part only read by a
// target does not move), a DOF no constraint needs keeps its start, and the
// natural phase walks down the effort without unmeeting anything.
#include <gtest/gtest.h>

#include "backend/solver/descent.h"
#include "backend/solver/natural.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

// The DOFs of the named bones.
solver::DofList dofs_of(const skeleton::Model& m, std::initializer_list<const char*> bones) {
  solver::DofList out;
  for (const char* b : bones) {
    for (skeleton::DofId k : m.dofs.ids()) {
      if (m.dofs[k].name.rfind(std::string(b) + ".", 0) == 0) out.push_back(k);
    }
  }
  return out;
}

solver::DofList weak_arm(const skeleton::Model& m) { return dofs_of(m, {"clavicle_l", "shoulder_l", "elbow_l", "wrist_l"}); }

// The right palm 3 units in front of the left shoulder (a site read in the
// target's expression).
solver::Problem palm_on_other_shoulder(const skeleton::Model& m) {
  const skeleton::SiteId shoulder = site_id(m, "SH(l)");
  solver::Problem p;
  p.constraints = {solver::place(
      m, site_id(m, "PA(r)"),
      solver::Target::expression(
          [shoulder](const skeleton::Model& model, const kinematics::Data& d) {
            return Eigen::Vector3d(kinematics::site_position(model, d, shoulder) + Eigen::Vector3d(0, -1, 3));
          },
          {m.site(shoulder).bone}),
      "Place @PA(r) at @SH(l) + <FWD | 3> + <DOWN | 1>")};
  return p;
}

// The rest posture as the solver starts from it (its dependencies applied:
// the shoulder complex's Badler share).
skeleton::Posture rest_of(const skeleton::Model& m) {
  skeleton::Posture rest = skeleton::rest_posture(m);
  dependencies::apply_all_dependencies(m, rest);
  return rest;
}

TEST(SolverReferences, ASiteReadAsTargetLeavesItsArmAtRest) {
  const skeleton::Model& m = stdlib_skeleton();
  const skeleton::Posture rest = rest_of(m);
  const solver::Solution held = solver::solve(m, palm_on_other_shoulder(m), solver::SolverParams{});
  ASSERT_TRUE(held.accepted);
  for (skeleton::DofId k : weak_arm(m)) EXPECT_EQ(held.posture[k.index], rest[k.index]) << m.dofs[k].name;
  // The same problem with the reference as a handle: the left arm moves to
  // meet the hand (what the rule prevents).
  solver::SolverParams handles;
  handles.hold_references = false;
  const solver::Solution moved = solver::solve(m, palm_on_other_shoulder(m), handles);
  double change = 0;
  for (skeleton::DofId k : weak_arm(m)) change += std::abs(moved.posture[k.index] - rest[k.index]);
  EXPECT_GT(change, 0.1);
}

TEST(SolverReferences, TheHeadReadAsTargetStaysAtRest) {
  const skeleton::Model& m = stdlib_skeleton();
  solver::Problem p;
  const Eigen::Vector3d forward(0, 0, 1);
  p.constraints = {solver::place(m, site_id(m, "PA(r)"),
                                 solver::Target::expression(
                                     [&, chin = site_id(m, "CHIN")](const skeleton::Model& model, const kinematics::Data& d) {
                                       return Eigen::Vector3d(kinematics::site_position(model, d, chin) + forward);
                                     },
                                     {m.site(site_id(m, "CHIN")).bone}),
                                 "Place @PA(r) at @CHIN + <FWD | 1>")};
  const solver::Solution s = solver::solve(m, p, solver::SolverParams{});
  ASSERT_TRUE(s.accepted);
  const skeleton::Posture rest = rest_of(m);
  for (skeleton::DofId k : dofs_of(m, {"neck", "head"})) EXPECT_EQ(s.posture[k.index], rest[k.index]) << m.dofs[k].name;
}

TEST(SolverReferences, SubjectDofsAreTheSubjectsChains) {
  const skeleton::Model& m = stdlib_skeleton();
  const solver::DofMask owned = solver::subject_dofs(m, palm_on_other_shoulder(m));
  for (skeleton::DofId k : weak_arm(m)) EXPECT_FALSE(owned[k]);
  for (skeleton::DofId k : dofs_of(m, {"shoulder_r", "elbow_r", "wrist_r"})) EXPECT_TRUE(owned[k]);
}

TEST(SolverLeastEffort, ADofNoConstraintNeedsKeepsItsStart) {
  const skeleton::Model& m = stdlib_skeleton();
  solver::Problem p = palm_on_other_shoulder(m);
  p.start = random_posture(m, 7);
  const solver::Solution s = solver::solve(m, p, solver::SolverParams{});
  // Everything but the right arm and the trunk (held upright first: it is
  // put back at rest, not kept bent) keeps its start.
  skeleton::PerDof<char> moved(m.dofs.size(), 0);
  for (skeleton::DofId k : dofs_of(m, {"clavicle_r", "shoulder_r", "elbow_r", "wrist_r", "belly", "waist", "thorax"})) {
    moved[k] = 1;
  }
  for (skeleton::DofId k : m.dofs.ids()) {
    if (!moved[k]) {
      EXPECT_EQ(s.posture[k.index], p.start[k.index]) << m.dofs[k].name;
    }
  }
}

// The palm 3 units in front of the chest, facing down: the natural phase
// keeps it met and lowers the effort.
solver::Problem palm_down_in_front(const skeleton::Model& m) {
  kinematics::Data rest(m);
  kinematics::forward_kinematics(m, rest, skeleton::rest_posture(m));
  const Eigen::Vector3d chest = kinematics::site_position(m, rest, site_id(m, "CH(r)"));
  solver::Problem p;
  p.constraints = {
      solver::place(m, site_id(m, "PA(r)"), solver::Target::fixed(chest + Eigen::Vector3d(0, -1, 3)), "palm"),
      solver::orient_along(solver::Subject::normal(bone_axes(m, "palm(r)")),
                           solver::Target::fixed({0, -1, 0}), "palm down")};
  return p;
}

// palm_down_in_front solved without the natural phase, the group of its
// two constraints (with `params`), and a neutral effort context around rest.
struct SettleCase {
  const skeleton::Model& m = stdlib_skeleton();
  const solver::Problem p = palm_down_in_front(m);
  solver::Solution raw;
  std::vector<const solver::Constraint*> members;
  const solver::DofMask axial = solver::DofMask(m.dofs.size(), 0);
  const skeleton::Posture rest = skeleton::rest_posture(m);
  const solver::Comfort neutral = solver::neutral_comfort;
  solver::EffortContext context;

  SettleCase() {
    solver::SolverParams params;
    params.natural = false;
    raw = solver::solve(m, p, params);
    for (const solver::Constraint& c : p.constraints) members.push_back(&c);
    context.axial = &axial;
    context.rest = &rest;
    context.start = &rest;
    context.comfort = &neutral;
  }
  // The group points at `params`, which must outlive it.
  solver::Group group(const solver::SolverParams& params) const {
    return solver::make_group(m, members, solver::movable_dofs(m, p), params);
  }
};

TEST(SolverNatural, SettlingKeepsTheConstraintsMetAndLowersTheEffort) {
  const SettleCase k;
  ASSERT_TRUE(k.raw.accepted);
  const solver::SolverParams params;  // the group keeps a pointer to it
  const solver::Group g = k.group(params);
  solver::Workspace w(g);
  const solver::Settled s = solver::settle(g, w, k.raw.posture, k.context, 40);
  EXPECT_GT(s.iterations, 0);
  EXPECT_LT(s.effort_after, s.effort_before);
  EXPECT_DOUBLE_EQ(s.effort_after, solver::effort(g, k.context, s.posture));
  solver::ik_score(g, w, s.posture);
  EXPECT_TRUE(w.all_met);
  EXPECT_TRUE(dependencies::within_ranges(k.m, s.posture));
}

// A posture met only by the tolerances (its IK score under the group's
// acceptance) is brought nearer its targets before the walk (here of no
// step, so that only the tightening moves it): the walk's own steps stay in
// the null space and would keep it near that score.
TEST(SolverNatural, APostureMetOnlyByTheTolerancesIsTightenedFirst) {
  const SettleCase k;
  ASSERT_TRUE(k.raw.accepted);
  solver::SolverParams strict;
  strict.acceptance = 0.9999999;
  const solver::Group g = k.group(strict);
  solver::Workspace w(g);
  const double before = solver::ik_score(g, w, k.raw.posture);
  ASSERT_TRUE(w.all_met);
  ASSERT_LT(before, strict.acceptance);
  const solver::Settled s = solver::settle(g, w, k.raw.posture, k.context, 0);
  const double after = solver::ik_score(g, w, s.posture);
  EXPECT_GT(after, before);
  EXPECT_TRUE(w.all_met);
  EXPECT_TRUE(dependencies::within_ranges(k.m, s.posture));
}

}  // namespace
}  // namespace zebc::testing
