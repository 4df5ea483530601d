// The expression programs and their interpreter (ir/passes/expression_program.h):
// values and derivatives (against finite differences) on leaves that are
// smooth functions of a small posture, constant folding, the depth limit.
#include <gtest/gtest.h>

#include <cmath>

#include "ir/passes/expression_program.h"
#include "ir/passes/expressions.h"
#include "ir_builder.h"

namespace zebc::testing {
namespace {

constexpr int kDofs = 4;

// Leaves read a posture q of four DOFs: leaf i is a smooth function of q
// (sites `A` and `B`, the bone vector `DIR!bone`), its Jacobian exact.
class SmoothLeaves final : public ir::Leaves {
 public:
  SmoothLeaves(const ir::Sign& sign, const ir::Program& p, const Eigen::Vector4d& q) : sign_(sign), p_(p), q_(q) {}

  Eigen::Vector3d value(std::uint32_t leaf) const override {
    Eigen::Matrix3Xd unused;
    return value(leaf, unused);
  }
  Eigen::Vector3d value(std::uint32_t leaf, Eigen::Matrix3Xd& j) const override {
    const double a = q_[0], b = q_[1], c = q_[2], d = q_[3];
    j.setZero(3, kDofs);
    if (const auto* s = std::get_if<ir::SiteValue>(&sign_.expr(p_.leaves[leaf]).node); s && s->site.name == "A") {
      j << std::cos(a), 1, 0, 0,  //
          0, -std::sin(b) * c, std::cos(b), 0,  //
          c, 0, a, 2 * d;
      return {std::sin(a) + b, std::cos(b) * c, d * d + a * c};
    }
    if (std::holds_alternative<ir::SiteValue>(sign_.expr(p_.leaves[leaf]).node)) {  // B
      j << b, a, 0, 0,  //
          0, 0, std::cos(c), 0,  //
          0, 0, 0, 1;
      return {a * b, std::sin(c), 1 + d};
    }
    j << 0, 0, 0, 2 * d,  //
        -std::sin(a), 0, 0, 0,  //
        0, 1, 0, 0;
    return {d * d, std::cos(a), 2 + b};  // DIR!bone
  }

 private:
  const ir::Sign& sign_;
  const ir::Program& p_;
  Eigen::Vector4d q_;
};

// The sign under test, its nodes made here rather than by SignBuilder's
// helpers, which GCC's -Wmaybe-uninitialized misreads once inlined here.
struct Fixture {
  SourceManager sources;
  SignBuilder s{sources};
  ir::ExprId a = typed(ir::Type::Point, ir::SiteValue{site("A")});
  ir::ExprId b = typed(ir::Type::Point, ir::SiteValue{site("B")});
  ir::ExprId bone = typed(ir::Type::BoneVector, ir::BoneVectorValue{dir("bone", R)});

