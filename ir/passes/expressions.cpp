#include "ir/passes/expressions.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "frontend/source/overloaded.h"
#include "ir/passes/expression_program.h"

namespace zebc::ir {
namespace {

bool same_ref(const Sign& sign, ExprId a, ExprId b, int depth);

bool same_node(const Sign& sign, const Expr& x, const Expr& y, int depth) {
  if (x.node.index() != y.node.index()) return false;
  return std::visit(
      Overloaded{
          [&](const ConstNumber& p) { return nearly_equal(p.value, std::get<ConstNumber>(y.node).value); },
          [&](const ConstVector& p) { return nearly_equal(p.value, std::get<ConstVector>(y.node).value); },
          [&](const SiteValue& p) { return p.site == std::get<SiteValue>(y.node).site; },
          [&](const BoneVectorValue& p) { return p.vector == std::get<BoneVectorValue>(y.node).vector; },
          [&](const VectorOf& p) {
            const auto& q = std::get<VectorOf>(y.node);
            return same_ref(sign, p.x, q.x, depth) && same_ref(sign, p.y, q.y, depth) &&
                   same_ref(sign, p.z, q.z, depth);
          },
          [&](const Scaled& p) {
            const auto& q = std::get<Scaled>(y.node);
            return same_ref(sign, p.vector, q.vector, depth) && same_ref(sign, p.length, q.length, depth);
          },
          [&](const Arith& p) {
            const auto& q = std::get<Arith>(y.node);
            if (p.op != q.op || !same_ref(sign, p.lhs, q.lhs, depth)) return false;
            return p.op == Op::Neg || same_ref(sign, p.rhs, q.rhs, depth);
          },
          [&](const TargetOf& p) { return p.constraint == std::get<TargetOf>(y.node).constraint; },
      },
      x.node);
}

bool same_ref(const Sign& sign, ExprId a, ExprId b, int depth) {
  if (a == b) return true;
  if (!sign.exprs.contains(a) || !sign.exprs.contains(b)) return false;
  // Expression trees from sema are shallow; a bound keeps a pathological
  // input from exhausting the stack (deeper trees compare as different).
  if (depth > 512) return false;
  auto ca = fold_constant(sign, a);
  auto cb = fold_constant(sign, b);
  if (ca && cb) {
    if (ca->index() != cb->index()) return false;
    if (auto* n = std::get_if<double>(&*ca)) return nearly_equal(*n, std::get<double>(*cb));
    return nearly_equal(std::get<Vec3>(*ca), std::get<Vec3>(*cb));
  }
  if (ca || cb) return false;
  return same_node(sign, sign.expr(a), sign.expr(b), depth + 1);
}
}  // namespace

std::vector<ExprId> children(const Expr& expr) {
  return std::visit(Overloaded{
                        [](const VectorOf& v) { return std::vector<ExprId>{v.x, v.y, v.z}; },
                        [](const Scaled& s) { return std::vector<ExprId>{s.vector, s.length}; },
                        [](const Arith& a) {
                          return a.op == Op::Neg ? std::vector<ExprId>{a.lhs}
                                                 : std::vector<ExprId>{a.lhs, a.rhs};
                        },
                        [](const auto&) { return std::vector<ExprId>{}; },
                    },
                    expr.node);
}

void for_each_node(const Sign& sign, ExprId root, const std::function<void(ExprId, const Expr&)>& visit) {
  std::unordered_set<ExprId> seen;
  std::vector<ExprId> stack{root};
  while (!stack.empty()) {
    ExprId id = stack.back();
    stack.pop_back();
    if (!sign.exprs.contains(id) || !seen.insert(id).second) continue;
    const Expr& e = sign.expr(id);
    visit(id, e);
    auto kids = children(e);
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
  }
}

std::optional<ConstantValue> fold_constant(const Sign& sign, ExprId id) {
  // The passes ask about every node: a leaf is answered as its program
  // would be, without compiling one (a constant is its value, a read none).
  if (!sign.exprs.contains(id)) return std::nullopt;
  const ExprNode& node = sign.expr(id).node;
  if (const auto* n = std::get_if<ConstNumber>(&node)) return ConstantValue(n->value);
  if (const auto* v = std::get_if<ConstVector>(&node)) return ConstantValue(v->value);
  if (std::holds_alternative<SiteValue>(node) || std::holds_alternative<BoneVectorValue>(node) ||
      std::holds_alternative<TargetOf>(node))
    return std::nullopt;
  // The expression's program, read as the passes read it: constant when
  // it compiles to one constant.
  const Program program = compile(sign, id, Reading::Constant);
  if (!program.constant() || !program.defined) return std::nullopt;
  const Value& v = program.constants.front();
  if (program.code.front().number) return ConstantValue(v.number);
  return ConstantValue(Vec3{v.vector.x(), v.vector.y(), v.vector.z()});
}

std::optional<Vec3> fold_vector(const Sign& sign, ExprId id) {
  auto c = fold_constant(sign, id);
  if (!c || !std::holds_alternative<Vec3>(*c)) return std::nullopt;
  return std::get<Vec3>(*c);
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& v) { return std::sqrt(dot(v, v)); }

std::optional<Vec3> normalised(const Vec3& v) {
  double n = norm(v);
  if (!(n > 1e-12) || !std::isfinite(n)) return std::nullopt;
  const double k = 1 / n;
  return Vec3{v[0] * k, v[1] * k, v[2] * k};
}

bool nearly_equal(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

bool nearly_equal(const Vec3& a, const Vec3& b) {
  return nearly_equal(a[0], b[0]) && nearly_equal(a[1], b[1]) && nearly_equal(a[2], b[2]);
}

bool same_expression(const Sign& sign, ExprId a, ExprId b) { return same_ref(sign, a, b, 0); }

}  // namespace zebc::ir
