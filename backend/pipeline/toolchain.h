// What every compilation of one process shares, read-only once built (so
// files can be compiled on several threads): how to lower, how to solve,
// the standard library's models and the comfort hook the solver scores
// postures with. Commands build one from their options; the benchmarks
// build one from the defaults.
#pragma once

#include <memory>
#include <string>
#include <variant>

#include "backend/compile/stdlib_models.h"
#include "backend/skeleton/model.h"
#include "backend/solver/params.h"
#include "backend/solver/solve.h"
#include "ir/sema/lower.h"

namespace zebc::pipeline {

struct Toolchain {
  sema::LowerOptions lower;
  solver::SolverParams params;
  std::shared_ptr<const compile::StdlibModels> models;  // loaded whole (never with an error)
  solver::Comfort comfort = solver::neutral_comfort;

  const skeleton::Model& model() const { return models->skeleton; }
  // The same toolchain solving with other parameters (an evaluation's seeds).
  Toolchain with_params(const solver::SolverParams& other) const;
};

// How the solver scores comfort: the fitted model of stdlib/comfort.json,
// or neutral (every posture equally comfortable, `--no-comfort`).
enum class ComfortChoice { fitted, neutral };

// Loads the models of `lower.stdlib_dir`; the reason (naming the file) when
// either cannot be read.
std::variant<Toolchain, std::string> load_toolchain(sema::LowerOptions lower, solver::SolverParams params,
                                                    ComfortChoice comfort = ComfortChoice::fitted);

}  // namespace zebc::pipeline
