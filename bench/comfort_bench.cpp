// Scoring the comfort of 10,000 random postures with the committed model
// (stdlib/comfort.json): the cost the solver pays per candidate posture.
// Reports ns per posture (the `per_posture` counter, and items_per_second).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <span>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "backend/comfort/comfort_json.h"
#include "backend/comfort/scoring.h"

namespace {

using zebc::comfort::ComfortModel;
using zebc::comfort::ComfortScorer;

const ComfortModel& committed_model() {
  static const ComfortModel model = [] {
    std::ifstream in(std::string(ZEBC_SOURCE_DIR) + "/stdlib/comfort.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      return zebc::comfort::read_comfort_json(text);
    } catch (const zebc::DataError& e) {
      std::cerr << "comfort_bench: cannot read stdlib/comfort.json: " << e.what() << "\n";
      std::exit(2);
    }
  }();
  return model;
}

constexpr std::size_t kPostures = 10000;

void BM_ScoreRandomPostures(benchmark::State& state) {
  const ComfortModel& model = committed_model();
  std::vector<std::string> layout;
  for (const auto& d : model.dofs) layout.push_back(d.dof);
  ComfortScorer scorer(model, layout);
  // Each DOF uniform over its observed range widened by 30 degrees: mostly
  // plausible postures, some outside the data.
  std::mt19937 rng(42);
  std::vector<double> postures(kPostures * layout.size());
  for (std::size_t p = 0; p < kPostures; ++p)
    for (std::size_t i = 0; i < layout.size(); ++i) {
      const auto& s = model.dofs[i].summary;
      postures[p * layout.size() + i] = std::uniform_real_distribution<double>(s.min - 30, s.max + 30)(rng);
    }
  double sink = 0;
  for (auto _ : state) {
    for (std::size_t p = 0; p < kPostures; ++p) {
      auto r = scorer.score(std::span<const double>(postures.data() + p * layout.size(), layout.size()));
      sink += r.geometric_mean;
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPostures));
  state.counters["per_posture"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kPostures), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["dofs"] = static_cast<double>(layout.size());
}
BENCHMARK(BM_ScoreRandomPostures)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