  [[gnu::noinline]] ir::ExprId typed(ir::Type t, ir::ExprNode n) {
    return s.sign.exprs.push_back({t, std::move(n), {}});
  }
  ir::ExprId number(double v) { return typed(ir::Type::Number, ir::ConstNumber{v}); }
  ir::ExprId vec(double x, double y, double z, ir::Type t = ir::Type::Vector) {
    return typed(t, ir::ConstVector{{x, y, z}});
  }
  ir::ExprId plus(ir::ExprId l, ir::ExprId r, ir::Type t = ir::Type::Point) {
    return typed(t, ir::Arith{ir::Op::Add, l, r});
  }
  ir::ExprId minus(ir::ExprId l, ir::ExprId r, ir::Type t = ir::Type::Point) {
    return typed(t, ir::Arith{ir::Op::Sub, l, r});
  }
  ir::ExprId scaled(ir::ExprId v, ir::ExprId len) { return typed(ir::Type::Vector, ir::Scaled{v, len}); }
};

// `e` under n negations.
ir::ExprId negated(Fixture& f, ir::ExprId e, int n) {
  for (int i = 0; i < n; ++i) e = f.typed(ir::Type::Vector, ir::Arith{ir::Op::Neg, e, {}});
  return e;
}

Eigen::Vector3d value_at(const ir::Sign& sign, const ir::Program& p, const Eigen::Vector4d& q) {
  return ir::evaluate(p, SmoothLeaves(sign, p, q)).vector;
}

// The interpreter's Jacobian against central differences of its values.
void expect_derivative(const ir::Sign& sign, ir::ExprId root) {
  const ir::Program p = ir::compile(sign, root, ir::Reading::Posture);
  ASSERT_TRUE(p.well_formed);
  const Eigen::Vector4d q(0.3, -0.7, 1.1, 0.4);
  Eigen::Matrix3Xd jacobian;
  const std::vector<int> cols = {0, 1, 2, 3};
  const Eigen::Vector3d v = ir::evaluate(p, SmoothLeaves(sign, p, q), cols, kDofs, jacobian).vector;
  EXPECT_EQ(v, value_at(sign, p, q));  // both modes, the same value
  const double h = 1e-6;
  for (int k = 0; k < kDofs; ++k) {
    Eigen::Vector4d up = q, down = q;
    up[k] += h;
    down[k] -= h;
    const Eigen::Vector3d fd = (value_at(sign, p, up) - value_at(sign, p, down)) / (2 * h);
    EXPECT_LT((jacobian.col(k) - fd).norm(), 1e-6) << "column " << k;
  }
}

TEST(ExpressionProgram, DerivativesMatchFiniteDifferences) {
  Fixture f;
  auto& s = f.s;
  // A site plus a constant, a difference, a negation, a constant minus a site.
  expect_derivative(s.sign, f.plus(f.a, f.vec(0, 0, 0.5)));
  expect_derivative(s.sign, f.minus(f.a, f.b, ir::Type::Vector));
  expect_derivative(s.sign, negated(f, f.bone, 1));
  expect_derivative(s.sign, f.minus(f.vec(1, 2, 3), f.a, ir::Type::Vector));
  // `<V | L>`, scalings either side, a direction (normalised with its derivative).
  expect_derivative(s.sign, f.scaled(f.minus(f.a, f.b, ir::Type::Vector), f.number(2)));
  expect_derivative(s.sign, f.typed(ir::Type::Vector, ir::Arith{ir::Op::Mul, f.number(3), f.bone}));
  expect_derivative(s.sign, f.typed(ir::Type::Vector, ir::Arith{ir::Op::Mul, f.bone, f.number(-2)}));
  expect_derivative(s.sign, f.typed(ir::Type::Direction, ir::Arith{ir::Op::Sub, f.a, f.b}));
  // Two varying terms at two levels: derivatives in separate registers.
  const ir::ExprId left = f.minus(f.a, f.b, ir::Type::Vector);
  const ir::ExprId right = f.minus(f.bone, f.plus(f.a, f.b, ir::Type::Vector), ir::Type::Vector);
  const ir::ExprId both = f.plus(left, f.scaled(right, f.number(0.5)), ir::Type::Vector);
  expect_derivative(s.sign, both);
  EXPECT_GE(ir::compile(s.sign, both, ir::Reading::Posture).registers, 3);
  // A TargetOf reads its constraint's target.
  const ir::ConstraintId placed = s.place(site("PA", R), f.plus(f.a, f.vec(1, 0, 0)));
  expect_derivative(s.sign, f.plus(f.typed(ir::Type::Point, ir::TargetOf{placed}), f.bone));
}

TEST(ExpressionProgram, ConstantsFoldWhileCompiling) {
  Fixture f;
  auto& s = f.s;
  // `@A + (2 * <1,2,3> - <1,0,0>)`: the constant part is one instruction.
  const ir::ExprId k = f.minus(f.typed(ir::Type::Vector, ir::Arith{ir::Op::Mul, f.number(2), f.vec(1, 2, 3)}),
                               f.vec(1, 0, 0), ir::Type::Vector);
  const ir::Program p = ir::compile(s.sign, f.plus(f.a, k), ir::Reading::Posture);
  ASSERT_EQ(p.code.size(), 3u);
  EXPECT_EQ(p.code[1].code, ir::Code::Constant);
  EXPECT_EQ(p.constants[p.code[1].a].vector, Eigen::Vector3d(1, 4, 6));
  EXPECT_EQ(p.leaves, std::vector<ir::ExprId>{f.a});
  EXPECT_FALSE(p.rigid);  // a constant vector other than zero
  EXPECT_TRUE(ir::compile(s.sign, f.plus(f.a, f.vec(0, 0, 0)), ir::Reading::Posture).rigid);
}

TEST(ExpressionProgram, FoldConstantIsTheInterpretersValue) {
  Fixture f;
  auto& s = f.s;
  auto vector = [&](ir::ExprId id) { return ir::fold_vector(s.sign, id); };
  EXPECT_EQ(vector(f.scaled(f.vec(3, 0, 4), f.number(10))), (ir::Vec3{6, 0, 8}));
  EXPECT_EQ(vector(negated(f, f.vec(1, -2, 0), 1)), (ir::Vec3{-1, 2, -0.0}));
  const auto n = ir::fold_constant(s.sign, f.typed(ir::Type::Number, ir::Arith{ir::Op::Mul, f.number(3),
                                                                               f.number(0.5)}));
  ASSERT_TRUE(n && std::holds_alternative<double>(*n));
  EXPECT_EQ(std::get<double>(*n), 1.5);
  const ir::ExprId parts = f.typed(ir::Type::Vector, ir::VectorOf{f.number(1), f.number(2), f.number(3)});
  EXPECT_EQ(vector(parts), (ir::Vec3{1, 2, 3}));
  // A direction is as written for the passes, a unit vector for the solver.
  const ir::ExprId d = f.vec(0, 3, 4, ir::Type::Direction);
  EXPECT_EQ(vector(d), (ir::Vec3{0, 3, 4}));
  const ir::Program unit = ir::compile(s.sign, d, ir::Reading::Posture);
  ASSERT_TRUE(unit.constant());
  EXPECT_EQ(unit.constants.front().vector, Eigen::Vector3d(0, 0.6, 0.8));
  // Not constants: reads, no direction, operands the operator does not take.
  EXPECT_FALSE(vector(f.plus(f.a, f.vec(1, 0, 0))));
  EXPECT_FALSE(vector(f.typed(ir::Type::Point, ir::TargetOf{s.place(site("PA", R), f.vec(1, 0, 0))})));
  EXPECT_FALSE(vector(f.scaled(f.vec(0, 0, 0), f.number(1))));
  EXPECT_FALSE(vector(f.typed(ir::Type::Vector, ir::Arith{ir::Op::Mul, f.vec(1, 0, 0), f.vec(1, 0, 0)})));
  EXPECT_FALSE(vector(f.plus(f.number(1), f.vec(1, 0, 0), ir::Type::Vector)));
  EXPECT_FALSE(vector(ir::ExprId{}));
}

TEST(ExpressionProgram, NestingPastTheLimitIsMalformed) {
  Fixture f;
  auto& s = f.s;
  auto chain = [&](int n) { return negated(f, f.bone, n); };
  // The root at depth 0: the leaf under kMaxExpressionDepth negations is the deepest allowed.
  const ir::Program deepest = ir::compile(s.sign, chain(ir::kMaxExpressionDepth), ir::Reading::Posture);
  EXPECT_TRUE(deepest.well_formed);
  const ir::Program past = ir::compile(s.sign, chain(ir::kMaxExpressionDepth + 1), ir::Reading::Posture);
  EXPECT_FALSE(past.well_formed);
  // Too deep a constant is no constant.
  EXPECT_FALSE(ir::fold_vector(s.sign, negated(f, f.vec(1, 0, 0), ir::kMaxExpressionDepth + 1)));
  // A TargetOf that reads itself never ends: malformed.
  const ir::ConstraintId next{static_cast<std::uint32_t>(s.sign.constraints.size())};  // the id place() gives
  const ir::ExprId self = f.typed(ir::Type::Point, ir::TargetOf{next});
  s.place(site("PA", R), self);
  EXPECT_FALSE(ir::compile(s.sign, self, ir::Reading::Posture).well_formed);
}

}  // namespace
}  // namespace zebc::testing
