#include "ir/passes/names.h"

#include <fmt/format.h>

namespace zebc::ir {
namespace {
std::string arguments(Side side, std::uint8_t phalanx) {
  if (side == Side::None && phalanx == 0) return "";
  if (phalanx == 0) return fmt::format("({})", side_letter(side));
  if (side == Side::None) return fmt::format("({})", phalanx);
  return fmt::format("({},{})", side_letter(side), phalanx);
}
}  // namespace

const char* kind_name(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::Place: return "place";
    case ConstraintKind::OrientAlong: return "orient_along";
    case ConstraintKind::OrientPerp: return "orient_perp";
  }
  return "place";
}

const char* scope_name(Scope scope) {
  switch (scope) {
    case Scope::Here: return "here";
    case Scope::Keep: return "keep";
    case Scope::Kept: return "kept";
  }
  return "here";
}

std::string describe(const SiteRef& site) {
  return "@" + site.name + arguments(site.side, site.phalanx);
}

std::string describe(const BoneVectorRef& vector) {
  return std::string(vector.kind == VectorKind::Dir ? "DIR!" : "NRM!") + vector.bone +
         arguments(vector.side, vector.phalanx);
}

std::string describe(const Subject& subject) {
  return std::visit([](const auto& s) { return describe(s); }, subject);
}

std::string describe(const Constraint& constraint) {
  switch (constraint.kind) {
    case ConstraintKind::Place: return "Place " + describe(constraint.subject);
    case ConstraintKind::OrientAlong: return "Orient " + describe(constraint.subject) + " along";
    case ConstraintKind::OrientPerp: return "Orient " + describe(constraint.subject) + " _|_";
  }
  return describe(constraint.subject);
}

std::string subject_key(const Subject& subject) {
  // describe() is injective: names are identifiers, so `@`, `!`, `(`, `,`
  // cannot occur inside them.
  return describe(subject);
}

}  // namespace zebc::ir
