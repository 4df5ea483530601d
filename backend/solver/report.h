// The solver's verdict on a posture (solve.cpp's last stage): every
// constraint's score, residual and whether it is met or out of reach, the
// joints on a bound, the collisions left, the comfort; and why a group
// needed the trunk.
#pragma once

#include <vector>

#include "backend/solver/group_solve.h"
#include "backend/solver/result.h"

namespace zebc::solver {

// `moves`: per model DOF, whether the solve moved it (the reach is measured
// over the moving chain; only those DOFs can be at a limit).
Solution report(const Model& model, const Problem& problem, const DofMask& moves, Posture posture,
                const SolverParams& p, const Comfort& comfort, const Collisions& collisions);

// The constraint of `members` furthest from met at `posture` (its residual
// over its tolerance), as an index into `problem`, with its residual there;
// -1 if all are met.
TrunkNeed worst_unmet(const Model& model, const Problem& problem, const std::vector<const Constraint*>& members,
                      const Posture& posture, const SolverParams& p);

}  // namespace zebc::solver
