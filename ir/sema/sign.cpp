// One SEQUENCE: its `End` name, its declarations (DEPs bound to their
// defaults or overrides, sign-level aliases), the timeline's shape, and the
// expansion of each key posture and transition.
#include <functional>

#include <fmt/format.h>

#include "ir/sema/lowerer.h"
#include "ir/sema/suggest.h"

namespace zebc::sema {

void Lowerer::check_end_name(const ast::Sequence& seq) {
  if (!seq.end_name) {
    const SourceRange end{seq.range.file, seq.range.end, seq.range.end};
    auto d = diag::msg::EndOmitsName(end, seq.name);
    d.fixit({diag::FixIt::Kind::Insert, end, fmt::format(" \"{}\"", seq.name), diag::msg::InsertSequenceName()});
    report(std::move(d));
  } else if (*seq.end_name != seq.name) {
    auto d = diag::msg::EndClosesOther(seq.end_name_range, *seq.end_name, seq.name);
    d.note(diag::msg::SequenceNamedHere(), seq.name_range);
    d.fixit({diag::FixIt::Kind::Replace, seq.end_name_range, fmt::format("\"{}\"", seq.name),
             diag::msg::ReplaceWithSequenceName()});
    report(std::move(d));
  }
}

bool Lowerer::check_timeline(const ast::Sequence& seq) {
  auto range_of = [](const ast::TimelineElement& el) {
    return std::visit([](const auto& x) { return x.range; }, el);
  };
  bool ok = true;
  if (seq.timeline.empty()) {
    report(diag::msg::NoKeyPosture(seq.name_range, seq.name));
    return false;
  }
  for (std::size_t i = 0; i < seq.timeline.size(); ++i) {
    bool key = std::holds_alternative<ast::KeyPosture>(seq.timeline[i]);
    bool want_key = i % 2 == 0;
    if (key == want_key) continue;
    ok = false;
    const SourceRange at = range_of(seq.timeline[i]);
    auto d = i == 0 ? diag::msg::StartsWithTransition(at)
             : key  ? diag::msg::TwoKeyPostures(at)
                    : diag::msg::TwoTransitions(at);
    if (i > 0) d.label(range_of(seq.timeline[i - 1]), diag::msg::AfterThisOne());
    report(std::move(d));
    return false;  // once out of step, every later element would be reported
  }
  if (ok && std::holds_alternative<ast::Transition>(seq.timeline.back())) {
    report(diag::msg::EndsWithTransition(range_of(seq.timeline.back())));
    ok = false;
  }
  return ok;
}

std::optional<double> Lowerer::duration(ast::ExprId id, SourceRange element) {
  (void)element;
  auto v = eval(id);
  if (!v) return std::nullopt;
  auto d = constant_number(*v, diag::msg::ADuration());
  if (!d) return std::nullopt;
  if (*d < 0) {
    report(diag::msg::DurationNegative(v->range, *d));
    return std::nullopt;
  }
  return d;
}

// An override evaluated in its own text with no alias or variable in scope
// (only earlier DEPs); a bare site is a point.
std::optional<Value> Lowerer::eval_override(const Override& o) {
  const ast::File* saved = file_;
  file_ = o.file;
  Frame isolated;
  isolated.barrier = true;
  frames_.push_back(std::move(isolated));
  auto ov = eval(o.expr);
  frames_.pop_back();
  file_ = saved;
  if (ov && ov->type == ir::Type::Site) ov = coerce(*ov, ir::Type::Point, "");
  return ov;
}

// Every override of `dep` applied to `binding`, converted to the default's
// type by the coercions used everywhere, but a mismatch reported as an
// override's.
void Lowerer::apply_overrides(const ast::Dep& dep, ir::DepBinding& binding) {
  for (Override& o : overrides) {
    if (o.name != dep.name) continue;
    o.matched = true;
    auto ov = eval_override(o);
    if (!ov) continue;
    std::size_t before = diags_.error_count();
    auto converted = ov;
    if (ov->type != binding.type) {
      bool allowed = (binding.type == ir::Type::Length && ov->type == ir::Type::Number) ||
                     (binding.type == ir::Type::Vector &&
                      (ov->type == ir::Type::Direction || ov->type == ir::Type::BoneVector)) ||
                     (binding.type == ir::Type::Direction &&
                      (ov->type == ir::Type::Vector || ov->type == ir::Type::BoneVector));
      converted = allowed ? coerce(*ov, binding.type, diag::msg::TheOverride()) : std::nullopt;
      if (!allowed) {
        auto d = diag::msg::OverrideOfType(ov->range, dep.name, ir::type_name(ov->type), ir::type_name(binding.type));
        d.note(diag::msg::DepDeclaredWithType(dep.name, ir::type_name(binding.type)), dep.name_range);
        report(std::move(d));
      }
    }
    if (converted && diags_.error_count() == before) {
      binding.value = converted->expr;
      binding.overridden = true;
      binding.override_source = o.source;
    }
  }
}

// One `DEP`: its default (a bare site is a point), then its overrides.
void Lowerer::declare_dep(const ast::Dep& dep) {
  if (auto it = dep_index_.find(dep.name); it != dep_index_.end()) {
    auto d = diag::msg::DepAlreadyDeclared(dep.name_range, dep.name);
    d.note(diag::msg::FirstDeclaredHere(), sign_.deps[it->second].declared);
    report(std::move(d));
    return;
  }
  auto value = eval(dep.value);
  if (!value) {
    poisoned_deps_.insert(dep.name);
    return;
  }
  if (value->type == ir::Type::Site) value = coerce(*value, ir::Type::Point, "");
  ir::DepBinding binding;
  binding.name = dep.name;
  binding.type = value->type;
  binding.value = value->expr;
  binding.declared = dep.name_range;
  apply_overrides(dep, binding);
  dep_index_[dep.name] = sign_.deps.size();
  sign_.deps.push_back(std::move(binding));
}

void Lowerer::declare(const ast::Sequence& seq) {
  for (const ast::Decl& decl : seq.decls) {
    if (const auto* alias_id = std::get_if<ast::StmtId>(&decl.node)) {
      const auto& alias = std::get<ast::AliasStmt>(file_->stmt(*alias_id).node);
      bind_alias(alias.name, eval(alias.value));
      continue;
    }
    declare_dep(std::get<ast::Dep>(decl.node));
  }
}

std::optional<ir::Sign> Lowerer::lower_sequence(const ast::File& file, const ast::Sequence& seq) {
  sign_ = ir::Sign{};
  sign_.name = seq.name;
  sign_.range = seq.range;
  sign_.handedness = options_.handedness;
  dep_index_.clear();
  poisoned_deps_.clear();
  frames_.assign(1, Frame{});
  file_ = &file;
  stack_.clear();
  macro_depth_ = 0;
  std::size_t errors_before = diags_.error_count();

  declare(seq);
  bool timeline_ok = check_timeline(seq);

  for (const ast::TimelineElement& el : seq.timeline) {
    constraints_in_block_ = statements_in_block_ = 0;
    block_aborted_ = false;
    if (const auto* kp = std::get_if<ast::KeyPosture>(&el)) {
      sign_.key_postures.emplace_back();
      key_posture_ = &sign_.key_postures.back();
      key_posture_->range = kp->range;
      block_ = Block::KeyPosture;
      if (auto d = duration(kp->duration, kp->range)) key_posture_->duration = *d;
      for (const ast::Section& section : kp->sections) {
        frames_.push_back(Frame{});  // aliases of a section end with it
        expand(section.stmts, section.label == ast::SectionLabel::Keep ? ir::Scope::Keep : ir::Scope::Here);
        frames_.pop_back();
      }
    } else {
      const auto& tr = std::get<ast::Transition>(el);
      sign_.transitions.emplace_back();
      transition_ = &sign_.transitions.back();
      transition_->range = tr.range;
      block_ = Block::Transition;
      if (auto d = duration(tr.duration, tr.range)) transition_->duration = *d;
      frames_.push_back(Frame{});
      expand(tr.stmts, ir::Scope::Here);
      frames_.pop_back();
    }
    key_posture_ = nullptr;
    transition_ = nullptr;
  }

  check_end_name(seq);  // after the body, so diagnostics come in source order
  for (const ir::DepBinding& dep : sign_.deps) {
    if (dep.used) continue;
    report(diag::msg::DepNeverRead(dep.declared, dep.name, seq.name));

  }
  if (!timeline_ok || diags_.error_count() > errors_before) return std::nullopt;
  compact();
  return std::move(sign_);
}

// Keeps only the expressions reachable from the constraints, the arcs and
// the DEPs (evaluation leaves the values of variables and aliases behind),
// renumbered in order of first use.
void Lowerer::compact() {
  ir::PerExpr<ir::Expr> kept;
  std::function<ir::ExprId(ir::ExprId)> move = [&](ir::ExprId id) -> ir::ExprId {
    ir::Expr e = sign_.exprs[id];
    std::visit(
        [&](auto& n) {
          using N = std::decay_t<decltype(n)>;
          if constexpr (std::is_same_v<N, ir::VectorOf>) {
            n.x = move(n.x);
            n.y = move(n.y);
            n.z = move(n.z);
          } else if constexpr (std::is_same_v<N, ir::Scaled>) {
            n.vector = move(n.vector);
            n.length = move(n.length);
          } else if constexpr (std::is_same_v<N, ir::Arith>) {
            n.lhs = move(n.lhs);
            if (n.rhs.valid()) n.rhs = move(n.rhs);
          }
        },
        e.node);
    return kept.push_back(std::move(e));
  };
  for (ir::DepBinding& d : sign_.deps) d.value = move(d.value);
  for (ir::Constraint& c : sign_.constraints) c.target = move(c.target);
  for (ir::Transition& t : sign_.transitions)
    for (ir::Arc& a : t.arcs) a.bulge = move(a.bulge);
  sign_.exprs = std::move(kept);
}

}  // namespace zebc::sema
