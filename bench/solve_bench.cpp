// solve_bench: time per key posture at default parameters (issue 6, bench/).
// Every key posture of every examples/*.zbd, each solved from the previous
// one's solution (as solve_module does), with the fitted comfort, one thread
// (or --jobs N: zebc compile's default is one per core);
// each key posture timed `--repeat` times (seeds 1..R), its time the median
// of those. Prints a table per example and the median and p95 over all key
// postures; `--json` prints the same as JSON, with each key posture's time.
//
//   build/bench/solve_bench [--repeat R] [--jobs N] [--json] [--example NAME]...
#include <algorithm>
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "example_signs.h"

using namespace zebc;

using compile::quantile;

int main(int argc, char** argv) {
  int repeat = 5;
  bool json = false;
  std::vector<std::string> only;  // --example NAME (repeatable): those examples only, e.g. under callgrind
  int jobs = 1;                   // --jobs N: the solver's threads (zebc's default: the number of cores)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--json") json = true;
    else if (a == "--example" && i + 1 < argc) only.push_back(argv[++i]);
    else if (a == "--jobs" && i + 1 < argc) jobs = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: solve_bench [--repeat R] [--jobs N] [--json] [--example NAME]...\n");
      return 2;
    }
  }
  const compile::StdlibModels models = compile::load_stdlib_models(bench::source_dir() / "stdlib");
  if (!models.error.empty()) {
    std::fprintf(stderr, "solve_bench: %s\n", models.error.c_str());
    return 2;
  }
  const skeleton::Model& model = *models.skeleton;
  const solver::Comfort comfort = compile::comfort_hook(model, *models.comfort);

  std::vector<double> all_ms;
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& name : bench::all_examples()) {
    if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
    const bench::LoweredFile f = bench::lower_example(name);
    if (f.errors || !f.module) {
      std::fprintf(stderr, "solve_bench: %s does not lower cleanly\n", name.c_str());
      return 1;
    }
    std::vector<double> file_ms;
    for (std::uint32_t si = 0; si < f.module->signs.size(); ++si) {
      const ir::Sign& sign = f.module->signs[si];
      // The sequence once, for each key posture's start.
      const compile::SolvedSign reference = compile::solve_sign(model, sign, si, solver::SolverParams{}, comfort);
      for (std::size_t k = 0; k < reference.key_postures.size(); ++k) {
        solver::Problem problem = reference.key_postures[k].problem.problem;
        if (k > 0) problem.start = reference.key_postures[k - 1].solution.posture;
        std::vector<double> reps;
        for (int r = 1; r <= repeat; ++r) {
          solver::SolverParams p;
          p.seed = static_cast<std::uint64_t>(r);
          p.jobs = jobs;
          const auto t0 = std::chrono::steady_clock::now();
          const solver::Solution s = solver::solve(model, problem, p, comfort);
          const auto t1 = std::chrono::steady_clock::now();
          if (s.constraints.size() != problem.constraints.size()) return 3;
          reps.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        }
        file_ms.push_back(quantile(reps, 0.5));
      }
    }
    all_ms.insert(all_ms.end(), file_ms.begin(), file_ms.end());
    rows.push_back({{"example", name},
                    {"key_postures", file_ms.size()},
                    {"median_ms", quantile(file_ms, 0.5)},
                    {"max_ms", quantile(file_ms, 1.0)},
                    {"key_posture_ms", file_ms}});
  }
  rows.push_back({{"example", "overall"},
                  {"key_postures", all_ms.size()},
                  {"median_ms", quantile(all_ms, 0.5)},
                  {"p95_ms", quantile(all_ms, 0.95)},
                  {"max_ms", quantile(all_ms, 1.0)}});
  if (json) {
    std::printf("%s\n", rows.dump(2).c_str());
    return 0;
  }
  std::printf("time per key posture, default parameters, %d thread(s), median of %d seeds each\n", jobs, repeat);
  std::printf("%-12s %5s %10s %10s\n", "example", "kp", "median ms", "max ms");
  for (const auto& r : rows) {
    std::printf("%-12s %5zu %10.3f %10.3f\n", r["example"].get<std::string>().c_str(),
                r["key_postures"].get<std::size_t>(), r["median_ms"].get<double>(), r["max_ms"].get<double>());
  }
  std::printf("overall: median %.3f ms, p95 %.3f ms over %zu key postures\n", quantile(all_ms, 0.5),
              quantile(all_ms, 0.95), all_ms.size());
  return 0;
}
