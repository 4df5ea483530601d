// The solver's comfort hook backed by the fitted comfort model
// (stdlib/comfort.json, docs/anatomy.md section 5): a posture's comfort is the
// geometric mean of its per-DOF comforts over the DOFs the model knows
// (spine, clavicles, shoulders, elbows); the others are not scored.
#pragma once

#include "backend/comfort/comfort_model.h"
#include "backend/skeleton/model.h"
#include "backend/solver/solve.h"

namespace zebc::compile {

// The hook keeps its own scorer: `comfort` and `model` need not outlive it.
solver::Comfort comfort_hook(const skeleton::Model& model, const comfort::ComfortModel& comfort);

}  // namespace zebc::compile
