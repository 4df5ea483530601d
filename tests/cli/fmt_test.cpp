// `zebc fmt` end to end: stdout, several files, --check and its exit codes,
// -i (rewrites only what changes, keeps permissions), syntax errors (exit 1,
// diagnostics as `zebc parse` prints them, file untouched), usage and I/O
// errors (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tests/support/process.h"

namespace fs = std::filesystem;
using zebc::testing::read_file;
using zebc::testing::run_zebc;

namespace {

const std::string kCanonical = "MACRO m($h)\n  Place @PA($h) at @ST // contact\nEnd\n";
const std::string kMessy = "macro m( $h ) place @PA($h)  at @ST    // contact\n end";
const std::string kBroken = "MACRO m($h)\n  Place @PA($h) @ST\nEnd\n";

class FmtCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("zebc-fmt-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(FmtCli, PrintsTheFormattedFile) {
  auto r = run_zebc({"fmt", write("a.zbd", kMessy)});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kCanonical);
  EXPECT_EQ(r.err, "");
}

TEST_F(FmtCli, SeveralFilesEachAfterAHeader) {
  std::string a = write("a.zbd", kMessy), b = write("b.zbd", kCanonical);
  auto r = run_zebc({"fmt", a, b});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "==> " + a + " <==\n" + kCanonical + "==> " + b + " <==\n" + kCanonical);
}

TEST_F(FmtCli, ImmeubleExampleIsCanonical) {
  auto r = run_zebc({"fmt", "--check", std::string(ZEBC_SOURCE_DIR) + "/tests/golden/fmt/immeuble.zbd"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(FmtCli, CheckListsTheFilesToReformat) {
  std::string a = write("a.zbd", kMessy), b = write("b.zbd", kCanonical);
  auto r = run_zebc({"fmt", "--check", a, b});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, a + "\n");
  EXPECT_EQ(read_file(a), kMessy);  // --check writes nothing
  auto ok = run_zebc({"fmt", "--check", b});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out, "");
}

TEST_F(FmtCli, InPlaceRewritesOnlyWhatChanges) {
  std::string a = write("a.zbd", kMessy), b = write("b.zbd", kCanonical);
  fs::permissions(a, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  auto b_time = fs::last_write_time(b);
  auto r = run_zebc({"fmt", "-i", a, b});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(read_file(a), kCanonical);
  EXPECT_EQ(read_file(b), kCanonical);
  EXPECT_EQ(fs::last_write_time(b), b_time);
  EXPECT_EQ(fs::status(a).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  // No temporary file left beside them.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) entries += e.is_regular_file();
  EXPECT_EQ(entries, 2u);
  auto again = run_zebc({"fmt", "--check", a});
  EXPECT_EQ(again.exit_code, 0) << again.out;
}

TEST_F(FmtCli, SyntaxErrorsAreReportedAndTheFileUntouched) {
  std::string bad = write("bad.zbd", kBroken), good = write("good.zbd", kMessy);
  auto parse = run_zebc({"parse", bad});
  for (const auto& flags : std::vector<std::vector<std::string>>{{}, {"--check"}, {"-i"}}) {
    std::vector<std::string> args{"fmt"};
    args.insert(args.end(), flags.begin(), flags.end());
    args.push_back(bad);
    auto r = run_zebc(args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, parse.err);
    EXPECT_NE(r.err.find("error[Z"), std::string::npos) << r.err;
    EXPECT_EQ(read_file(bad), kBroken);
  }
  // The other files are still formatted.
  auto r = run_zebc({"fmt", "-i", bad, good});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(read_file(good), kCanonical);
  EXPECT_EQ(read_file(bad), kBroken);
}

TEST_F(FmtCli, UsageAndIoErrors) {
  std::string a = write("a.zbd", kMessy);
  EXPECT_EQ(run_zebc({"fmt"}).exit_code, 2);
  EXPECT_EQ(run_zebc({"fmt", "--check", "-i", a}).exit_code, 2);
  EXPECT_EQ(read_file(a), kMessy);
  auto missing = run_zebc({"fmt", (dir_ / "missing.zbd").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing.zbd"), std::string::npos);
  EXPECT_EQ(run_zebc({"fmt", dir_.string()}).exit_code, 2);
  auto help = run_zebc({"fmt", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--check"), std::string::npos);
}

}  // namespace
