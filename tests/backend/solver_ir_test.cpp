// The first integration with the IR: a hand-built key posture's constraints
// become a Problem (names mapped through the skeleton vocabulary, targets
// fixed, live or expressions, TargetOf followed) and solve.
#include <gtest/gtest.h>

#include "backend/solver/ir_problem.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

ir::ExprId add(ir::Sign& s, ir::Type type, ir::ExprNode node) {
  return s.exprs.push_back(ir::Expr{type, std::move(node), {}});
}
ir::ConstraintId add(ir::Sign& s, ir::ConstraintKind kind, std::variant<ir::SiteRef, ir::BoneVectorRef> subject,
                     ir::ExprId target) {
  ir::Constraint c;
  c.kind = kind;
  c.subject = std::move(subject);
  c.target = target;
  return s.constraints.push_back(std::move(c));
}

TEST(SolverIr, KeyPostureBecomesAProblemAndSolves) {
  const skeleton::Model& m = stdlib_skeleton();
  kinematics::Data rest(m);
  kinematics::forward_kinematics(m, rest, skeleton::rest_posture(m));
  const Eigen::Vector3d st = kinematics::site_position(m, rest, site_id(m, "ST"));

  ir::Sign sign;
  // Place @PA(r) at a point in front of the chest (constants only: fixed).
  const ir::ExprId point = add(sign, ir::Type::Point, ir::ConstVector{{st.x() - 1, st.y() - 1, st.z() + 4}});
  const ir::ConstraintId palm = add(sign, ir::ConstraintKind::Place, ir::SiteRef{"PA", ir::Side::Right, 0}, point);
  // Place @PA(l) at the right palm's target + <LEFT | medium>: TargetOf and Scaled.
  const ir::ExprId of = add(sign, ir::Type::Point, ir::TargetOf{palm});
  const ir::ExprId left = add(sign, ir::Type::Direction, ir::ConstVector{{1, 0, 0}});
  const ir::ExprId medium = add(sign, ir::Type::Length, ir::ConstNumber{1.0});
  const ir::ExprId offset = add(sign, ir::Type::Vector, ir::Scaled{left, medium});
  const ir::ExprId beside = add(sign, ir::Type::Point, ir::Arith{ir::Op::Add, of, offset});
  const ir::ConstraintId other = add(sign, ir::ConstraintKind::Place, ir::SiteRef{"PA", ir::Side::Left, 0}, beside);
  // The left palm's normal along the right palm's normal, negated: a live expression.
  const ir::ExprId nrm = add(sign, ir::Type::BoneVector,
                             ir::BoneVectorValue{ir::BoneVectorRef{ir::VectorKind::Nrm, "palm", ir::Side::Right, 0}});
  const ir::ExprId facing = add(sign, ir::Type::Direction, ir::Arith{ir::Op::Neg, nrm, {}});
  const ir::ConstraintId face = add(sign, ir::ConstraintKind::OrientAlong,
                                    ir::BoneVectorRef{ir::VectorKind::Nrm, "palm", ir::Side::Left, 0}, facing);
  // The right index tip on the right thumb tip: a live, differentiated site.
  const ir::ExprId thumb = add(sign, ir::Type::Site, ir::SiteValue{ir::SiteRef{"T_TIP", ir::Side::Right, 0}});
  const ir::ConstraintId pinch = add(sign, ir::ConstraintKind::Place, ir::SiteRef{"I_TIP", ir::Side::Right, 0}, thumb);
  // An unknown site is reported and left out.
  const ir::ExprId nowhere = add(sign, ir::Type::Site, ir::SiteValue{ir::SiteRef{"NOWHERE", ir::Side::None, 0}});
  const ir::ConstraintId bad = add(sign, ir::ConstraintKind::Place, ir::SiteRef{"I_TIP", ir::Side::Left, 0}, nowhere);

  ir::KeyPosture key;
  key.constraints = {palm, other, face, pinch, bad};
  const solver::IrProblem p = solver::problem_from_key_posture(m, sign, key);
  ASSERT_EQ(p.errors.size(), 1u);
  EXPECT_EQ(p.errors[0].constraint, bad);
  EXPECT_NE(p.errors[0].message.find("NOWHERE"), std::string::npos);
  ASSERT_EQ(p.problem.constraints.size(), 4u);
  EXPECT_EQ(p.ids, (std::vector<ir::ConstraintId>{palm, other, face, pinch}));
  EXPECT_EQ(p.problem.constraints[0].target.source, solver::Target::Source::fixed);
  EXPECT_EQ(p.problem.constraints[1].target.source, solver::Target::Source::fixed);  // TargetOf of constants folds
  EXPECT_NEAR((p.problem.constraints[1].target.value - (p.problem.constraints[0].target.value + Eigen::Vector3d(1, 0, 0))).norm(), 0, 1e-12);
  EXPECT_EQ(p.problem.constraints[2].target.source, solver::Target::Source::expression);
  EXPECT_EQ(p.problem.constraints[3].target.source, solver::Target::Source::site);
  EXPECT_EQ(solver::skeleton_key(ir::BoneVectorRef{ir::VectorKind::Dir, "index", ir::Side::Left, 3}), "index(l,3)");

  // The pinch reads the thumb tip, and the thumb has no constraint of its
  // own: by default it would be held (a reference) where the start has it.
  // Here the live target itself is under test, so it is a handle.
  solver::SolverParams params;
  params.hold_references = false;
  const solver::Solution s = solver::solve(m, p.problem, params);
  EXPECT_TRUE(dependencies::within_ranges(m, s.posture));
  for (const solver::ConstraintResult& c : s.constraints) EXPECT_GE(c.score, 0.99) << c.label;
}

