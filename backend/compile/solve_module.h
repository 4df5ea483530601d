// Solving a whole IR module: every sign's key postures, in timeline order,
// each one starting from the previous one's solution (continuity). This is
// the seam between the solver and what consumes its results: the solving
// diagnostics (solve_diagnostics.h), the animation and the emitters.
#pragma once

#include <cstdint>
#include <vector>

#include "backend/skeleton/model.h"
#include "backend/solver/ir_problem.h"
#include "backend/solver/params.h"
#include "backend/solver/result.h"
#include "backend/solver/solve.h"
#include "ir/ir.h"

namespace zebc::compile {

struct SolvedKeyPosture {
  std::uint32_t key_posture = 0;  // index into ir::Sign::key_postures
  solver::IrProblem problem;       // problem.ids[i] is the IR constraint of solution.constraints[i]
  solver::Solution solution;
};

struct SolvedSign {
  std::uint32_t sign = 0;  // index into ir::Module::signs
  std::vector<SolvedKeyPosture> key_postures;  // one per ir key posture, in order
};

struct SolvedModule {
  std::vector<SolvedSign> signs;  // one per ir sign, in order
};

// Each sign is solved as one sequence (solver::solve_sequence): the first
// key posture starts from the rest posture. Deterministic for a given
// params.seed whatever params.jobs. Throws std::invalid_argument on invalid
// params (check solver::validate first).
SolvedModule solve_module(const skeleton::Model& model, const ir::Module& module,
                          const solver::SolverParams& params,
                          const solver::Comfort& comfort = solver::neutral_comfort);
SolvedSign solve_sign(const skeleton::Model& model, const ir::Sign& sign, std::uint32_t sign_index,
                      const solver::SolverParams& params,
                      const solver::Comfort& comfort = solver::neutral_comfort);

}  // namespace zebc::compile
