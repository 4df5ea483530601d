// Context shared by the passes' diagnostics.
#pragma once

#include <cstddef>
#include <string>

#include "frontend/diagnostics/diagnostic.h"
#include "frontend/diagnostics/messages.h"
#include "ir/ir.h"

namespace zebc::ir {

// "key posture 2 of `immeuble`" (1-based, as a linguist counts them).
std::string posture_label(const Sign& sign, std::size_t key_posture);

// One note per level of the constraint's expansion stack, innermost first:
// "in expansion of macro `#wrench` called here", "in this `For` loop"; and,
// for a kept copy, where the KEEP constraint was declared.
void add_context_notes(diag::Diagnostic& d, const Constraint& c, const std::string& prefix = "");

}  // namespace zebc::ir
