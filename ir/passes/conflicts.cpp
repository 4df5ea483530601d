#include "ir/passes/conflicts.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "ir/passes/expressions.h"
#include "ir/passes/names.h"
#include "ir/passes/notes.h"

namespace zebc::ir {
namespace {

enum class Verdict { Fine, Repeated, Conflict };

// The constant unit direction of an orientation target, if it has one.
std::optional<Vec3> constant_direction(const Sign& sign, ExprId target) {
  auto v = fold_vector(sign, target);
  if (!v) return std::nullopt;
  return normalised(*v);
}

Verdict compare_directions(const Sign& sign, const Constraint& a, const Constraint& b) {
  auto da = constant_direction(sign, a.target);
  auto db = constant_direction(sign, b.target);
  bool a_along = a.kind == ConstraintKind::OrientAlong;
  bool b_along = b.kind == ConstraintKind::OrientAlong;
  if (fold_vector(sign, a.target) && !da) return Verdict::Fine;  // zero: semantic analysis reports it (Z0304)
  if (fold_vector(sign, b.target) && !db) return Verdict::Fine;
  if (a_along && b_along) {
    if (da && db) return nearly_equal(*da, *db) ? Verdict::Repeated : Verdict::Conflict;
    return same_expression(sign, a.target, b.target) ? Verdict::Repeated : Verdict::Conflict;
  }
  if (a_along != b_along) {
    if (da && db) return std::fabs(dot(*da, *db)) <= 1e-9 ? Verdict::Fine : Verdict::Conflict;
    return Verdict::Conflict;
  }
  // Both perpendicular: only a repetition is worth saying.
  if (da && db) return nearly_equal(std::fabs(dot(*da, *db)), 1.0) ? Verdict::Repeated : Verdict::Fine;
  return same_expression(sign, a.target, b.target) ? Verdict::Repeated : Verdict::Fine;
}

Verdict compare(const Sign& sign, const Constraint& a, const Constraint& b) {
  if (a.kind == ConstraintKind::Place && b.kind == ConstraintKind::Place)
    return same_expression(sign, a.target, b.target) ? Verdict::Repeated : Verdict::Conflict;
  if (a.kind == ConstraintKind::Place || b.kind == ConstraintKind::Place) return Verdict::Fine;
  return compare_directions(sign, a, b);
}

diag::Diagnostic report(const Sign& sign, std::size_t k, const Constraint& first, const Constraint& second,
                        Verdict verdict) {
  std::string subject = describe(second.subject);
  std::string where = posture_label(sign, k);
  diag::Diagnostic d;
  if (verdict == Verdict::Repeated) {
    bool place = second.kind == ConstraintKind::Place;
    d = place ? diag::msg::PlacedTwiceSame(second.range, subject, where)
              : diag::msg::OrientedTwiceSame(second.range, subject, where);
  } else if (second.kind == ConstraintKind::Place) {
    d = diag::msg::PlacedAtTwoPoints(second.range, subject, where);
  } else if (first.kind == second.kind) {
    d = diag::msg::OrientedAlongTwo(second.range, subject, where);
  } else {
    d = diag::msg::OrientedAlongAndPerpendicular(second.range, subject, where);
  }
  add_context_notes(d, second);
  std::string first_what =
      first.kind == ConstraintKind::Place ? diag::msg::FirstPlacedHere() : diag::msg::FirstOrientedHere();
  d.note(first_what, first.range.valid() ? std::optional<SourceRange>(first.range) : std::nullopt);
  add_context_notes(d, first, diag::msg::FirstOne());

  return d;
}

}  // namespace

std::vector<diag::Diagnostic> find_conflicts(const Sign& sign) {
  std::vector<diag::Diagnostic> out;
  for (std::size_t k = 0; k < sign.key_postures.size(); ++k) {
    // Constraints of this key posture by subject, in posture order.
    std::map<std::string, std::vector<ConstraintId>> by_subject;
    for (ConstraintId id : sign.key_postures[k].constraints) {
      if (!sign.constraints.contains(id)) continue;
      const Constraint& c = sign.constraint(id);
      if (c.scope == Scope::Kept) continue;
      by_subject[subject_key(c.subject)].push_back(id);
    }
    std::vector<std::pair<ConstraintId, diag::Diagnostic>> found;
    for (const auto& [key, ids] : by_subject) {
      for (std::size_t j = 1; j < ids.size(); ++j) {
        const Constraint& later = sign.constraint(ids[j]);
        // The first earlier constraint it clashes with; a conflict outranks
        // a repetition.
        std::optional<std::size_t> repeated;
        std::optional<std::size_t> conflict;
        for (std::size_t i = 0; i < j && !conflict; ++i) {
          Verdict v = compare(sign, sign.constraint(ids[i]), later);
          if (v == Verdict::Conflict) conflict = i;
          if (v == Verdict::Repeated && !repeated) repeated = i;
        }
        if (conflict)
          found.emplace_back(ids[j], report(sign, k, sign.constraint(ids[*conflict]), later, Verdict::Conflict));
        else if (repeated)
          found.emplace_back(ids[j], report(sign, k, sign.constraint(ids[*repeated]), later, Verdict::Repeated));
      }
    }
    // Report in the key posture's order, whatever the subjects' names.
    std::map<std::size_t, std::vector<diag::Diagnostic>> ordered;
    const auto& list = sign.key_postures[k].constraints;
    for (auto& [id, d] : found) {
      std::size_t pos = std::find(list.begin(), list.end(), id) - list.begin();
      ordered[pos].push_back(std::move(d));
    }
    for (auto& [pos, ds] : ordered)
      for (auto& d : ds) out.push_back(std::move(d));
  }
  return out;
}

}  // namespace zebc::ir
