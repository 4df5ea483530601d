// Both descent methods converge on easy cases; the parameters are validated.
#include <gtest/gtest.h>

#include "backend/solver/posture_distance.h"
#include "backend/solver/subproblems.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

class SolverMethods : public ::testing::TestWithParam<solver::Method> {};

TEST_P(SolverMethods, ConvergesFromANearbyStartWithoutExploration) {
  // No random draw: the descent alone brings the palm from a posture 15
  // degrees per DOF away from the target's back onto it.
  const skeleton::Model& m = kdl_arm();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const skeleton::Posture goal = random_posture(m, seed);
    skeleton::Posture start = goal;
    solver::RandomStream rng(seed);
    for (skeleton::DofId k : m.dofs.ids()) start[k.index] += rng.uniform() < 0.5 ? -15 : 15;
    dependencies::apply_all_dependencies(m, start);
    const KnownPosture known(m, goal);
    solver::Problem p;
    p.start = start;
    p.constraints = {known.place("PALM")};
    solver::SolverParams params;
    params.method = GetParam();
    params.exploration_count = 0;
    params.refine_count = 1;
    params.max_iterations = 500;
    params.acceptance = 0.999;
    const solver::Solution s = solver::solve(m, p, params);
    EXPECT_TRUE(s.accepted) << solver::method_name(GetParam()) << " seed " << seed << " score " << s.ik_score;
    EXPECT_GT(s.stats.iterations, 0);
    EXPECT_FALSE(s.stats.from_exploration);
  }
}

