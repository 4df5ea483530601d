// Every example (examples/*.zbd, lowered with sema::lower_file and the IR
// passes, as `zebc compile` does) solves at the default parameters and seed
// with every constraint met, and no returned posture leaves a joint range.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "backend/compile/comfort_hook.h"
#include "backend/compile/solve_module.h"
#include "backend/compile/stdlib_models.h"
#include "backend/dependencies/joint_dependencies.h"
#include "frontend/diagnostics/engine.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"

namespace zebc::testing {
namespace {

std::vector<std::string> example_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(ZEBC_SOURCE_DIR) / "examples")) {
    if (e.is_regular_file() && e.path().extension() == ".zbd") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

const compile::StdlibModels& models() {
  static const compile::StdlibModels m = compile::load_stdlib_models(std::filesystem::path(ZEBC_SOURCE_DIR) / "stdlib");
  return m;
}

// Examples with a constraint still unmet at the default seed (measured with
// bench/quality_bench --all --unmet, docs/solver.md "Quality and speed on the
// examples"): their joint ranges are checked, their constraints reported but
// not asserted until the descriptions or the solver are fixed. None today:
// every example meets every constraint at the default seed.
const std::vector<std::string> kKnownUnmet = {};

class SolverExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(SolverExamples, EveryConstraintMetWithinTheRanges) {
  const skeleton::Model& model = models().skeleton;
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  sema::LowerOptions options;
  options.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
  auto module = sema::lower_file(GetParam(), options, sources, diags);
  ASSERT_TRUE(module.has_value());
  for (auto& d : ir::run_passes(*module)) diags.report(std::move(d));
  ASSERT_FALSE(diags.has_errors());
  ASSERT_FALSE(module->signs.empty());

  const compile::SolvedModule solved =
      compile::solve_module(model, *module, solver::SolverParams{}, compile::comfort_hook(model, models().comfort));
  const std::string stem = std::filesystem::path(GetParam()).stem().string();
  const bool known_unmet = std::find(kKnownUnmet.begin(), kKnownUnmet.end(), stem) != kKnownUnmet.end();
  std::size_t unmet = 0;
  for (const compile::SolvedSign& s : solved.signs) {
    for (const compile::SolvedKeyPosture& k : s.key_postures) {
      EXPECT_TRUE(dependencies::within_ranges(model, k.solution.posture)) << "key posture " << k.key_posture + 1;
      EXPECT_TRUE(k.problem.errors.empty());
      for (std::size_t c = 0; c < k.solution.constraints.size(); ++c) {
        const solver::ConstraintResult& r = k.solution.constraints[c];
        unmet += !r.met;
        if (!known_unmet) {
          EXPECT_TRUE(r.met) << module->signs[s.sign].name << " key posture " << k.key_posture + 1 << " constraint #"
                           << k.problem.ids[c].index << " score " << r.score << " residual " << r.residual;
        }
      }
    }
  }
  if (known_unmet && unmet > 0) GTEST_SKIP() << stem << ": " << unmet << " constraints unmet (known, docs/solver.md)";
}

INSTANTIATE_TEST_SUITE_P(Examples, SolverExamples, ::testing::ValuesIn(example_files()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return std::filesystem::path(param.param).stem().string();
                         });

}  // namespace
}  // namespace zebc::testing
