// How the passes name subjects and constraints in diagnostics, and the key
// that decides when two constraints have the same subject.
#pragma once

#include <string>
#include <variant>

#include "ir/ir.h"

namespace zebc::ir {

using Subject = std::variant<SiteRef, BoneVectorRef>;

// `@PA(r)`, `@ABST`, `@I_KN(l,2)`: a site as the language writes it, with the
// side resolved (`l`/`r`).
std::string describe(const SiteRef& site);
// `DIR!index(l,3)`, `NRM!palm(r)`.
std::string describe(const BoneVectorRef& vector);
std::string describe(const Subject& subject);
// `Place @PA(r)`, `Orient DIR!palm(r) along`, `Orient NRM!palm(l) _|_`.
std::string describe(const Constraint& constraint);

// Two subjects are the same iff their keys are equal: exact match of name,
// side and phalanx (a site and a bone vector never match). Sorting by key
// orders subjects deterministically.
std::string subject_key(const Subject& subject);

const char* kind_name(ConstraintKind kind);      // "place", "orient_along", "orient_perp"
const char* scope_name(Scope scope);             // "here", "keep", "kept"

}  // namespace zebc::ir
