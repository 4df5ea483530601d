// The solving diagnostics (backend/compile/solve_diagnostics.h) in process:
// they follow the solver's verdicts (a result marked met is never reported,
// whatever its score), name the joint a limit holds and the constraint
// pulling it, report an unmappable constraint, and quote source text.
#include <gtest/gtest.h>

#include <string>

#include "backend/compile/solve_diagnostics.h"
#include "backend/compile/solve_figures.h"
#include "backend/compile/solve_module.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

struct Lowered {
  SourceManager sources;
  std::optional<ir::Module> module;
};

// Lowers `text` (a file named `name`) with the stdlib; fails the test on errors.
void lower(Lowered& out, const std::string& name, const std::string& text) {
  diag::DiagnosticEngine diags(out.sources);
  sema::LowerOptions options;
  options.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
  const FileId file = out.sources.add_file(name, text);
  out.module = sema::lower_loaded(file, options, out.sources, diags);
  ASSERT_TRUE(out.module);
  for (auto& d : ir::run_passes(*out.module)) diags.report(std::move(d));
  ASSERT_FALSE(diags.has_errors());
  ASSERT_EQ(out.module->signs.size(), 1u);
}

solver::SolverParams params() {
  solver::SolverParams p;
  p.seed = 1;
  p.jobs = 1;
  return p;
}

const char* const kBentBack = kBentBackSign;

TEST(SolveDiagnostics, AJointOnItsLimitIsNamedWithTheConstraintPullingIt) {
  Lowered l;
  lower(l, "bent_back.zbd", kBentBack);
  const skeleton::Model& m = stdlib_skeleton();
  const ir::Sign& sign = l.module->signs[0];
  const compile::SolvedSign solved = compile::solve_sign(m, sign, 0, params());
  const compile::SolvedKeyPosture& kp = solved.key_postures[0];
  ASSERT_EQ(kp.solution.constraints.size(), 1u);
  ASSERT_FALSE(kp.solution.constraints[0].met);

  const auto held = compile::held_joints(m, kp.problem.problem, kp.solution);
  ASSERT_FALSE(held.empty());
  for (const auto& h : held) {
    EXPECT_EQ(h.pulled_by, std::vector<std::size_t>{0});
    EXPECT_NE(m.dof(h.dof).name.find("index"), std::string::npos) << m.dof(h.dof).name;
  }

  const auto ds = compile::sign_diagnostics(m, sign, solved, params(), l.sources);
  std::size_t approximate = 0, at_limit = 0, posture = 0;
  for (const auto& d : ds) {
    approximate += d.code == diag::Code::ConstraintApproximate;
    at_limit += d.code == diag::Code::JointAtLimit;
    posture += d.code == diag::Code::PostureBelowThreshold;
  }
  EXPECT_EQ(approximate, 1u);
  EXPECT_EQ(at_limit, held.size());
  EXPECT_EQ(posture, 1u);
  // Whitespace of the statement collapsed in the quote.
  EXPECT_NE(ds[0].message.find("`Orient DIR!index(s, 1) along -NRM!palm(s)` is met only approximately"),
            std::string::npos)
      << ds[0].message;
  EXPECT_EQ(ds[0].severity, diag::Severity::Warning);
}

TEST(SolveDiagnostics, TheSolversVerdictDecidesNotAThresholdRecomputedHere) {
  Lowered l;
  lower(l, "bent_back.zbd", kBentBack);
  const skeleton::Model& m = stdlib_skeleton();
  compile::SolvedSign solved = compile::solve_sign(m, l.module->signs[0], 0, params());
  solver::Solution& s = solved.key_postures[0].solution;
  ASSERT_LT(s.constraints[0].score, 0.9);
  s.constraints[0].met = true;  // as a more tolerant solver would say
  s.accepted = true;
  EXPECT_TRUE(compile::sign_diagnostics(m, l.module->signs[0], solved, params(), l.sources).empty());
}

