// Expressions: name resolution, type checking (docs/language.md section 5) and
// constant folding, producing typed IR expressions.
#include <cmath>

#include <fmt/format.h>

#include "ir/passes/expressions.h"
#include "ir/sema/lowerer.h"

namespace zebc::sema {
namespace {

using ir::Type;

bool is_numeric(Type t) { return t == Type::Number || t == Type::Length; }
bool is_vector(Type t) { return t == Type::Vector || t == Type::Direction || t == Type::BoneVector; }
bool is_point(Type t) { return t == Type::Point || t == Type::Site; }

struct Word {
  const char* name;
  Type type;
  std::array<double, 3> value;  // a length in value[0]
};
// The builtin words: size words (docs/language.md section 5, [choice] 0.5, 1, 2)
// and the named directions (frame: +Y up, +Z forward, +X the signer's left).
constexpr Word kWords[] = {
    {"small", Type::Length, {0.5, 0, 0}}, {"medium", Type::Length, {1, 0, 0}}, {"large", Type::Length, {2, 0, 0}},
    {"UP", Type::Direction, {0, 1, 0}},   {"DOWN", Type::Direction, {0, -1, 0}}, {"FWD", Type::Direction, {0, 0, 1}},
    {"BWD", Type::Direction, {0, 0, -1}}, {"LEFT", Type::Direction, {1, 0, 0}}, {"RIGHT", Type::Direction, {-1, 0, 0}},
};
constexpr const char* kHands[] = {"s", "w", "l", "r"};

std::string an(Type t) {
  std::string n = ir::type_name(t);
  bool vowel = !n.empty() && std::string("aeiou").find(n[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + n;
}

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

const char* op_verb(ast::BinaryOp op) {
  switch (op) {
    case ast::BinaryOp::Add: return "add";
    case ast::BinaryOp::Sub: return "subtract";
    case ast::BinaryOp::Mul: return "multiply";
  }
  return "combine";
}

}  // namespace

// ------------------------------------------------------------ construction

ir::ExprId Lowerer::add(Type type, ir::ExprNode node, SourceRange range) {
  return sign_.exprs.push_back(ir::Expr{type, std::move(node), range});
}

// Folded by the IR's constant folding, that is by the expression
// interpreter (ir/passes/expression_program.h), so that an operator's
// arithmetic is the solver's, written once.
ir::ExprId Lowerer::add_folded(Type type, ir::ExprNode node, SourceRange range) {
  const ir::ExprId id = add(type, std::move(node), range);
  for (ir::ExprId c : ir::children(sign_.exprs[id])) {
    if (!as_number(c) && !as_vector(c)) return id;
  }
  if (auto v = ir::fold_constant(sign_, id)) {
    if (const double* n = std::get_if<double>(&*v)) sign_.exprs[id].node = ir::ConstNumber{*n};
    else sign_.exprs[id].node = ir::ConstVector{std::get<ir::Vec3>(*v)};
  }
  return id;
}

ir::ExprId Lowerer::copy(ir::ExprId id) {
  ir::Expr e = sign_.exprs[id];
  std::visit(
      [&](auto& n) {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, ir::VectorOf>) {
          n.x = copy(n.x);
          n.y = copy(n.y);
          n.z = copy(n.z);
        } else if constexpr (std::is_same_v<N, ir::Scaled>) {
          n.vector = copy(n.vector);
          n.length = copy(n.length);
        } else if constexpr (std::is_same_v<N, ir::Arith>) {
          n.lhs = copy(n.lhs);
          if (n.rhs.valid()) n.rhs = copy(n.rhs);
        }
      },
      e.node);
  return add(e.type, std::move(e.node), e.range);
}

Value Lowerer::fresh(const Value& v, SourceRange at) {
  Value out = v;
  out.range = at;
  if (v.type != Type::Hand) out.expr = copy(v.expr);
  return out;
}

const ir::ConstNumber* Lowerer::as_number(ir::ExprId id) const {
  return std::get_if<ir::ConstNumber>(&sign_.exprs[id].node);
}
const ir::ConstVector* Lowerer::as_vector(ir::ExprId id) const {
  return std::get_if<ir::ConstVector>(&sign_.exprs[id].node);
}

// ------------------------------------------------------------ scope

const Value* Lowerer::lookup_variable(const std::string& name) const {
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    auto found = it->variables.find(name);
    if (found != it->variables.end()) return &found->second;
    if (it->barrier) break;
  }
  return nullptr;
}

const Value* Lowerer::lookup_alias(const std::string& name) const {
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    auto found = it->aliases.find(name);
    if (found != it->aliases.end()) return &found->second;
    if (it->barrier) break;
  }
  return nullptr;
}

