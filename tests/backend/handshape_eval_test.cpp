// The handshape library (docs/language.md section 10) against the thesis' thumb
// evaluation (docs/anatomy.md section 3): every sign of tests/eval/handshapes.zbd
// (the 22 configurations, each one key posture calling one stdlib handshape
// on the strong hand) solves with every constraint met and every thumb
// constraint at a score >= 0.98 (the thesis' minimum was 0.694), whatever
// the seed. bench/handshape_bench.cpp reports the scores over 10 seeds.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "backend/compile/solve_module.h"
#include "backend/compile/thumb_constraints.h"
#include "eval_fixture.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

const ir::Module& handshapes() {
  static const ir::Module module = lower_eval_file("handshapes.zbd");
  return module;
}

TEST(Handshapes, TheThesisConfigurationsAreAllThere) {
  std::set<std::string> names;
  for (const ir::Sign& s : handshapes().signs) names.insert(s.name);
  // 22 configurations: the static letters (G stands for G/Q, K for K/P).
  const std::set<std::string> expected{"HS_A", "HS_B", "HS_C", "HS_D", "HS_E", "HS_F", "HS_G", "HS_H",
                                       "HS_I", "HS_K", "HS_L", "HS_M", "HS_N", "HS_O", "HS_R", "HS_S",
                                       "HS_T", "HS_U", "HS_V", "HS_W", "HS_X", "HS_Y"};
  EXPECT_EQ(names, expected);
  for (const ir::Sign& s : handshapes().signs) EXPECT_EQ(s.key_postures.size(), 1u) << s.name;
}

class HandshapeSeed : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(HandshapeSeed, EveryConstraintMetAndEveryThumbConstraintAtLeast098) {
  const skeleton::Model& m = stdlib_skeleton();
  solver::SolverParams params;
  params.seed = GetParam();
  const ir::Module& module = handshapes();
  for (std::uint32_t i = 0; i < module.signs.size(); ++i) {
    const compile::SolvedSign solved = compile::solve_sign(m, module.signs[i], i, params);
    ASSERT_EQ(solved.key_postures.size(), 1u);
    const compile::SolvedKeyPosture& k = solved.key_postures[0];
    EXPECT_TRUE(k.problem.errors.empty()) << module.signs[i].name;
    const std::vector<double> thumb = compile::thumb_scores(m, k);
    EXPECT_FALSE(thumb.empty()) << module.signs[i].name << ": no thumb constraint";
    for (double score : thumb) EXPECT_GE(score, 0.98) << module.signs[i].name;
    for (const solver::ConstraintResult& c : k.solution.constraints)
      EXPECT_TRUE(c.met) << module.signs[i].name << ": " << c.label << " score " << c.score << " residual " << c.residual;
    EXPECT_TRUE(dependencies::within_ranges(m, k.solution.posture)) << module.signs[i].name;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, HandshapeSeed, ::testing::Values(1u, 2u, 3u));

// The finger and thumb states alone, and the common shapes.
TEST(Handshapes, EveryOtherMacroOfTheLibraryIsMet) {
  const skeleton::Model& m = stdlib_skeleton();
  const ir::Module module = lower_eval_file("hand_states.zbd");
  EXPECT_GE(module.signs.size(), 24u);
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    solver::SolverParams params;
    params.seed = seed;
    for (std::uint32_t i = 0; i < module.signs.size(); ++i) {
      const compile::SolvedSign solved = compile::solve_sign(m, module.signs[i], i, params);
      for (const solver::ConstraintResult& c : solved.key_postures.at(0).solution.constraints)
        EXPECT_TRUE(c.met) << module.signs[i].name << " seed " << seed << ": " << c.label << " score " << c.score;
    }
  }
}

}  // namespace
}  // namespace zebc::testing
