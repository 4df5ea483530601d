// `zebc compile FILE [solver options] [--dep NAME=EXPR]... [--deps FILE.json]
// [--left-handed] [--stdlib DIR]`: lowers FILE, runs the IR passes, solves
// every key posture of every sign (backend/compile/solve_module.h) and
// reports, per key posture, its IK score, comfort and constraints met.
//
// Exit code: 0 when every sign compiled, 1 on errors in the input, 2 on
// usage or I/O failure.
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/comfort_hook.h"
#include "backend/compile/solve_module.h"
#include "backend/compile/stdlib_models.h"
#include "frontend/diagnostics/render.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"
#include "tools/zebc/command.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {
namespace {

int run_compile(std::span<const std::string> args) {
  std::vector<std::string> files;
  SemaArgs sema_args;
  SolverArgs solver_args;
  ArgParser ap("compile", "compile FILE [solver options] [--dep NAME=EXPR]... [--stdlib DIR]");
  ap.positionals(&files, "FILE", 1, "the Zebedee file (.zbd) whose signs to compile");
  add_solver_options(ap, solver_args);
  add_sema_options(ap, sema_args);
  if (auto code = ap.parse(args)) return *code;
  if (files.size() != 1) {
    std::cerr << "zebc compile: error: expected one FILE, got " << files.size() << "\n";
    return kExitUsage;
  }
  auto options = lower_options("compile", sema_args);
  if (!options) return kExitUsage;
  auto params = solver_params("compile", solver_args);
  if (!params) return kExitUsage;

  compile::StdlibModels models = compile::load_stdlib_models(options->stdlib_dir);
  if (!models.error.empty()) {
    std::cerr << "zebc compile: error: " << models.error << "\n";
    return kExitUsage;
  }

  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  diag::TextRenderer text(std::cerr);
  diags.add_consumer(&text);
  auto module = sema::lower_file(files[0], *options, sources, diags);
  if (!module) {
    diags.finish();
    return kExitUsage;
  }
  for (auto& d : ir::run_passes(*module)) diags.report(std::move(d));
  if (diags.has_errors()) {
    diags.finish();
    return kExitInputErrors;
  }

  const solver::Comfort comfort =
      solver_args.no_comfort ? solver::Comfort(solver::neutral_comfort) : compile::comfort_hook(*models.skeleton, *models.comfort);
  const compile::SolvedModule solved = compile::solve_module(*models.skeleton, *module, *params, comfort);
  diags.finish();

  for (const compile::SolvedSign& s : solved.signs) {
    std::cout << fmt::format("{}\n", module->signs[s.sign].name);
    for (const compile::SolvedKeyPosture& k : s.key_postures) {
      std::size_t met = 0;
      for (const auto& c : k.solution.constraints) met += c.met;
      std::cout << fmt::format("  key posture {}: ik {:.6f}, comfort {:.4f}, {}/{} constraints met\n",
                               k.key_posture + 1, k.solution.ik_score, k.solution.comfort, met,
                               k.solution.constraints.size());
      for (const auto& c : k.solution.constraints)
        if (!c.met) std::cout << fmt::format("    unmet: {} score {:.4f} residual {:.3f}\n", c.label, c.score, c.residual);
    }
  }
  std::cout.flush();
  if (!std::cout) return kExitUsage;
  return diags.has_errors() ? kExitInputErrors : kExitOk;
}

const CommandRegistration kRegistration("compile", "solve every key posture of a file's signs", run_compile);

}  // namespace
}  // namespace zebc::driver