// An expression target's Jacobian (the interpreter's, per degree) against
// central differences of its value, on the stdlib skeleton at a random
// posture: a point built from a site and a bone vector, and a direction.
TEST(SolverIr, ExpressionTargetJacobiansMatchFiniteDifferences) {
  const skeleton::Model& m = stdlib_skeleton();
  ir::Sign sign;
  const ir::ExprId tip = add(sign, ir::Type::Point, ir::SiteValue{ir::SiteRef{"T_TIP", ir::Side::Right, 0}});
  const ir::BoneVectorRef index{ir::VectorKind::Dir, "index", ir::Side::Right, 3};
  const ir::ExprId along = add(sign, ir::Type::BoneVector, ir::BoneVectorValue{index});
  const ir::ExprId half = add(sign, ir::Type::Length, ir::ConstNumber{0.5});
  const ir::ExprId offset = add(sign, ir::Type::Vector, ir::Scaled{along, half});
  const ir::ExprId point = add(sign, ir::Type::Point, ir::Arith{ir::Op::Add, tip, offset});
  const ir::ExprId palm = add(sign, ir::Type::Point, ir::SiteValue{ir::SiteRef{"PA", ir::Side::Left, 0}});
  const ir::ExprId towards = add(sign, ir::Type::Direction, ir::Arith{ir::Op::Sub, palm, tip});
  ir::KeyPosture key;
  key.constraints = {add(sign, ir::ConstraintKind::Place, ir::SiteRef{"I_TIP", ir::Side::Left, 0}, point),
                     add(sign, ir::ConstraintKind::OrientAlong,
                         ir::BoneVectorRef{ir::VectorKind::Nrm, "palm", ir::Side::Left, 0}, towards)};
  const solver::IrProblem p = solver::problem_from_key_posture(m, sign, key);
  ASSERT_EQ(p.problem.constraints.size(), 2u);
  const skeleton::Posture q = skeleton::Posture::Random(m.dof_count()) * 20;
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, q);
  std::vector<int> cols(static_cast<std::size_t>(m.dof_count()));
  for (int k = 0; k < m.dof_count(); ++k) cols[static_cast<std::size_t>(k)] = k;
  for (const solver::Constraint& c : p.problem.constraints) {
    ASSERT_EQ(c.target.source, solver::Target::Source::expression);
    Eigen::Matrix3Xd jacobian = Eigen::Matrix3Xd::Zero(3, m.dof_count());
    c.target.jacobian(m, data, cols, jacobian);
    EXPECT_GT(jacobian.norm(), 0);
    const double h = 1e-4;  // degrees
    for (int k = 0; k < m.dof_count(); ++k) {
      skeleton::Posture up = q, down = q;
      up[k] += h;
      down[k] -= h;
      kinematics::Data du(m), dd(m);
      kinematics::forward_kinematics(m, du, up);
      kinematics::forward_kinematics(m, dd, down);
      const Eigen::Vector3d fd = (c.target.evaluate(m, du) - c.target.evaluate(m, dd)) / (2 * h);
      EXPECT_LT((jacobian.col(k) - fd).norm(), 1e-6) << "DOF " << k;
    }
  }
}

}  // namespace
}  // namespace zebc::testing
