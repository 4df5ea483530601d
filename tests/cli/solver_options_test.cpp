// The solver and animation options of `zebc compile` and `zebc check`
// (tools/zebc/solver_options.h, animation_options.h): every bad value is a
// usage error (exit 2) naming the option and the value, checked before any
// solving, and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/process.h"

namespace fs = std::filesystem;
using zebc::testing::run_zebc;

namespace {

struct BadOption {
  std::vector<std::string> args;
  std::string message;  // a part of stderr
};

TEST(SolverOptions, BadValuesAreUsageErrorsThatNameTheOption) {
  fs::current_path(ZEBC_SOURCE_DIR);
  const std::vector<BadOption> cases = {
      {{"--jobs", "0"}, "jobs must be >= 1"},
      {{"--jobs", "257"}, "invalid --jobs `257`: expected at most 256 threads"},
      {{"-j", "two"}, "invalid --jobs `two`: expected an integer"},
      {{"--seed", "x"}, "invalid --seed `x`: expected a non-negative integer"},
      {{"--seed", "-1"}, "invalid --seed `-1`"},
      {{"--explore", "-1"}, "exploration_count must be >= 0"},
      {{"--explore", "4.5"}, "invalid --explore `4.5`: expected an integer"},
      {{"--refine", "0"}, "refine_count must be >= 1"},
      {{"--refine-round", "0"}, "refine_round must be >= 1"},
      {{"--refine-grace", "-1"}, "refine_grace must be >= 0"},
      {{"--acceptance", "1.5"}, "acceptance must be in (0, 1]"},
      {{"--step", "nan"}, "invalid --step `nan`: expected a number"},
      {{"--method", "newton"}, "invalid --method `newton`: expected dls or jt"},
      {{"--selection", "best"}, "invalid --selection `best`"},
      {{"--selection", "weighted", "--w-comfort", "0", "--w-ik", "0"}, "w_comfort + w_ik must be > 0"},
      {{"--fps", "0"}, "invalid --fps `0`: expected a number > 0"},
      {{"--time-unit", "-0.04"}, "invalid --time-unit `-0.04`"},
      {{"--straighten-steps", "-1"}, "straighten_steps must be in 0..20"},
      {{"--straighten-steps", "21"}, "straighten_steps must be in 0..20"},
      {{"--straighten-steps", "two"}, "invalid --straighten-steps `two`: expected an integer"},
      {{"--hold-trunk", "--free-trunk"}, "--free-trunk and --hold-trunk contradict each other"},
  };
  const std::string out = (fs::path(::testing::TempDir()) / "zebc_solver_options_test.json").string();
  fs::remove(out);
  for (const BadOption& c : cases) {
    std::vector<std::string> args = {"compile", "--stdlib", "stdlib", "examples/moi.zbd", "-o", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    auto r = run_zebc(args);
    SCOPED_TRACE(c.args.front() + " " + c.args[1]);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
  // `zebc check` takes the same solver options.
  auto r = run_zebc({"check", "--stdlib", "stdlib", "examples/moi.zbd", "--jobs", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("jobs must be >= 1"), std::string::npos) << r.err;
}

TEST(SolverOptions, GoodValuesAreTaken) {
  fs::current_path(ZEBC_SOURCE_DIR);
  auto r = run_zebc({"compile", "--stdlib", "stdlib", "examples/moi.zbd", "--jobs", "2", "--seed", "7", "--explore",
                     "16", "--refine", "2", "--method", "jt", "--fps", "30", "--time-unit", "0.05"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"seed\": 7"), std::string::npos);
  EXPECT_NE(r.out.find("\"exploration_count\": 16"), std::string::npos);
  auto tuned = run_zebc({"compile", "--stdlib", "stdlib", "examples/moi.zbd", "--refine-round", "3", "--refine-grace",
                         "0", "--free-trunk"});
  EXPECT_EQ(tuned.exit_code, 0) << tuned.err;
  EXPECT_NE(tuned.out.find("\"refine_round\": 3"), std::string::npos);
  EXPECT_NE(tuned.out.find("\"refine_grace\": 0"), std::string::npos);
  EXPECT_NE(tuned.out.find("\"upright_first\": false"), std::string::npos);
  auto held = run_zebc({"compile", "--stdlib", "stdlib", "examples/moi.zbd", "--hold-trunk", "--straighten-steps", "5"});
  EXPECT_EQ(held.exit_code, 0) << held.err;
  EXPECT_NE(held.out.find("\"hold_trunk\": true"), std::string::npos);
  EXPECT_NE(held.out.find("\"straighten_steps\": 5"), std::string::npos);
}

}  // namespace
