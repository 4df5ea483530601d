// IR golden tests: tests/golden/ir/NAME.json is `zebc ir --stdlib stdlib
// examples/NAME.zbd`, byte for byte, for every example. Run from the
// repository root so paths are relative. Regenerate with
// scripts/update-golden.sh and review the diff.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/golden.h"

namespace fs = std::filesystem;
using zebc::testing::golden_stems;
using zebc::testing::run_zebc;

namespace {

std::vector<std::string> examples() { return golden_stems("examples"); }

class GoldenIr : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(GoldenIrSet, EveryExampleHasAnIrGoldenAndNoGoldenIsStale) {
  auto inputs = examples();
  ASSERT_FALSE(inputs.empty());
  EXPECT_EQ(golden_stems("tests/golden/ir", ".json"), inputs);
}

TEST_P(GoldenIr, DumpMatchesByteForByte) {
  const std::string name = GetParam();
  fs::current_path(ZEBC_SOURCE_DIR);
  auto r = run_zebc({"ir", "--stdlib", "stdlib", "examples/" + name + ".zbd"});
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  zebc::testing::compare_or_update_golden("tests/golden/ir/" + name + ".json", r.out);
}

TEST(GoldenIr, TheDumpIsTheSameWhereverTheStdlibIs) {
  fs::current_path(ZEBC_SOURCE_DIR);
  auto relative = run_zebc({"ir", "--stdlib", "stdlib", "examples/immeuble.zbd"});
  auto absolute = run_zebc({"ir", "--stdlib", std::string(ZEBC_SOURCE_DIR) + "/stdlib", "examples/immeuble.zbd"});
  ASSERT_EQ(relative.exit_code, 0);
  EXPECT_EQ(relative.out, absolute.out);
  EXPECT_NE(relative.out.find("\"<stdlib>/fingers.zbd:"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Examples, GoldenIr, ::testing::ValuesIn(examples()), zebc::testing::golden_test_name);
