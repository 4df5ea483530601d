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
#include <cstdlib>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "example_signs.h"

using namespace zebc;

using compile::quantile;

namespace {

// What the run was asked for on the command line.
struct SolveRun {
  std::vector<std::string> only;  // --example NAME (repeatable): those examples only, e.g. under callgrind
  int repeat = 5;  // --repeat R: seeds per key posture, its time their median
  int jobs = 1;  // --jobs N: the solver's threads (zebc's default: the number of cores)
  bool json = false;
};

// The run, or the exit code (2, after the usage line) for an unknown option or one missing its value.
std::variant<SolveRun, int> parse_args(int argc, char** argv) {
  SolveRun run;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) run.repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--json") run.json = true;
    else if (a == "--example" && i + 1 < argc) run.only.push_back(argv[++i]);
    else if (a == "--jobs" && i + 1 < argc) run.jobs = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: solve_bench [--repeat R] [--jobs N] [--json] [--example NAME]...\n");
      return 2;
    }
  }
  return run;
}

// One key posture solved with seeds 1..R: the median of its times (ms); nothing when a solution does not
// answer every constraint of its problem (the bench would be timing a broken solver).
std::optional<double> time_key_posture(const SolveRun& run, const skeleton::Model& model,
                                       const solver::Problem& problem, const solver::Comfort& comfort) {
  std::vector<double> reps;
  for (int r = 1; r <= run.repeat; ++r) {
    solver::SolverParams p;
    p.seed = static_cast<std::uint64_t>(r);
    p.jobs = run.jobs;
    const auto t0 = std::chrono::steady_clock::now();
    const solver::Solution s = solver::solve(model, problem, p, comfort);
    const auto t1 = std::chrono::steady_clock::now();
    if (s.constraints.size() != problem.constraints.size()) return std::nullopt;
    reps.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return quantile(reps, 0.5);
}

// The time of every key posture of a file's signs, in order, or the exit code 3 when a solution is broken.
std::variant<std::vector<double>, int> time_file(const SolveRun& run, const bench::LoweredFile& f) {
  const skeleton::Model& model = f.unit->toolchain().model();
  const solver::Comfort& comfort = f.unit->toolchain().comfort;
  std::vector<double> file_ms;
  for (std::uint32_t si = 0; si < f.module().signs.size(); ++si) {
    // The sequence once, for each key posture's start.
    const compile::SolvedSign reference = f.unit->solve_sign_with(si, solver::SolverParams{});
    for (std::size_t k = 0; k < reference.key_postures.size(); ++k) {
      solver::Problem problem = reference.key_postures[k].problem.problem;
      if (k > 0) problem.start = reference.key_postures[k - 1].solution.posture;
      const std::optional<double> ms = time_key_posture(run, model, problem, comfort);
      if (!ms) return 3;
      file_ms.push_back(*ms);
    }
  }
  return file_ms;
}

// What the report is made of: every key posture's time over all examples, and a row per example then the
// overall one.
struct Timings {
  std::vector<double> all_ms;
  nlohmann::json rows = nlohmann::json::array();
};

// Every example (or those of --example) timed, or the exit code: 1 when an example does not lower cleanly,
// 3 when a solution is broken.
std::variant<Timings, int> time_examples(const SolveRun& run, const pipeline::Toolchain& toolchain) {
  Timings out;
  for (const std::string& name : bench::all_examples()) {
    if (!run.only.empty() && std::find(run.only.begin(), run.only.end(), name) == run.only.end()) continue;
    const bench::LoweredFile f = bench::lower_example(toolchain, name);
    if (f.errors()) {
      std::fprintf(stderr, "solve_bench: %s does not lower cleanly\n", name.c_str());
      return 1;
    }
    const auto timed = time_file(run, f);
    if (const int* code = std::get_if<int>(&timed)) return *code;
    const std::vector<double>& file_ms = std::get<std::vector<double>>(timed);
    out.all_ms.insert(out.all_ms.end(), file_ms.begin(), file_ms.end());
    out.rows.push_back({{"example", name},
                        {"key_postures", file_ms.size()},
                        {"median_ms", quantile(file_ms, 0.5)},
                        {"max_ms", quantile(file_ms, 1.0)},
                        {"key_posture_ms", file_ms}});
  }
  out.rows.push_back({{"example", "overall"},
                      {"key_postures", out.all_ms.size()},
                      {"median_ms", quantile(out.all_ms, 0.5)},
                      {"p95_ms", quantile(out.all_ms, 0.95)},
                      {"max_ms", quantile(out.all_ms, 1.0)}});
  return out;
}

// The rows as JSON (--json), or as a table under a line naming the parameters, then the overall figures.
void print_report(const SolveRun& run, const Timings& timings) {
  if (run.json) {
    std::printf("%s\n", timings.rows.dump(2).c_str());
    return;
  }
  std::printf("time per key posture, default parameters, %d thread(s), median of %d seeds each\n", run.jobs,
              run.repeat);
  std::printf("%-12s %5s %10s %10s\n", "example", "kp", "median ms", "max ms");
  for (const auto& r : timings.rows) {
    std::printf("%-12s %5zu %10.3f %10.3f\n", r["example"].get<std::string>().c_str(),
                r["key_postures"].get<std::size_t>(), r["median_ms"].get<double>(), r["max_ms"].get<double>());
  }
  std::printf("overall: median %.3f ms, p95 %.3f ms over %zu key postures\n", quantile(timings.all_ms, 0.5),
              quantile(timings.all_ms, 0.95), timings.all_ms.size());
}

}  // namespace

int main(int argc, char** argv) {
  auto parsed = parse_args(argc, argv);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const SolveRun& run = std::get<SolveRun>(parsed);
  const std::optional<pipeline::Toolchain> toolchain = bench::load_toolchain("solve_bench");
  if (!toolchain) return 2;
  const auto timed = time_examples(run, *toolchain);
  if (const int* code = std::get_if<int>(&timed)) return *code;
  print_report(run, std::get<Timings>(timed));
  return 0;
}
