// One file through the pipeline (backend/pipeline/compilation_unit.h): the
// phases give what the stages give when called one by one, a sign's solving
// diagnostics are reported after it, and a unit that cannot read its file or
// has errors is not solved.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "backend/compile/solve_diagnostics.h"
#include "backend/compile/solve_module.h"
#include "backend/pipeline/compilation_unit.h"
#include "ir/passes/lower_and_check.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

const pipeline::Toolchain& toolchain() {
  static const pipeline::Toolchain t = [] {
    sema::LowerOptions lower;
    lower.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
    solver::SolverParams params;
    params.jobs = 1;
    return std::get<pipeline::Toolchain>(pipeline::load_toolchain(lower, params));
  }();
  return t;
}

// Two signs, the second one's palm asked where no arm turns it.
const std::string kTwoSigns = std::string("SEQUENCE \"reach\"\n"
                                          "  KEY_POSTURE(0) {\n"
                                          "    Place @I_TIP(s) at @ST + <FWD | 3>\n"
                                          "  }\n"
                                          "End \"reach\"\n") +
                              kBentBackSign;

TEST(Pipeline, ThePhasesGiveWhatTheStagesGiveOneByOne) {
  pipeline::CompilationUnit unit("two.zbd", toolchain());
  ASSERT_TRUE(unit.lower_text(kTwoSigns));
  ASSERT_TRUE(unit.solvable());
  ASSERT_EQ(unit.module().signs.size(), 2u);
  unit.solve();
  unit.finish();

  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  const auto module = ir::lower_and_check(sources.add_file("two.zbd", kTwoSigns), toolchain().lower, sources, diags);
  ASSERT_TRUE(module);
  const compile::SolvedModule solved = compile::solve_module(toolchain().model(), *module, toolchain().params, toolchain().comfort);
  const auto expected = compile::solving_diagnostics(toolchain().model(), *module, solved, toolchain().params, sources);

  ASSERT_EQ(unit.solved().signs.size(), solved.signs.size());
  for (std::size_t s = 0; s < solved.signs.size(); ++s)
    for (std::size_t k = 0; k < solved.signs[s].key_postures.size(); ++k)
      EXPECT_TRUE(unit.solved().signs[s].key_postures[k].solution.posture == solved.signs[s].key_postures[k].solution.posture);
  ASSERT_EQ(unit.diags().diagnostics().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(unit.diags().diagnostics()[i].message, expected[i].message);
  EXPECT_EQ(unit.animate(animation::AnimationOptions{}).size(), 2u);
}

TEST(Pipeline, ASignsSolvingDiagnosticsAreReportedAfterIt) {
  pipeline::CompilationUnit unit("two.zbd", toolchain());
  ASSERT_TRUE(unit.lower_text(kTwoSigns));
  unit.solve_sign(0);
  const std::size_t after_first = unit.diags().diagnostics().size();
  unit.solve_sign(1);
  EXPECT_GT(unit.diags().diagnostics().size(), after_first);  // the bent-back sign's joint at its limit
  EXPECT_EQ(unit.solved().signs.back().sign, 1u);
  // Solving again with other parameters keeps nothing.
  solver::SolverParams other = toolchain().params;
  other.seed = 7;
  const std::size_t reported = unit.diags().diagnostics().size();
  EXPECT_EQ(unit.solve_with(other).signs.size(), 2u);
  EXPECT_EQ(unit.solve_sign_with(1, other).sign, 1u);
  EXPECT_EQ(unit.diags().diagnostics().size(), reported);
  EXPECT_EQ(unit.solved().signs.size(), 2u);
}

TEST(Pipeline, AFileThatCannotBeReadOrHasErrorsIsNotSolvable) {
  pipeline::CompilationUnit missing("no/such/file.zbd", toolchain());
  EXPECT_FALSE(missing.lower());
  EXPECT_FALSE(missing.solvable());
  ASSERT_FALSE(missing.diags().diagnostics().empty());
  EXPECT_EQ(missing.diags().diagnostics().front().code, diag::Code::FileNotFound);

  pipeline::CompilationUnit wrong("wrong.zbd", toolchain());
  EXPECT_TRUE(wrong.lower_text("SEQUENCE \"x\"\n  KEY_POSTURE(0) {\n    Place @NO_SUCH_SITE(s) at @ST\n  }\nEnd \"x\"\n"));
  EXPECT_TRUE(wrong.diags().has_errors());
  EXPECT_FALSE(wrong.solvable());
}

TEST(Pipeline, AToolchainNamesTheStdlibFileItCannotRead) {
  sema::LowerOptions lower;
  lower.stdlib_dir = "no/such/stdlib";
  const auto loaded = pipeline::load_toolchain(lower, solver::SolverParams{});
  ASSERT_TRUE(std::holds_alternative<std::string>(loaded));
  EXPECT_NE(std::get<std::string>(loaded).find("skeleton.json"), std::string::npos);
}

}  // namespace
}  // namespace zebc::testing