bool Lowerer::alias_poisoned(const std::string& name) const {
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    if (it->aliases.count(name)) return false;
    if (it->poisoned.count(name)) return true;
    if (it->barrier) break;
  }
  return false;
}

void Lowerer::bind_alias(const std::string& name, std::optional<Value> v) {
  Frame& f = frames_.back();
  if (v) {
    f.aliases[name] = *v;
    f.poisoned.erase(name);
  } else {
    f.aliases.erase(name);
    f.poisoned.insert(name);
  }
}

std::vector<std::string> Lowerer::names_in_scope(bool variables) const {
  std::vector<std::string> out;
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    for (const auto& [k, v] : variables ? it->variables : it->aliases) out.push_back(k);
    if (it->barrier) break;
  }
  if (!variables) {
    for (const Word& w : kWords) out.push_back(w.name);
    for (const char* h : kHands) out.push_back(h);
  }
  return out;
}

// ------------------------------------------------------------ coercion

std::optional<Value> Lowerer::coerce(Value v, Type expected, const std::string& what) {
  Type found = v.type;
  auto retag = [&](Type t) {
    v.type = t;
    if (v.expr.valid()) sign_.exprs[v.expr].type = t;
    return v;
  };
  if (found == expected) return v;
  if (expected == Type::Length && found == Type::Number) return retag(Type::Length);
  if (expected == Type::Vector && (found == Type::Direction || found == Type::BoneVector)) return retag(Type::Vector);
  if (expected == Type::Point && found == Type::Site) return retag(Type::Point);
  if (expected == Type::Direction && (found == Type::Vector || found == Type::BoneVector)) {
    if (const auto* c = as_vector(v.expr)) {
      double n = norm(c->value);
      if (n < 1e-12) {
        report(diag::msg::ZeroVectorDirection(v.range, what));
        return std::nullopt;
      }
      auto& value = std::get<ir::ConstVector>(sign_.exprs[v.expr].node).value;
      for (double& x : value) x /= n;
    }
    return retag(Type::Direction);
  }
  auto d = diag::msg::MustBeFound(v.range, what, an(expected), an(found));
  if (expected == Type::Site && found == Type::Point) d.note(diag::msg::OnlySitesArePlaced());
  if (expected == Type::BoneVector && is_vector(found)) d.note(diag::msg::OnlyBoneVectorsAreOriented());
  report(std::move(d));
  return std::nullopt;
}

std::optional<double> Lowerer::constant_number(const Value& v, const std::string& what) {
  if (!is_numeric(v.type)) {
    report(diag::msg::MustBeANumber(v.range, what, an(v.type)));
    return std::nullopt;
  }
  if (const auto* c = as_number(v.expr)) return c->value;
  // Unreachable in the language as it stands (every number folds to a
  // constant: numbers have no non-constant source), kept as a type error
  // should a non-constant number source ever be added.
  report(diag::msg::MustBeAConstantNumber(v.range, what));
  return std::nullopt;
}

// ------------------------------------------------------------ expressions

