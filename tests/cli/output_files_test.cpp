// write_outputs: all or nothing, no temporary left behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "backend/emit/output_files.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using zebc::emit::write_outputs;
using zebc::testing::read_file;

namespace {

fs::path fresh_dir() {
  static int counter = 0;
  fs::path p = fs::temp_directory_path() / ("zebc-outputs-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST(WriteOutputs, WritesEveryFileAndReplacesAnOldOne) {
  const fs::path dir = fresh_dir();
  std::ofstream(dir / "a.json") << "old";
  EXPECT_EQ(write_outputs({{dir / "a.json", "{}\n"}, {dir / "a.svg", "<svg/>\n"}}), std::nullopt);
  EXPECT_EQ(read_file(dir / "a.json"), "{}\n");
  EXPECT_EQ(read_file(dir / "a.svg"), "<svg/>\n");
  EXPECT_EQ(entries(dir), 2u);
  fs::remove_all(dir);
}

TEST(WriteOutputs, AFailureOnTheSecondFileLeavesTheFirstUntouched) {
  const fs::path dir = fresh_dir();
  std::ofstream(dir / "a.json") << "old";
  // /proc refuses new files even to root.
  const std::string err = write_outputs({{dir / "a.json", "new"}, {"/proc/zebc-test.svg", "x"}}).value_or("");
  EXPECT_NE(err.find("/proc/zebc-test.svg"), std::string::npos) << err;
  EXPECT_EQ(read_file(dir / "a.json"), "old");
  EXPECT_EQ(entries(dir), 1u);  // no temporary left
  fs::remove_all(dir);
}

TEST(WriteOutputs, RefusesADirectoryOrAMissingFolderBeforeWritingAnything) {
  const fs::path dir = fresh_dir();
  fs::create_directories(dir / "sub");
  EXPECT_NE(write_outputs({{dir / "a.json", "x"}, {dir / "sub", "y"}}).value_or("").find("is a directory"), std::string::npos);
  EXPECT_NE(write_outputs({{dir / "a.json", "x"}, {dir / "none/b.svg", "y"}}).value_or("").find("no such directory"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "a.json"));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}
