// Golden tests of the IR passes' diagnostics: tests/golden/check/NAME.zbd is
// an invalid input, NAME.expected the exact stderr of `zebc check --no-solve
// --no-time --werror --stdlib stdlib` on it (exit code 1). Regenerate with
// scripts/update-golden.sh and review the diff.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/golden.h"

namespace fs = std::filesystem;
using zebc::testing::read_file;
using zebc::testing::run_zebc;

namespace {

std::vector<std::string> golden_inputs() { return zebc::testing::golden_stems("tests/golden/check"); }

class GoldenCheck : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(GoldenCheckSet, AtLeastTenInputsCoveringEveryPassCode) {
  auto names = golden_inputs();
  EXPECT_GE(names.size(), 10u);
  std::string all;
  for (const auto& n : names) {
    fs::path expected = fs::path(ZEBC_SOURCE_DIR) / "tests/golden/check" / (n + ".expected");
    EXPECT_TRUE(fs::exists(expected)) << n;
    all += read_file(expected);
  }
  for (const char* code : {"error[Z0530]", "error[Z0531]", "error[Z0532]", "warning[Z0533]"})
    EXPECT_NE(all.find(code), std::string::npos) << code << " has no golden";
}

TEST_P(GoldenCheck, DiagnosticsMatchByteForByte) {
  const std::string name = GetParam();
  fs::current_path(ZEBC_SOURCE_DIR);
  std::string input = "tests/golden/check/" + name + ".zbd";
  auto r = run_zebc({"check", "--no-solve", "--no-time", "--werror", "--stdlib", "stdlib", input});
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty());
  zebc::testing::compare_or_update_golden("tests/golden/check/" + name + ".expected", r.err);
}

INSTANTIATE_TEST_SUITE_P(Inputs, GoldenCheck, ::testing::ValuesIn(golden_inputs()), zebc::testing::golden_test_name);

// A cycle's error names every member: each `Place`/`Orient` of the ring has
// a note at its own line, and the constraint that only reads the ring has none.
TEST(GoldenCheck, ACycleNamesEveryMemberAtItsLine) {
  fs::current_path(ZEBC_SOURCE_DIR);
  auto r = run_zebc({"check", "--no-solve", "tests/golden/check/cycle_three_members.zbd"});
  ASSERT_EQ(r.exit_code, 1);
  for (int line : {5, 6, 7})
    EXPECT_NE(r.err.find("cycle_three_members.zbd:" + std::to_string(line) + ":5: note: `Place"), std::string::npos)
        << line << "\n" << r.err;
  EXPECT_EQ(r.err.find("cycle_three_members.zbd:8:"), std::string::npos) << r.err;
  std::smatch m;
  std::string err = r.err;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("between 3 constraints: `Place @T_TIP\\(r\\)`, `Place @I_TIP\\(r\\)`, `Place @PA\\(l\\)`")));
}