// A sign `name` whose one key posture (line 2) places the palm in front of
// the chest (line 3), which the solver meets.
std::string palm_in_front(const std::string& name) {
  return "SEQUENCE \"" + name + "\"\n  KEY_POSTURE(0) {\n    Place @PA(s) at @ST + <FWD | 3>\n  }\nEnd \"" + name + "\"\n";
}

// Lowers `text` into `l` and solves its one sign.
compile::SolvedSign lower_and_solve(Lowered& l, const std::string& name, const std::string& text) {
  lower(l, name, text);
  if (::testing::Test::HasFatalFailure()) return {};
  return compile::solve_sign(stdlib_skeleton(), l.module->signs[0], 0, params());
}

TEST(SolveDiagnostics, AConstraintTheSolverCouldNotTakeIsAnError) {
  Lowered l;
  compile::SolvedSign solved = lower_and_solve(l, "unmapped.zbd", palm_in_front("unmapped"));
  ASSERT_FALSE(HasFatalFailure());
  const skeleton::Model& m = stdlib_skeleton();
  const ir::Sign& sign = l.module->signs[0];
  compile::SolvedKeyPosture& kp = solved.key_postures[0];
  // Pretend the mapping failed, as it does for a site the skeleton lacks.
  kp.problem.errors.push_back({kp.problem.ids[0], "no site `PA(r)` in the skeleton"});
  kp.problem.ids.clear();
  kp.problem.problem.constraints.clear();
  kp.solution.constraints.clear();
  kp.solution.accepted = true;
  const auto ds = compile::sign_diagnostics(m, sign, solved, params(), l.sources);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, diag::Code::ConstraintNotSolvable);
  EXPECT_EQ(ds[0].severity, diag::Severity::Error);
  EXPECT_EQ(ds[0].message,
            "`Place @PA(s) at @ST + <FWD | 3>` cannot be solved: no site `PA(r)` in the skeleton; it was left out of "
            "key posture 1 of `unmapped`");
  ASSERT_TRUE(ds[0].range);
  EXPECT_EQ(l.sources.line_column(ds[0].range->file, ds[0].range->begin).line, 3u);
}

// Z0606: a collision left at the posture deeper than 1 cm (beyond the
// solver's soft-tissue allowance) is a warning at the key posture naming the
// two parts; a shallower one is within the capsules' error and is not.
TEST(SolveDiagnostics, ACollisionDeeperThanOneCentimetreIsAWarningAtTheKeyPosture) {
  Lowered l;
  compile::SolvedSign solved = lower_and_solve(l, "near.zbd", palm_in_front("near"));
  ASSERT_FALSE(HasFatalFailure());
  solver::Solution& s = solved.key_postures[0].solution;
  ASSERT_TRUE(s.accepted);
  s.collisions = {{"hand(r)", "torso", 0.9}, {"forearm(r)", "forearm(l)", 2.46}};
  const auto ds = compile::sign_diagnostics(stdlib_skeleton(), l.module->signs[0], solved, params(), l.sources);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, diag::Code::BodyCollision);
  EXPECT_EQ(ds[0].severity, diag::Severity::Warning);
  EXPECT_EQ(ds[0].message, "`forearm(r)` and `forearm(l)` interpenetrate by 2.5 cm in key posture 1 of `near`");
  ASSERT_TRUE(ds[0].range);
  EXPECT_EQ(l.sources.line_column(ds[0].range->file, ds[0].range->begin).line, 2u);  // KEY_POSTURE(0)
  ASSERT_EQ(ds[0].notes.size(), 2u);
  EXPECT_EQ(ds[0].notes[1].message.rfind("suggestion: ", 0), 0u) << ds[0].notes[1].message;
}

TEST(SolveDiagnostics, ScoresShowTheDigitsThatPutThemUnderTheThreshold) {
  EXPECT_EQ(compile::format_score(0.5, 0.999), "0.5000");
  EXPECT_EQ(compile::format_score(0.99895, 0.999), "0.99895");
  EXPECT_EQ(compile::format_score(0.99949, 0.999), "0.9995");
  EXPECT_EQ(compile::format_score(0.9989999, 0.999), "0.9989999");
}

}  // namespace
}  // namespace zebc::testing
