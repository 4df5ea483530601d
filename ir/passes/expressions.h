// What the passes need to know about target expressions: their children,
// what they read, their value when they read nothing, and whether two of
// them are the same expression.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <variant>
#include <vector>

#include "ir/ir.h"

namespace zebc::ir {


// The direct sub-expressions of a node, in order (x, y, z; vector, length;
// lhs, rhs).
std::vector<ExprId> children(const Expr& expr);

// Calls `visit` once for every distinct node reachable from `root` (targets
// may share sub-expressions: a DEP's value is read wherever `[name]` is).
void for_each_node(const Sign& sign, ExprId root, const std::function<void(ExprId, const Expr&)>& visit);

// The value of an expression that reads nothing (no site, bone vector or
// other constraint's target): a number or a vector, computed by the
// expression interpreter (expression_program.h, Reading::Constant).
// Directions are not normalised here; `<V | L>` is V normalised then
// scaled. nullopt when the expression reads something, is undefined
// (`<0,0,0> | 1`) or malformed (operands an operator does not take, nesting
// past kMaxExpressionDepth).
using Vec3 = std::array<double, 3>;
using ConstantValue = std::variant<double, Vec3>;
std::optional<ConstantValue> fold_constant(const Sign& sign, ExprId id);
std::optional<Vec3> fold_vector(const Sign& sign, ExprId id);

double norm(const Vec3& v);
double dot(const Vec3& a, const Vec3& b);
// v / |v|, or nullopt for a (numerically) zero vector.
std::optional<Vec3> normalised(const Vec3& v);

// Numbers equal to within a relative 1e-9 (what "the same constant" means
// in diagnostics: sema's size words and the user's decimals are exact).
bool nearly_equal(double a, double b);
bool nearly_equal(const Vec3& a, const Vec3& b);

// The same expression: equal constants (numerically) where both sides fold,
// otherwise the same node kind reading the same things with equal children.
// Source ranges and types are ignored.
bool same_expression(const Sign& sign, ExprId a, ExprId b);

}  // namespace zebc::ir
