// KEEP propagation along the timeline (docs/language.md section 4).
//
// A `KEEP` constraint of key posture k holds over k, over transition k (the
// one that follows), and over key posture k+1, unless k+1 constrains the same
// site or bone vector itself (any constraint of k+1 with that subject, HERE or
// KEEP, replaces it). Concretely, for each KEEP constraint C of k that k+1
// does not replace:
//   - a copy of C with Scope::Kept and `origin` = C is appended to
//     Sign::constraints and listed first in key posture k+1 (copies in the
//     order of k, before k+1's own constraints);
//   - C is listed in Transition k's `kept`.
// A replaced KEEP is in neither: it cannot hold during a transition that ends
// where k+1 moves its subject elsewhere.
// Kept copies do not propagate further: a constraint holds two key postures
// at most unless the next one says KEEP again.
//
// Run it before order_constraints (a kept copy takes C's target as written,
// then the dependency pass of k+1 substitutes k+1's values into it). Running
// it twice adds nothing.
#pragma once

#include <vector>

#include "frontend/diagnostics/diagnostic.h"
#include "ir/ir.h"

namespace zebc::ir {

// Never reports anything today; returns diagnostics like every pass.
std::vector<diag::Diagnostic> propagate_keeps(Sign& sign);

}  // namespace zebc::ir