std::optional<Value> Lowerer::eval(ast::ExprId id) {
  const ast::Expr& e = file_->expr(id);
  SourceRange at = e.range;
  return std::visit(
      [&](const auto& n) -> std::optional<Value> {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, ast::NumberExpr>) {
          return Value{Type::Number, add(Type::Number, ir::ConstNumber{n.value}, at), ir::Side::None, at};
        } else if constexpr (std::is_same_v<N, ast::IdentExpr>) {
          return eval_ident(n, at);
        } else if constexpr (std::is_same_v<N, ast::SiteExpr>) {
          return eval_site(n, at);
        } else if constexpr (std::is_same_v<N, ast::BoneVectorExpr>) {
          return eval_bone(n, at);
        } else if constexpr (std::is_same_v<N, ast::VectorExpr>) {
          return eval_vector(n, at);
        } else if constexpr (std::is_same_v<N, ast::ScaledVectorExpr>) {
          return eval_scaled(n, at);
        } else if constexpr (std::is_same_v<N, ast::DepRefExpr>) {
          return eval_dep_ref(n, at);
        } else if constexpr (std::is_same_v<N, ast::VarRefExpr>) {
          if (const Value* v = lookup_variable(n.name)) return fresh(*v, at);
          unknown(diag::msg::UnknownVariableNamed(at, n.name), n.name, names_in_scope(true), "$");
          return std::nullopt;
        } else if constexpr (std::is_same_v<N, ast::BinaryExpr>) {
          return eval_binary(n, at);
        } else if constexpr (std::is_same_v<N, ast::NegExpr>) {
          return eval_neg(n, at);
        } else if constexpr (std::is_same_v<N, ast::ParenExpr>) {
          auto v = eval(n.inner);
          if (v) v->range = at;
          return v;
        } else {
          // ErrorExpr: the parser reported it; lowering never runs on such a file.
          return std::nullopt;
        }
      },
      e.node);
}

// `<x, y, z>`: each component a number; a constant vector when all three are.
std::optional<Value> Lowerer::eval_vector(const ast::VectorExpr& n, SourceRange at) {
  std::optional<Value> parts[3] = {eval(n.x), eval(n.y), eval(n.z)};
  const char* axis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!parts[i]) return std::nullopt;
    if (!is_numeric(parts[i]->type)) {
      report(diag::msg::ComponentMustBeANumber(parts[i]->range, axis[i], an(parts[i]->type)));
      return std::nullopt;
    }
  }
  return Value{Type::Vector, add_folded(Type::Vector, ir::VectorOf{parts[0]->expr, parts[1]->expr, parts[2]->expr}, at),
               ir::Side::None, at};
}

// `<V | L>`: the direction of V scaled to the length L; folded when both are
// constant.
std::optional<Value> Lowerer::eval_scaled(const ast::ScaledVectorExpr& n, SourceRange at) {
  auto v = eval(n.vector);
  auto l = eval(n.length);
  if (!v || !l) return std::nullopt;
  if (!is_vector(v->type)) {
    report(diag::msg::ScaledVectorMustBeAVector(v->range, an(v->type)));
    return std::nullopt;
  }
  v = coerce(*v, Type::Direction, diag::msg::VectorOfScaled());
  l = l ? coerce(*l, Type::Length, diag::msg::LengthOfScaled()) : l;
  if (!v || !l) return std::nullopt;
  // Constant, V is already a unit direction (the coercion normalised it):
  // the value is V times L (normalising V again could change its last bit).
  if (as_vector(v->expr) && as_number(l->expr))
    return Value{Type::Vector, add_folded(Type::Vector, ir::Arith{ir::Op::Mul, v->expr, l->expr}, at),
                 ir::Side::None, at};
  return Value{Type::Vector, add(Type::Vector, ir::Scaled{v->expr, l->expr}, at), ir::Side::None, at};
}

