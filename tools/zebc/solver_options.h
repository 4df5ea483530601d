// The solver options `zebc compile` and `zebc check` share: every parameter
// of the thesis' annexe 3 and the selection rule (backend/solver/params.h,
// docs/solver.md), the seed and the thread count.
#pragma once

#include <optional>
#include <string>

#include "backend/pipeline/toolchain.h"
#include "backend/solver/params.h"
#include "backend/solver/solve.h"
#include "tools/zebc/args.h"

namespace zebc::driver {

struct SolverArgs {
  std::string exploration, min_distance, refine, iterations, refine_round, refine_grace, step, acceptance;
  std::string method, selection, w_comfort, w_ik, continuity, seed, jobs, natural_iterations, straighten_steps;
  bool no_comfort = false;  // neutral comfort instead of stdlib/comfort.json
  bool free_trunk = false;  // no upright attempt first
  bool hold_trunk = false;  // the trunk at rest throughout (what the arms alone reach)
  bool move_references = false;  // a part only read by a target may move to meet it
  bool no_natural = false;       // no walk down the effort once accepted
};

// Declares --explore, --min-distance, --refine, --iterations, --refine-round, --refine-grace, --step,
// --acceptance, --method, --selection, --w-comfort, --w-ik, --continuity,
// --seed, --jobs (-j), --no-comfort, --free-trunk, --move-references,
// --no-natural, --natural-iterations and --straighten-steps.
void add_solver_options(ArgParser& parser, SolverArgs& args);

// The parameters (defaults where an option is absent), or nullopt after
// reporting the bad option on stderr as `zebc COMMAND: error: ...` (exit 2).
std::optional<solver::SolverParams> solver_params(const std::string& command, const SolverArgs& args);

// The toolchain of a command: the stdlib's skeleton and comfort model, and
// the comfort hook the solver options ask for (--no-comfort: neutral);
// nullopt after reporting `zebc COMMAND: error: ...` on stderr (exit 2).
std::optional<pipeline::Toolchain> load_toolchain(const std::string& command, const sema::LowerOptions& lower,
                                                  const solver::SolverParams& params, const SolverArgs& args);

}  // namespace zebc::driver
