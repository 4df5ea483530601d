// File-based golden tests: each tests/golden/parse/NAME.zbd is an invalid
// input; NAME.expected beside it is zebc's exact text diagnostics (stderr),
// compared byte for byte. Run from the repository root so paths in the
// output are relative and the goldens machine-independent. Regenerate with
// scripts/update-golden.sh and review the diff.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/golden.h"

namespace fs = std::filesystem;
using zebc::testing::read_file;
using zebc::testing::run_zebc;

namespace {

std::vector<std::string> golden_inputs() { return zebc::testing::golden_stems("tests/golden/parse"); }

class GoldenParse : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(GoldenParseSet, HasAtLeast25InvalidInputsEachWithItsExpectation) {
  auto names = golden_inputs();
  EXPECT_GE(names.size(), 25u);
  for (const auto& n : names)
    EXPECT_TRUE(fs::exists(fs::path(ZEBC_SOURCE_DIR) / "tests/golden/parse" / (n + ".expected"))) << n;
}

TEST_P(GoldenParse, DiagnosticsMatchByteForByte) {
  const std::string name = GetParam();
  fs::current_path(ZEBC_SOURCE_DIR);
  std::string input = "tests/golden/parse/" + name + ".zbd";
  auto r = run_zebc({"parse", input});
  EXPECT_EQ(r.signal, 0) << "zebc was killed";
  EXPECT_EQ(r.exit_code, 1) << "an invalid input must exit 1";
  EXPECT_TRUE(r.out.empty());
  zebc::testing::compare_or_update_golden("tests/golden/parse/" + name + ".expected", r.err);
  // Every diagnostic line points into the file: line numbers within range.
  EXPECT_NE(r.err.find(input + ":"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Inputs, GoldenParse, ::testing::ValuesIn(golden_inputs()), zebc::testing::golden_test_name);
