// The IR passes, plain functions over a sign that return diagnostics
// (docs/architecture.md, "ir/"). run_passes runs them in the order they need:
//
//   1. propagate_keeps     KEEP constraints copied into the next key posture
//                          (keep_propagation.h)
//   2. find_conflicts      one site placed at two points, one vector oriented
//                          two ways (conflicts.h); before ordering, so "first"
//                          means first in the source
//   3. order_constraints   dependency graph: order, static substitution,
//                          live targets, cycles (dependency_graph.h)
//
// Contextual dependencies are bound by semantic analysis (the lowering),
// before these passes: targets arrive with the DEP values inlined.
#pragma once

#include <vector>

#include "frontend/diagnostics/diagnostic.h"
#include "ir/ir.h"
#include "ir/passes/conflicts.h"
#include "ir/passes/dependency_graph.h"
#include "ir/passes/keep_propagation.h"

namespace zebc::ir {

// Every pass on every sign of the module, diagnostics in sign order.
std::vector<diag::Diagnostic> run_passes(Module& module);
std::vector<diag::Diagnostic> run_passes(Sign& sign);

}  // namespace zebc::ir
