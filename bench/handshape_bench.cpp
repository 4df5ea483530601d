// The handshape library against the thesis' thumb evaluation (docs/anatomy.md
// section 3; issue 6 goal: every thumb constraint >= 0.98, the thesis'
// minimum was 0.694): every sign of tests/eval/handshapes.zbd (one key
// posture calling one stdlib handshape on the strong hand) solved over
// several seeds, at the default solver parameters and with the stdlib comfort
// model, as `zebc compile` does. Per handshape: the thumb constraints' scores
// (median, minimum) over the seeds, the runs with every constraint met, and
// the median solve time (wall clock and process CPU time: the shared machine
// is loaded); then the distribution over all of them.
//
//   build/bench/handshape_bench [--seeds N] [--file PATH] [--stdlib DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/comfort_hook.h"
#include "backend/compile/solve_module.h"
#include "backend/compile/stdlib_models.h"
#include "backend/compile/thumb_constraints.h"
#include "frontend/diagnostics/engine.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"

namespace {
using namespace zebc;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  std::string file = std::string(ZEBC_SOURCE_DIR) + "/tests/eval/handshapes.zbd";
  std::string stdlib = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") seeds = std::atoi(argv[i + 1]);
    else if (a == "--file") file = argv[i + 1];
    else if (a == "--stdlib") stdlib = argv[i + 1];
    else {
      fmt::print(stderr, "usage: handshape_bench [--seeds N] [--file PATH] [--stdlib DIR]\n");
      return 2;
    }
  }
  compile::StdlibModels models = compile::load_stdlib_models(stdlib);
  if (!models.error.empty()) {
    fmt::print(stderr, "{}\n", models.error);
    return 2;
  }
  const skeleton::Model& model = *models.skeleton;
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  sema::LowerOptions options;
  options.stdlib_dir = stdlib;
  std::optional<ir::Module> module = sema::lower_file(file, options, sources, diags);
  if (!module) {
    fmt::print(stderr, "cannot lower {}\n", file);
    return 2;
  }
  for (auto& d : ir::run_passes(*module)) diags.report(std::move(d));
  if (diags.has_errors() || module->signs.empty()) {
    fmt::print(stderr, "{}: errors in the input\n", file);
    return 1;
  }
  const solver::Comfort comfort = compile::comfort_hook(model, *models.comfort);

  std::vector<double> all;
  int all_runs = 0, all_met_runs = 0;
  fmt::print("{:<8} {:>6} {:>9} {:>9} {:>8} {:>10} {:>10}\n", "shape", "thumb", "median", "min", "all met",
             "wall ms", "cpu ms");
  for (std::uint32_t s = 0; s < module->signs.size(); ++s) {
    std::vector<double> scores, times, cpu;
    int met_runs = 0;
    std::size_t per_run = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      solver::SolverParams params;
      params.seed = static_cast<std::uint64_t>(seed);
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      const compile::SolvedSign solved = compile::solve_sign(model, module->signs[s], s, params, comfort);
      const std::clock_t c1 = std::clock();
      const auto t1 = std::chrono::steady_clock::now();
      times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      cpu.push_back(1000.0 * static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
      bool met = true;
      for (const compile::SolvedKeyPosture& k : solved.key_postures) {
        const std::vector<double> t = compile::thumb_scores(model, k);
        per_run = t.size();
        scores.insert(scores.end(), t.begin(), t.end());
        for (const solver::ConstraintResult& c : k.solution.constraints) met = met && c.met;
      }
      met_runs += met;
    }
    all.insert(all.end(), scores.begin(), scores.end());
    all_runs += seeds;
    all_met_runs += met_runs;
    fmt::print("{:<8} {:>6} {:>9.4f} {:>9.4f} {:>5}/{:<2} {:>10.3f} {:>10.3f}\n", module->signs[s].name, per_run,
               quantile(scores, 0.5), scores.empty() ? 0.0 : *std::min_element(scores.begin(), scores.end()),
               met_runs, seeds, quantile(times, 0.5), quantile(cpu, 0.5));
  }
  const auto at_least = [&](double x) {
    return static_cast<double>(std::count_if(all.begin(), all.end(), [x](double v) { return v >= x; })) /
           static_cast<double>(std::max<std::size_t>(1, all.size()));
  };
  fmt::print("thumb constraint scores: {} over {} handshapes x {} seeds; min {:.4f}, median {:.4f}; "
             ">= 0.98: {:.1f} %, >= 0.99: {:.1f} %; runs with every constraint met: {}/{}\n",
             all.size(), module->signs.size(), seeds, all.empty() ? 0.0 : *std::min_element(all.begin(), all.end()),
             quantile(all, 0.5), 100 * at_least(0.98), 100 * at_least(0.99), all_met_runs, all_runs);
  return 0;
}
