// What the golden-file tests share (tests/golden/KIND/NAME.zbd with its
// expectations beside it): the list of inputs, which parameterises each
// suite, and the comparison that ZEBC_UPDATE_GOLDEN=1 turns into a rewrite
// (scripts/update-golden.sh sets it for the suites that write their own).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/process.h"

namespace zebc::testing {

// The stems of the regular files of `dir` (relative to the source tree)
// ending in `extension`, sorted: "tests/golden/parse" -> {"bad_use", ...}.
inline std::vector<std::string> golden_stems(const std::string& dir, const std::string& extension = ".zbd") {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(ZEBC_SOURCE_DIR) / dir))
    if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The test's name for an input: its stem.
inline std::string golden_test_name(const ::testing::TestParamInfo<std::string>& param) { return param.param; }

inline bool updating_goldens() {
  const char* v = std::getenv("ZEBC_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

// Expects `actual` to be the golden at `path` byte for byte, or rewrites
// the golden with it when updating.
inline void compare_or_update_golden(const std::filesystem::path& path, const std::string& actual) {
  if (updating_goldens()) {
    std::ofstream(path, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << "no golden " << path << " (run scripts/update-golden.sh)";
  EXPECT_EQ(actual, read_file(path)) << path.string()
                                     << ": regenerate with scripts/update-golden.sh if the change is intended";
}

}  // namespace zebc::testing
