// Statements: expansion of macros and For loops into constraints and arcs.
//
// Hygiene: a macro's arguments are evaluated in the caller's scope, then the
// body runs in a barrier frame holding only its parameters, so a body never
// sees (or captures) the caller's variables and aliases; an inner For var or
// alias shadows an outer one of the same name for the body only.
#include <fmt/format.h>

#include "ir/sema/lowerer.h"
#include "frontend/source/overloaded.h"

namespace zebc::sema {
namespace {

// Each expanded statement counts against this many times the constraint cap,
// so loops that produce nothing (aliases only) are bounded too.
constexpr std::size_t kStatementsPerConstraint = 10;


}  // namespace

void Lowerer::expand(const std::vector<ast::StmtId>& stmts, ir::Scope scope) {
  for (ast::StmtId id : stmts) {
    if (block_aborted_) return;
    expand_stmt(id, scope);
  }
}

bool Lowerer::count_statement(SourceRange at, bool constraint) {
  if (block_aborted_) return false;
  ++statements_in_block_;
  if (constraint) ++constraints_in_block_;
  std::size_t cap = options_.max_constraints_per_key_posture;
  if (constraints_in_block_ > cap || statements_in_block_ > cap * kStatementsPerConstraint) {
    block_aborted_ = true;
    report(diag::msg::ExpansionStopped(at, block_ == Block::KeyPosture ? "key posture" : "transition",
                                       constraints_in_block_ > cap ? cap : cap * kStatementsPerConstraint,
                                       constraints_in_block_ > cap ? "constraints" : "statements"));
    return false;
  }
  return true;
}

bool Lowerer::in_block(Block wanted, const char* what, SourceRange at) {
  if (block_ == wanted) return true;
  // Two kinds of block: a statement is in the wrong one.
  report(wanted == Block::Transition ? diag::msg::BelongsInTransition(at, what)
                                     : diag::msg::BelongsInKeyPosture(at, what));

  return false;
}

void Lowerer::add_constraint(ir::ConstraintKind kind, ir::Scope scope, Value subject, Value target, SourceRange at) {
  ir::Constraint c;
  c.kind = kind;
  c.scope = scope;
  const ir::ExprNode& node = sign_.exprs[subject.expr].node;
  if (const auto* s = std::get_if<ir::SiteValue>(&node)) c.subject = s->site;
  else c.subject = std::get<ir::BoneVectorValue>(node).vector;
  c.target = target.expr;
  c.range = at;
  c.expansion.assign(stack_.rbegin(), stack_.rend());
  key_posture_->constraints.push_back(sign_.constraints.push_back(std::move(c)));
}

void Lowerer::expand_stmt(ast::StmtId id, ir::Scope scope) {
  const ast::Stmt& stmt = file_->stmt(id);
  SourceRange at = stmt.range;
  using ir::ConstraintKind;
  std::visit(Overloaded{
                 [&](const ast::PlaceStmt& s) {
                   expand_constraint(ConstraintKind::Place, s.site, s.point,
                                     {diag::msg::SubjectOfPlace(), diag::msg::TargetOfPlace()}, at, scope);
                 },
                 [&](const ast::OrientAlongStmt& s) {
                   expand_constraint(ConstraintKind::OrientAlong, s.vector, s.direction,
                                     {diag::msg::SubjectOfOrient(), diag::msg::DirectionOfOrientAlong()}, at, scope);
                 },
                 [&](const ast::OrientPerpStmt& s) {
                   expand_constraint(ConstraintKind::OrientPerp, s.vector, s.direction,
                                     {diag::msg::SubjectOfOrient(), diag::msg::DirectionOfOrientPerpendicular()}, at,
                                     scope);
                 },
                 [&](const ast::CallStmt& s) {
                   if (count_statement(at, false)) expand_call(s, at, scope);
                 },
                 [&](const ast::ForStmt& s) {
                   if (count_statement(at, false)) expand_for(s, at, scope);
                 },
                 [&](const ast::AliasStmt& s) {
                   if (count_statement(at, false)) bind_alias(s.name, eval(s.value));
                 },
                 [&](const ast::AccelStmt& s) { expand_accel(s, at); },
                 [&](const ast::ArcStmt& s) { expand_arc(s, at); },
             },
             stmt.node);
}

void Lowerer::expand_constraint(ir::ConstraintKind kind, ast::ExprId subject, ast::ExprId target,
                                const Roles& roles, SourceRange at, ir::Scope scope) {
  const bool place = kind == ir::ConstraintKind::Place;
  if (!in_block(Block::KeyPosture, place ? "Place" : "Orient", at) || !count_statement(at, true)) return;
  auto s = eval(subject);
  auto t = eval(target);
  if (s) s = coerce(*s, place ? ir::Type::Site : ir::Type::BoneVector, roles.subject);
  if (t) t = coerce(*t, place ? ir::Type::Point : ir::Type::Direction, roles.target);
  if (s && t) add_constraint(kind, scope, *s, *t, at);
}

void Lowerer::expand_accel(const ast::AccelStmt& accel, SourceRange at) {
  if (!in_block(Block::Transition, "Accel", at) || !count_statement(at, false)) return;
  auto v = eval(accel.value);
  if (!v) return;
  if (auto k = constant_number(*v, diag::msg::ValueOfAccel())) transition_->accel = *k;
}

void Lowerer::expand_arc(const ast::ArcStmt& s, SourceRange at) {
  if (!in_block(Block::Transition, "Arc", at) || !count_statement(at, true)) return;
  auto site = eval(s.site);
  auto bulge = eval(s.bulge);
  if (site) site = coerce(*site, ir::Type::Site, diag::msg::SubjectOfArc());
  if (bulge) bulge = coerce(*bulge, ir::Type::Vector, diag::msg::BulgeOfArc());
  if (!site || !bulge) return;
  ir::Arc arc;
  arc.site = std::get<ir::SiteValue>(sign_.exprs[site->expr].node).site;
  arc.bulge = bulge->expr;
  arc.range = at;
  transition_->arcs.push_back(std::move(arc));
}

void Lowerer::expand_call(const ast::CallStmt& call, SourceRange at, ir::Scope scope) {
  auto it = macros_.find(call.macro);
  if (it == macros_.end()) {
    std::vector<std::string> names;
    for (const auto& [k, v] : macros_) names.push_back(k);
    unknown(diag::msg::UnknownMacroNamed(call.name_range, call.macro), call.macro, names, "#");
    return;
  }
  const ast::Macro& m = *it->second.macro;
  if (call.args.size() != m.params.size()) {
    auto d = diag::msg::MacroArgumentCount(at, m.name, m.params.size(), m.params.size() == 1 ? "" : "s",
                                           call.args.size());
    d.note(diag::msg::MacroDefinedHere(m.name), m.name_range);
    report(std::move(d));
    return;
  }
  if (macro_depth_ >= options_.max_macro_depth) {
    report(diag::msg::MacroDepthExceeded(call.name_range, m.name, options_.max_macro_depth));
    block_aborted_ = true;  // every sibling call would recurse the same way
    return;
  }
  // Arguments in the caller's scope.
  Frame frame;
  frame.barrier = true;
  bool ok = true;
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    auto v = eval(call.args[i]);
    if (v) frame.variables[m.params[i].name] = *v;
    else ok = false;
  }
  if (!ok) return;
  const ast::File* caller = file_;
  file_ = it->second.file;
  frames_.push_back(std::move(frame));
  stack_.push_back({m.name, at});
  ++macro_depth_;
  expand(m.body, scope);
  --macro_depth_;
  stack_.pop_back();
  frames_.pop_back();
  file_ = caller;
}

void Lowerer::expand_for(const ast::ForStmt& loop, SourceRange at, ir::Scope scope) {
  std::vector<Value> values;
  for (ast::ExprId e : loop.values) {
    auto v = eval(e);
    if (!v) return;
    values.push_back(*v);
  }
  SourceRange header{at.file, at.begin, loop.var_range.end};
  for (const Value& v : values) {
    if (block_aborted_) return;
    Frame frame;
    frame.variables[loop.var] = v;
    frames_.push_back(std::move(frame));
    stack_.push_back({"", header});
    expand(loop.body, scope);
    stack_.pop_back();
    frames_.pop_back();
  }
}

}  // namespace zebc::sema
