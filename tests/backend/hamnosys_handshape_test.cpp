// The HamNoSys handshapes of stdlib/hamnosys.zbd (docs/language.md section 10)
// solved: every sign of tests/eval/hamnosys_handshapes.zbd (the 12 base
// handshapes, then the finger and thumb states they leave out, each one key
// posture on the strong hand with the palm free) has every constraint met at
// a score >= 0.98 and its posture within the joint ranges, whatever the seed.
// The SiGML importer writes a handconfig either as one base handshape macro
// or as its five state macros, so the file also checks that each base
// handshape is exactly five state macros and that every state is solved at
// least once.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "backend/compile/solve_module.h"
#include "backend/compile/thumb_constraints.h"
#include "eval_fixture.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

const std::vector<std::string> kShapes{"fist",    "flat",        "finger2",  "finger23", "finger23spread", "finger2345",
                                       "pinch12", "pinch12open", "pinchall", "cee12",    "cee12open",      "ceeall"};
const std::vector<std::string> kFingerStates{"straight", "spread", "closed",  "bent",
                                             "round",    "hooked", "dblbent", "dblhooked"};
const std::vector<std::string> kThumbStates{"out", "alongside", "across", "opposed", "pinch", "pinchall", "cee"};

const ir::Module& hamnosys_handshapes() {
  static const ir::Module module = lower_eval_file("hamnosys_handshapes.zbd");
  return module;
}

bool is_state_macro(const std::string& name) {
  // HN_<finger or thumb>_<state>: "HN_I_round", "HN_T_cee".
  return name.size() > 5 && name.compare(0, 3, "HN_") == 0 && std::string("IMRLT").find(name[3]) != std::string::npos &&
         name[4] == '_';
}

TEST(HamnosysHandshapes, EveryBaseHandshapeHasItsSign) {
  std::set<std::string> names;
  for (const ir::Sign& s : hamnosys_handshapes().signs) {
    names.insert(s.name);
    EXPECT_EQ(s.key_postures.size(), 1u) << s.name;
  }
  for (const std::string& shape : kShapes) EXPECT_EQ(names.count("HN_" + shape), 1u) << shape;
}

// The importer relies on #HN_<shape>($h) being its five state macros and
// nothing else: every constraint of a base handshape's sign comes from a
// state macro called directly by the shape macro, one per finger and thumb.
TEST(HamnosysHandshapes, EachBaseHandshapeIsExactlyFiveStateMacros) {
  for (const ir::Sign& s : hamnosys_handshapes().signs) {
    const std::string& shape = s.name;
    if (shape.rfind("HN_", 0) != 0 || std::find(kShapes.begin(), kShapes.end(), shape.substr(3)) == kShapes.end())
      continue;
    std::set<std::string> states;
    for (const ir::Constraint& c : s.constraints) {
      ASSERT_GE(c.expansion.size(), 2u) << shape;
      EXPECT_EQ(c.expansion.back().macro, shape);
      const std::string& state = c.expansion[c.expansion.size() - 2].macro;
      EXPECT_TRUE(is_state_macro(state)) << shape << " calls " << state;
      states.insert(state);
    }
    std::set<char> parts;
    for (const std::string& state : states) parts.insert(state[3]);
    EXPECT_EQ(states.size(), 5u) << shape;
    EXPECT_EQ(parts, (std::set<char>{'I', 'M', 'R', 'L', 'T'})) << shape;
  }
}

TEST(HamnosysHandshapes, EveryStateMacroIsSolvedAtLeastOnce) {
  std::set<std::string> used;
  for (const ir::Sign& s : hamnosys_handshapes().signs)
    for (const ir::Constraint& c : s.constraints)
      for (const ir::ExpansionFrame& f : c.expansion) used.insert(f.macro);
  for (const char* finger : {"I", "M", "R", "L"})
    for (const std::string& state : kFingerStates) {
      const std::string name = std::string("HN_") + finger + "_" + state;
      EXPECT_EQ(used.count(name), 1u) << name;
    }
  for (const std::string& state : kThumbStates) EXPECT_EQ(used.count("HN_T_" + state), 1u) << "HN_T_" + state;
  for (const std::string& shape : kShapes) EXPECT_EQ(used.count("HN_" + shape), 1u) << "HN_" + shape;
}

class HamnosysSeed : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(HamnosysSeed, EveryConstraintMetAtLeast098) {
  const skeleton::Model& m = stdlib_skeleton();
  solver::SolverParams params;
  params.seed = GetParam();
  const ir::Module& module = hamnosys_handshapes();
  for (std::uint32_t i = 0; i < module.signs.size(); ++i) {
    const compile::SolvedSign solved = compile::solve_sign(m, module.signs[i], i, params);
    ASSERT_EQ(solved.key_postures.size(), 1u);
    const compile::SolvedKeyPosture& k = solved.key_postures[0];
    EXPECT_TRUE(k.problem.errors.empty()) << module.signs[i].name;
    EXPECT_FALSE(compile::thumb_scores(m, k).empty()) << module.signs[i].name << ": no thumb constraint";
    for (const solver::ConstraintResult& c : k.solution.constraints) {
      EXPECT_TRUE(c.met) << module.signs[i].name << ": " << c.label << " score " << c.score << " residual "
                         << c.residual;
      EXPECT_GE(c.score, 0.98) << module.signs[i].name << ": " << c.label;
    }
    EXPECT_TRUE(dependencies::within_ranges(m, k.solution.posture)) << module.signs[i].name;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, HamnosysSeed, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace zebc::testing