// `[name]`: the sign's dependency, marked used.
std::optional<Value> Lowerer::eval_dep_ref(const ast::DepRefExpr& n, SourceRange at) {
  auto it = dep_index_.find(n.name);
  if (it == dep_index_.end() && poisoned_deps_.count(n.name)) return std::nullopt;
  if (it == dep_index_.end()) {
    std::vector<std::string> names;
    for (const auto& [k, i] : dep_index_) names.push_back(k);
    unknown(diag::msg::UnknownDepNamed(n.name_range, n.name), n.name, names, "");
    return std::nullopt;
  }
  ir::DepBinding& dep = sign_.deps[it->second];
  dep.used = true;
  return Value{dep.type, copy(dep.value), ir::Side::None, at};
}

std::optional<Value> Lowerer::eval_ident(const ast::IdentExpr& e, SourceRange at) {
  for (const Word& w : kWords) {
    if (e.name != w.name) continue;
    if (w.type == Type::Length) return Value{Type::Length, add(Type::Length, ir::ConstNumber{w.value[0]}, at), ir::Side::None, at};
    return Value{Type::Direction, add(Type::Direction, ir::ConstVector{w.value}, at), ir::Side::None, at};
  }
  bool right = options_.handedness == ir::Handedness::Right;
  if (e.name == "s") return Value{Type::Hand, {}, right ? ir::Side::Right : ir::Side::Left, at};
  if (e.name == "w") return Value{Type::Hand, {}, right ? ir::Side::Left : ir::Side::Right, at};
  if (e.name == "l") return Value{Type::Hand, {}, ir::Side::Left, at};
  if (e.name == "r") return Value{Type::Hand, {}, ir::Side::Right, at};
  if (const Value* v = lookup_alias(e.name)) return fresh(*v, at);
  if (alias_poisoned(e.name)) return std::nullopt;  // its error is already reported
  unknown(diag::msg::UnknownNameNamed(at, e.name), e.name, names_in_scope(false), "");
  return std::nullopt;
}

bool Lowerer::eval_body_args(const std::vector<ast::ExprId>& args, const vocabulary::Entry& entry,
                             const std::string& shown, SourceRange at, ir::Side& side, std::uint8_t& phalanx) {
  const vocabulary::Form* form = entry.form_with(args.size());
  if (form == nullptr) {
    std::string forms;
    for (const auto& f : entry.forms) forms += (forms.empty() ? "`" : ", `") + vocabulary::usage(shown, f) + "`";
    report(diag::msg::FormArgumentCount(at, shown, args.size(), args.size() == 1 ? "" : "s", forms));
    return false;
  }
  side = ir::Side::None;
  phalanx = 0;
  if (!args.empty()) {
    auto hand = eval(args[0]);
    if (!hand) return false;
    if (hand->type != Type::Hand) {
      report(diag::msg::FirstArgumentMustBeAHand(hand->range, shown, an(hand->type)));
      return false;
    }
    side = hand->side;
  }
  if (args.size() == 2) {
    auto n = eval(args[1]);
    if (!n) return false;
    auto value = constant_number(*n, diag::msg::PhalanxOf(shown));
    if (!value) return false;
    if (*value != std::floor(*value) || *value < form->phalanx_min || *value > form->phalanx_max) {
      report(diag::msg::PhalanxRange(n->range, *value, shown, form->phalanx_min, form->phalanx_max));
      return false;
    }
    phalanx = static_cast<std::uint8_t>(*value);
  }
  return true;
}

std::optional<Value> Lowerer::eval_site(const ast::SiteExpr& e, SourceRange at) {
  const vocabulary::Entry* entry = vocab_.site(e.name);
  if (entry == nullptr) {
    unknown(diag::msg::UnknownSiteNamed(e.name_range, e.name), e.name, vocab_.site_names(), "@");
    return std::nullopt;
  }
  ir::SiteRef ref{e.name, ir::Side::None, 0};
  if (!eval_body_args(e.args, *entry, "@" + e.name, at, ref.side, ref.phalanx)) return std::nullopt;
  return Value{Type::Site, add(Type::Site, ir::SiteValue{ref}, at), ir::Side::None, at};
}

