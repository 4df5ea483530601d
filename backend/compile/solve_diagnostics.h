// The diagnostics of solving (docs/language.md section 9), from the solver's
// verdicts on each constraint (ConstraintResult: met, score, residual,
// out_of_reach) and the joints it left on a bound. Each points at the
// constraint's source range, quotes its source text, and carries one note per
// level of its macro expansion ("in expansion of macro `#HS_U` called here").
//
//   Z0601 TargetOutOfReach       error    a Place target beyond its chain's reach, by how many cm
//   Z0602 ConstraintApproximate  warning  a constraint not met: its score and residual (cm or degrees)
//   Z0603 JointAtLimit           note     a joint on a bound that unmet constraints pull past it
//   Z0604 PostureBelowThreshold  warning  a key posture whose best IK score is under the threshold
//   Z0605 ConstraintNotSolvable  error    a constraint the solver could not be given (IrProblem::errors)
//   Z0606 BodyCollision          warning  two body parts of a key posture interpenetrating by more than 1 cm
//   Z0607 UnnaturalPosture       warning  met only unnaturally: the trunk moved though nothing asks it, an
//                                         elbow above its shoulder, a joint held on its stop (unnatural.h)
//
// Order: by key posture; within one, the unsolvable constraints, then each
// constraint in the problem's order (out of reach or approximate), then the
// joints at a limit, then its body collisions (Solution::collisions order),
// then its unnatural features (trunk, elbows, joints on a stop), then the
// key posture's own diagnostic. Nothing here re-decides whether a
// constraint is met: `met` and `out_of_reach` are the solver's. The one
// threshold of this file is the collision depth worth reporting (1 cm beyond
// the solver's soft-tissue allowance: shallower is within the capsules' error).
#pragma once

#include <string>
#include <vector>

#include "backend/compile/solve_module.h"
#include "backend/skeleton/model.h"
#include "backend/solver/params.h"
#include "frontend/diagnostics/diagnostic.h"
#include "frontend/source/source_manager.h"
#include "ir/ir.h"

namespace zebc::compile {

// One sign's diagnostics. `params` must be the ones it was solved with (the
// acceptance threshold is quoted; the reach is measured over the DOFs the
// solve moved).
std::vector<diag::Diagnostic> sign_diagnostics(const skeleton::Model& model, const ir::Sign& sign,
                                               const SolvedSign& solved, const solver::SolverParams& params,
                                               const SourceManager& sources);

// Every sign's, in module order: what `zebc compile` and `zebc check` report
// after solve_module.
std::vector<diag::Diagnostic> solving_diagnostics(const skeleton::Model& model, const ir::Module& module,
                                                  const SolvedModule& solved, const solver::SolverParams& params,
                                                  const SourceManager& sources);

// A constraint as the messages quote it, in backticks: its source text with
// runs of whitespace made one space and long texts cut with `...`; for a
// constraint expanded from a macro or a loop, the resolved subject follows:
// "`Place @T_TIP($h) at @I_TIP($h)` (`@T_TIP(r)`)".
std::string quote_constraint(const SourceManager& sources, const ir::Constraint& constraint);

// A score printed with four decimals, or more when four would round it up
// to `threshold` (0.99895 against 0.999 prints 0.99895, not 0.9990).
std::string format_score(double score, double threshold);

}  // namespace zebc::compile