TEST_P(SolverMethods, OrientsThePalmOfTheFullSkeleton) {
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture known(m, random_posture(m, 31));
  solver::Problem p;
  p.constraints = {known.place("PA(r)"), known.along_nrm("palm(r)")};
  solver::SolverParams params;
  params.method = GetParam();
  params.max_iterations = 300;
  params.acceptance = 0.99;
  const solver::Solution s = solver::solve(m, p, params);
  EXPECT_GE(s.ik_score, 0.99) << solver::method_name(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Both, SolverMethods,
                         ::testing::Values(solver::Method::jacobian_transpose, solver::Method::damped_least_squares));

TEST(SolverParams, ValidationNamesTheField) {
  solver::SolverParams p;
  EXPECT_FALSE(solver::validate(p).has_value());
  p.refine_count = 0;
  ASSERT_TRUE(solver::validate(p).has_value());
  EXPECT_NE(solver::validate(p)->find("refine_count"), std::string::npos);
  p = {};
  p.acceptance = 1.5;
  EXPECT_NE(solver::validate(p)->find("acceptance"), std::string::npos);
  p = {};
  p.jobs = 0;
  EXPECT_NE(solver::validate(p)->find("jobs"), std::string::npos);
  EXPECT_THROW(solver::solve(kdl_arm(), solver::Problem{}, p), std::invalid_argument);
  p = {};
  p.straighten_steps = -1;
  EXPECT_NE(solver::validate(p)->find("straighten_steps"), std::string::npos);
  p.straighten_steps = 21;
  EXPECT_NE(solver::validate(p)->find("straighten_steps"), std::string::npos);
  p.straighten_steps = 20;
  EXPECT_FALSE(solver::validate(p).has_value());
  p = {};
  p.hold_trunk = true;
  EXPECT_FALSE(solver::validate(p).has_value());
  p.upright_first = false;
  EXPECT_NE(solver::validate(p)->find("hold_trunk"), std::string::npos);
  EXPECT_EQ(solver::parse_method("jt"), solver::Method::jacobian_transpose);
  EXPECT_EQ(solver::parse_selection("weighted"), solver::Selection::weighted);
  EXPECT_FALSE(solver::parse_method("simplex").has_value());
}

TEST(SolverScores, PlaceAlongAndPerpendicular) {
  const skeleton::Model& m = kdl_arm();
  kinematics::Data d(m);
  kinematics::forward_kinematics(m, d, skeleton::rest_posture(m));
  const skeleton::SiteId palm = site_id(m, "PALM");  // at (-2.24, -9.8, 0)
  const skeleton::BoneAxes tip = bone_axes(m, "tip");  // DIR world +X at rest
  const solver::Constraint c = solver::place(m, palm, solver::Target::fixed({-2.24, -9.8, 2}));
  EXPECT_NEAR(solver::evaluate(m, d, c, {-2.24, -9.8, 2}).score, std::exp(-2.0), 1e-12);
  EXPECT_NEAR(solver::evaluate(m, d, c, {-2.24, -9.8, 2}).residual, 2.0, 1e-12);
  const solver::Constraint along = solver::orient_along(solver::Subject::direction(tip), solver::Target::fixed({0, 1, 0}));
  EXPECT_NEAR(solver::evaluate(m, d, along, {0, 1, 0}).score, 0.5, 1e-12);
  EXPECT_NEAR(solver::evaluate(m, d, along, {0, 1, 0}).residual, 90.0, 1e-9);
  EXPECT_NEAR(solver::evaluate(m, d, along, {-1, 0, 0}).score, 0.0, 1e-12);
  const solver::Constraint perp = solver::orient_perp(solver::Subject::direction(tip), solver::Target::fixed({0, 1, 0}));
  EXPECT_NEAR(solver::evaluate(m, d, perp, {0, 1, 0}).score, 1.0, 1e-12);
  EXPECT_NEAR(solver::evaluate(m, d, perp, {1, 0, 0}).score, 0.0, 1e-12);
  EXPECT_NEAR(solver::evaluate(m, d, perp, {1, 0, 0}).residual, 90.0, 1e-9);
}

TEST(SolverDistance, ThesisPostureDistance) {
  const skeleton::Model& m = kdl_arm();
  skeleton::Posture a = skeleton::rest_posture(m), b = a;
  EXPECT_DOUBLE_EQ(solver::posture_distance(m, a, b), 0.0);
  b[6] = 90;  // elbow twist: about the forearm's own axis, which the distance ignores
  EXPECT_NEAR(solver::posture_distance(m, a, b), 0.0, 1e-12);
  b = a;
  b[5] = 90;  // elbow flexion swings the forearm by 90 degrees
  EXPECT_NEAR(solver::posture_distance(m, a, b), std::numbers::pi / 2, 1e-9);
  b[4] = 90;
  EXPECT_NEAR(solver::posture_distance(m, a, b), std::sqrt(2.0) * std::numbers::pi / 2, 1e-9);
}

TEST(SolverSubproblems, FingersRelativeToThePalmSplitFromTheArm) {
  const skeleton::Model& m = stdlib_skeleton();
  const KnownPosture known(m, random_posture(m, 8));
  const skeleton::BoneAxes palm = bone_axes(m, "palm(r)");
  const skeleton::BoneAxes index = bone_axes(m, "index(r,1)");
  // The known index direction, in the palm's frame: an expression rigid in the palm.
  const Eigen::Vector3d in_palm =
      kinematics::joint_rotation(known.data, palm.bone).conjugate() * kinematics::bone_direction(known.data, index);
  solver::Target relative = solver::Target::expression(
      [palm, in_palm](const skeleton::Model&, const kinematics::Data& d) {
        return Eigen::Vector3d(kinematics::joint_rotation(d, palm.bone) * in_palm);
      },
      {palm.bone}, palm.bone);
  solver::Problem p;
  p.constraints = {known.place("PA(r)"),
                   solver::orient_along(solver::Subject::direction(index), relative, "index in the palm frame"),
                   known.place("PA(l)")};
  const auto groups = solver::split_problem(m, p, true, true);
  ASSERT_EQ(groups.size(), 2u);  // both arms (they share the spine), the right index
  EXPECT_EQ(groups[1].constraints, std::vector<std::size_t>{1});
  for (skeleton::DofId k : groups[1].dofs) EXPECT_NE(m.dofs[k].name.find("index"), std::string::npos);
  EXPECT_EQ(solver::split_problem(m, p, false, true).size(), 1u);
  const solver::Solution s = solver::solve(m, p, solver::SolverParams{});
  EXPECT_EQ(s.stats.subproblems, 2);
  EXPECT_GE(s.ik_score, 0.999);
  for (const solver::ConstraintResult& c : s.constraints) EXPECT_TRUE(c.met) << c.label << " " << c.score << " " << c.residual;
  EXPECT_TRUE(dependencies::within_ranges(m, s.posture));
}

}  // namespace
}  // namespace zebc::testing
