// quality_bench: the solver's quality over many seeds (issue 6, bench/).
// For each sign (default: the seven of the thesis' evaluation), every key
// posture solved with seeds 1..S at default parameters, with the fitted
// comfort model: the distribution of constraint scores (quantiles), the share
// >= 0.99, the minimum, the share of constraints met and of key postures
// whose every constraint is met.
//
//   build/bench/quality_bench [--seeds S] [--all] [--signs a,b,...] [--unmet] [--json]
//                             [--explore N] [--refine M] [--iterations K] [--min-distance D] [--continuity C]
//
// --all: every examples/*.zbd. --unmet: list each unmet constraint (seed,
// key posture, score, residual, source line): the diagnosis tool.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "example_signs.h"

using namespace zebc;

namespace {

using compile::quantile;

struct Tally {
  std::vector<double> scores;
  std::size_t met = 0, postures = 0, postures_met = 0;
  void add(const Tally& o) {
    scores.insert(scores.end(), o.scores.begin(), o.scores.end());
    met += o.met;
    postures += o.postures;
    postures_met += o.postures_met;
  }
  nlohmann::json json(const std::string& name) const {
    const auto n = static_cast<double>(scores.size());
    return {{"sign", name},
            {"constraints", scores.size()},
            {"min", quantile(scores, 0)},
            {"q01", quantile(scores, 0.01)},
            {"q05", quantile(scores, 0.05)},
            {"q10", quantile(scores, 0.10)},
            {"median", quantile(scores, 0.5)},
            {"share_ge_0_99", compile::share_at_least(scores, 0.99)},
            {"share_met", n > 0 ? static_cast<double>(met) / n : 0},
            {"key_postures", postures},
            {"key_postures_all_met", postures_met}};
  }
};

// What the run was asked for on the command line.
struct QualityRun {
  std::vector<std::string> names;  // the signs' files (examples/NAME.zbd)
  int seeds = 100;
  bool unmet = false, json = false;
  solver::SolverParams base;  // every solve's parameters but the seed
};

// The run, or the exit code (2, after the usage line) for an unknown option or one missing its value.
std::variant<QualityRun, int> parse_args(int argc, char** argv) {
  QualityRun run;
  run.names = compile::thesis_evaluation_signs();
  bool all = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) run.seeds = std::atoi(argv[++i]);
    else if (a == "--all") all = true;
    else if (a == "--explore" && i + 1 < argc) run.base.exploration_count = std::atoi(argv[++i]);
    else if (a == "--refine" && i + 1 < argc) run.base.refine_count = std::atoi(argv[++i]);
    else if (a == "--iterations" && i + 1 < argc) run.base.max_iterations = std::atoi(argv[++i]);
    else if (a == "--min-distance" && i + 1 < argc) run.base.min_distance_deg = std::atof(argv[++i]);
    else if (a == "--continuity" && i + 1 < argc) run.base.continuity = std::atof(argv[++i]);
    else if (a == "--unmet") run.unmet = true;
    else if (a == "--json") run.json = true;
    else if (a == "--signs" && i + 1 < argc) {
      run.names.clear();
      std::stringstream ss(argv[++i]);
      for (std::string n; std::getline(ss, n, ',');) run.names.push_back(n);
    } else {
      std::fprintf(stderr, "usage: quality_bench [--seeds S] [--all] [--signs a,b] [--unmet] [--json] [--explore N] [--refine M] [--iterations K] [--min-distance D] [--continuity C]\n");
      return 2;
    }
  }
  // --all wins over --signs, wherever it comes.
  if (all) run.names = bench::all_examples();
  return run;
}

// One sign's file solved with seeds 1..S; with --unmet, each unmet constraint printed as it comes.
Tally tally_sign(const QualityRun& run, const std::string& name, const bench::LoweredFile& f) {
  Tally t;
  for (int seed = 1; seed <= run.seeds; ++seed) {
    solver::SolverParams p = run.base;
    p.seed = static_cast<std::uint64_t>(seed);
    const compile::SolvedModule solved = f.unit->solve_with(p);
    for (const compile::SolvedSign& s : solved.signs) {
      const ir::Sign& sign = f.module().signs[s.sign];
      for (const compile::SolvedKeyPosture& k : s.key_postures) {
        bool every = true;
        for (std::size_t c = 0; c < k.solution.constraints.size(); ++c) {
          const solver::ConstraintResult& r = k.solution.constraints[c];
          t.scores.push_back(r.score);
          t.met += r.met;
          every = every && r.met;
          if (run.unmet && !r.met) {
            std::printf("%s seed %d kp %u: score %.4f residual %.3f %s  %s\n", name.c_str(), seed, k.key_posture + 1,
                        r.score, r.residual, r.kind == solver::ConstraintKind::Place ? "cm " : "deg",
                        f.describe(sign, k.problem.ids[c]).c_str());
          }
        }
        t.postures += 1;
        t.postures_met += every;
      }
    }
  }
  return t;
}

// A row per sign, then the overall one; nothing (after saying which) when a sign does not lower cleanly.
std::optional<nlohmann::json> tally_signs(const QualityRun& run, const pipeline::Toolchain& toolchain) {
  Tally overall;
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& name : run.names) {
    const bench::LoweredFile f = bench::lower_example(toolchain, name);
    if (f.errors()) {
      std::fprintf(stderr, "quality_bench: %s does not lower cleanly\n", name.c_str());
      return std::nullopt;
    }
    const Tally t = tally_sign(run, name, f);
    rows.push_back(t.json(name));
    overall.add(t);
  }
  rows.push_back(overall.json("overall"));
  return rows;
}

// The rows as JSON (--json), or as a table under a line naming the parameters.
void print_report(const QualityRun& run, const nlohmann::json& rows) {
  if (run.json) {
    std::printf("%s\n", rows.dump(2).c_str());
    return;
  }
  const solver::SolverParams& base = run.base;
  std::printf("quality over %d seeds, explore %d refine %d iterations %d min-distance %g continuity %g, fitted comfort\n",
              run.seeds, base.exploration_count, base.refine_count, base.max_iterations, base.min_distance_deg,
              base.continuity);
  std::printf("%-12s %7s %8s %8s %8s %8s %8s %8s %8s %9s\n", "sign", "scores", "min", "q01", "q05", "median", ">=0.99",
              "met", "kp", "kp all");
  for (const auto& r : rows) {
    std::printf("%-12s %7zu %8.4f %8.4f %8.4f %8.4f %7.2f%% %7.2f%% %8zu %9zu\n", r["sign"].get<std::string>().c_str(),
                r["constraints"].get<std::size_t>(), r["min"].get<double>(), r["q01"].get<double>(),
                r["q05"].get<double>(), r["median"].get<double>(), 100 * r["share_ge_0_99"].get<double>(),
                100 * r["share_met"].get<double>(), r["key_postures"].get<std::size_t>(),
                r["key_postures_all_met"].get<std::size_t>());
  }
}

}  // namespace

int main(int argc, char** argv) {
  auto parsed = parse_args(argc, argv);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const QualityRun& run = std::get<QualityRun>(parsed);
  const std::optional<pipeline::Toolchain> toolchain = bench::load_toolchain("quality_bench");
  if (!toolchain) return 2;
  const std::optional<nlohmann::json> rows = tally_signs(run, *toolchain);
  if (!rows) return 1;
  print_report(run, *rows);
  return 0;
}
