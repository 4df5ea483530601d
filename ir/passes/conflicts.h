// Conflicting constraints (docs/language.md section 9), per key posture, after
// KEEP propagation. Two constraints of one key posture with the same subject
// (exact match of site or bone vector, see names.h):
//
//   Place S at P1, Place S at P2       P1 == P2: warning Z0533, else error Z0531
//   Orient V along D1, along D2        D1 == D2: warning Z0533, else error Z0532
//   Orient V along D1, _|_ D2          error Z0532, unless both are constant and
//                                      at right angles (then they agree)
//   Orient V _|_ D1, _|_ D2            D1 == D2: warning Z0533, else fine
//
// "==" is same_expression (expressions.h): constants compared numerically
// (directions after normalisation, parallel for `_|_`), anything else
// structurally. The diagnostic is on the later constraint with a note at the
// first one it clashes with. Kept copies (Scope::Kept) are skipped: two of
// them can only clash if their KEEP originals did, which is reported in the
// earlier key posture.
#pragma once

#include <vector>

#include "frontend/diagnostics/diagnostic.h"
#include "ir/ir.h"

namespace zebc::ir {

std::vector<diag::Diagnostic> find_conflicts(const Sign& sign);

}  // namespace zebc::ir
