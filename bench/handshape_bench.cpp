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
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "backend/compile/solve_module.h"
#include "backend/compile/thumb_constraints.h"
#include "backend/pipeline/compilation_unit.h"

#include "example_signs.h"

namespace {
using namespace zebc;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// What the run was asked for on the command line.
struct HandshapeRun {
  std::string file = std::string(ZEBC_SOURCE_DIR) + "/tests/eval/handshapes.zbd";
  std::string stdlib = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
  int seeds = 10;
};

// The run, or the exit code (2, after the usage line) for an unknown option. Options come as pairs of
// words, so a last word without its value is ignored.
std::variant<HandshapeRun, int> parse_args(int argc, char** argv) {
  HandshapeRun run;
  // An option without its value, or a count that is not a positive
  // integer, is a usage error (not zero seeds measured).
  bool usable = argc % 2 == 1;
  for (int i = 1; usable && i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") run.seeds = std::atoi(argv[i + 1]);
    else if (a == "--file") run.file = argv[i + 1];
    else if (a == "--stdlib") run.stdlib = argv[i + 1];
    else usable = false;
  }
  if (!usable || run.seeds < 1) {
    fmt::print(stderr, "usage: handshape_bench [--seeds N] [--file PATH] [--stdlib DIR]\n");
    return 2;
  }
  return run;
}

// The handshapes' file lowered; or the exit code: 2 when it cannot be read, 1 when it has errors or no
// sign. Its diagnostics are not printed (`zebc check` is where to read them).
std::variant<bench::LoweredFile, int> lower_handshapes(const HandshapeRun& run, const pipeline::Toolchain& toolchain) {
  bench::LoweredFile shapes = bench::lower_example(toolchain, "handshapes", run.file);
  if (!shapes.unit->lowered()) {
    fmt::print(stderr, "cannot lower {}\n", run.file);
    return 2;
  }
  if (shapes.errors() || shapes.module().signs.empty()) {
    fmt::print(stderr, "{}: errors in the input\n", run.file);
    return 1;
  }
  return shapes;
}

// One handshape over the seeds: its thumb constraints' scores, each run's wall and CPU time (ms), and the
// runs whose every constraint is met.
struct ShapeRuns {
  std::vector<double> scores, times, cpu;
  int met_runs = 0;
  std::size_t per_run = 0;  // the thumb constraints of one run
};

// Handshape `s` solved with seeds 1..seeds, at the default parameters.
ShapeRuns solve_shape(const pipeline::CompilationUnit& shapes, std::uint32_t s, int seeds) {
  const skeleton::Model& model = shapes.toolchain().model();
  ShapeRuns out;
  for (int seed = 1; seed <= seeds; ++seed) {
    solver::SolverParams params;
    params.seed = static_cast<std::uint64_t>(seed);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const compile::SolvedSign solved = shapes.solve_sign_with(s, params);
    const std::clock_t c1 = std::clock();
    const auto t1 = std::chrono::steady_clock::now();
    out.times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    out.cpu.push_back(1000.0 * static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
    bool met = true;
    for (const compile::SolvedKeyPosture& k : solved.key_postures) {
      const std::vector<double> t = compile::thumb_scores(model, k);
      out.per_run = t.size();
      out.scores.insert(out.scores.end(), t.begin(), t.end());
      for (const solver::ConstraintResult& c : k.solution.constraints) met = met && c.met;
    }
    out.met_runs += met;
  }
  return out;
}

// Every handshape's thumb scores together, and the runs over all of them, for the closing line.
struct Summary {
  std::vector<double> all;
  int all_runs = 0, all_met_runs = 0;
};

// The table: a row per handshape, printed as soon as that handshape is solved.
Summary solve_handshapes(const HandshapeRun& run, const pipeline::CompilationUnit& unit) {
  const ir::Module& shapes = unit.module();
  Summary sum;
  fmt::print("{:<8} {:>6} {:>9} {:>9} {:>8} {:>10} {:>10}\n", "shape", "thumb", "median", "min", "all met",
             "wall ms", "cpu ms");
  for (std::uint32_t s = 0; s < shapes.signs.size(); ++s) {
    const ShapeRuns r = solve_shape(unit, s, run.seeds);
    sum.all.insert(sum.all.end(), r.scores.begin(), r.scores.end());
    sum.all_runs += run.seeds;
    sum.all_met_runs += r.met_runs;
    fmt::print("{:<8} {:>6} {:>9.4f} {:>9.4f} {:>5}/{:<2} {:>10.3f} {:>10.3f}\n", shapes.signs[s].name, r.per_run,
               quantile(r.scores, 0.5), r.scores.empty() ? 0.0 : *std::min_element(r.scores.begin(), r.scores.end()),
               r.met_runs, run.seeds, quantile(r.times, 0.5), quantile(r.cpu, 0.5));
  }
  return sum;
}

// The distribution over all handshapes, against the goal (every thumb constraint >= 0.98).
void print_summary(const HandshapeRun& run, std::size_t shape_count, const Summary& sum) {
  const std::vector<double>& all = sum.all;
  const auto at_least = [&](double x) {
    return static_cast<double>(std::count_if(all.begin(), all.end(), [x](double v) { return v >= x; })) /
           static_cast<double>(std::max<std::size_t>(1, all.size()));
  };
  fmt::print("thumb constraint scores: {} over {} handshapes x {} seeds; min {:.4f}, median {:.4f}; "
             ">= 0.98: {:.1f} %, >= 0.99: {:.1f} %; runs with every constraint met: {}/{}\n",
             all.size(), shape_count, run.seeds, all.empty() ? 0.0 : *std::min_element(all.begin(), all.end()),
             quantile(all, 0.5), 100 * at_least(0.98), 100 * at_least(0.99), sum.all_met_runs, sum.all_runs);
}

}  // namespace

int main(int argc, char** argv) {
  auto parsed = parse_args(argc, argv);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const HandshapeRun& run = std::get<HandshapeRun>(parsed);
  const std::optional<pipeline::Toolchain> toolchain = bench::load_toolchain("handshape_bench", run.stdlib);
  if (!toolchain) return 2;
  const auto lowered = lower_handshapes(run, *toolchain);
  if (const int* code = std::get_if<int>(&lowered)) return *code;
  const pipeline::CompilationUnit& shapes = *std::get<bench::LoweredFile>(lowered).unit;
  const Summary sum = solve_handshapes(run, shapes);
  print_summary(run, shapes.module().signs.size(), sum);
  return 0;
}