std::optional<Value> Lowerer::eval_bone(const ast::BoneVectorExpr& e, SourceRange at) {
  const vocabulary::Entry* entry = vocab_.bone(e.bone);
  const char* prefix = e.kind == ast::BoneVectorKind::Nrm ? "NRM!" : e.kind == ast::BoneVectorKind::Dir ? "DIR!" : "!";
  if (entry == nullptr) {
    unknown(diag::msg::UnknownBoneNamed(e.bone_range, e.bone), e.bone, vocab_.bone_names(), "");

    return std::nullopt;
  }
  ir::BoneVectorRef ref{e.kind == ast::BoneVectorKind::Nrm ? ir::VectorKind::Nrm : ir::VectorKind::Dir, e.bone,
                        ir::Side::None, 0};
  if (!eval_body_args(e.args, *entry, prefix + e.bone, at, ref.side, ref.phalanx)) return std::nullopt;
  return Value{Type::BoneVector, add(Type::BoneVector, ir::BoneVectorValue{ref}, at), ir::Side::None, at};
}

std::optional<Value> Lowerer::eval_binary(const ast::BinaryExpr& e, SourceRange at) {
  auto l = eval(e.lhs);
  auto r = eval(e.rhs);
  if (!l || !r) return std::nullopt;
  Type a = l->type, b = r->type;
  std::optional<Type> result;
  switch (e.op) {
    case ast::BinaryOp::Add:
      if (is_point(a) && is_vector(b)) result = Type::Point;
      else if (is_vector(a) && is_point(b)) result = Type::Point;
      else if (is_vector(a) && is_vector(b)) result = Type::Vector;
      else if (is_numeric(a) && is_numeric(b)) result = a == Type::Length || b == Type::Length ? Type::Length : Type::Number;
      break;
    case ast::BinaryOp::Sub:
      if (is_point(a) && is_vector(b)) result = Type::Point;
      else if (is_point(a) && is_point(b)) result = Type::Vector;
      else if (is_vector(a) && is_vector(b)) result = Type::Vector;
      else if (is_numeric(a) && is_numeric(b)) result = a == Type::Length || b == Type::Length ? Type::Length : Type::Number;
      break;
    case ast::BinaryOp::Mul:
      if ((is_numeric(a) && is_vector(b)) || (is_vector(a) && is_numeric(b))) result = Type::Vector;
      else if (is_numeric(a) && is_numeric(b)) result = a == Type::Length || b == Type::Length ? Type::Length : Type::Number;
      break;
  }
  if (!result) {
    auto d = diag::msg::CannotCombine(at, op_verb(e.op), an(a), an(b));
    d.label(l->range, diag::msg::ThisIs(an(a)));
    d.label(r->range, diag::msg::ThisIs(an(b)));
    report(std::move(d));
    return std::nullopt;
  }
  // Operands as the result sees them: sites read as points, directions and
  // bone vectors as vectors.
  auto operand = [&](Value& v) {
    if (v.type == Type::Site) v = *coerce(v, Type::Point, "");
  };
  operand(*l);
  operand(*r);
  ir::Op op = e.op == ast::BinaryOp::Add ? ir::Op::Add : e.op == ast::BinaryOp::Sub ? ir::Op::Sub : ir::Op::Mul;
  return Value{*result, add_folded(*result, ir::Arith{op, l->expr, r->expr}, at), ir::Side::None, at};
}

std::optional<Value> Lowerer::eval_neg(const ast::NegExpr& e, SourceRange at) {
  auto v = eval(e.operand);
  if (!v) return std::nullopt;
  if (!is_numeric(v->type) && !is_vector(v->type)) {
    auto d = diag::msg::CannotNegate(at, an(v->type));
    d.label(v->range, diag::msg::ThisIs(an(v->type)));

    report(std::move(d));
    return std::nullopt;
  }
  // -direction stays a direction; -bone vector is a vector.
  Type t = v->type == Type::BoneVector ? Type::Vector : v->type;
  return Value{t, add_folded(t, ir::Arith{ir::Op::Neg, v->expr, {}}, at), ir::Side::None, at};
}

}  // namespace zebc::sema
