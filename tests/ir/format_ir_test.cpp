// `zebc fmt` keeps semantics: every example lowered from its formatted text,
// through the IR passes, gives the same IR (source locations aside) as from
// its own text; and so does every example against a standard library whose
// files are all formatted (the stdlib holds macros only: its meaning shows in
// the signs that use them).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "frontend/diagnostics/engine.h"
#include "frontend/format/format.h"
#include "ir/dump/json.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using namespace zebc;

namespace {

const fs::path kRoot = ZEBC_SOURCE_DIR;

// Every location in an IR dump is a "file:line:col-line:col" string.
void strip_locations(nlohmann::json& j) {
  static const std::regex location(R"(^.*:\d+:\d+-\d+:\d+$)");
  if (j.is_object() || j.is_array()) {
    for (auto& x : j) strip_locations(x);
  } else if (j.is_string() && std::regex_match(j.get<std::string>(), location)) {
    j = "<location>";
  }
}

// The IR of `path` (its text replaced by `text` if given) against `stdlib`.
std::string ir_of(const fs::path& path, const std::string* text, const fs::path& stdlib) {
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  sema::LowerOptions options;
  options.stdlib_dir = stdlib.string();
  std::optional<ir::Module> module;
  if (text) {
    module = sema::lower_loaded(sources.add_file(path.string(), *text), options, sources, diags);
  } else {
    module = sema::lower_file(path.string(), options, sources, diags);
  }
  EXPECT_TRUE(module.has_value()) << path;
  if (!module) return {};
  for (auto& d : ir::run_passes(*module)) diags.report(std::move(d));
  EXPECT_FALSE(diags.has_errors()) << path;
  ir::DumpOptions dump;
  dump.stdlib_dir = options.stdlib_dir;
  auto j = ir::to_json(*module, sources, dump);
  strip_locations(j);
  return j.dump(1);
}

std::vector<fs::path> zbd_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".zbd") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string formatted(const fs::path& path) {
  format::Result r = format::format_text(path.string(), zebc::testing::read_file(path));
  EXPECT_EQ(r.status, format::Result::Status::Ok) << path << ": " << r.error;
  return r.text;
}

TEST(FormatIr, EveryExampleKeepsItsIr) {
  auto examples = zbd_files(kRoot / "examples");
  ASSERT_GT(examples.size(), 5u);
  for (const auto& path : examples) {
    std::string text = formatted(path);
    std::string before = ir_of(path, nullptr, kRoot / "stdlib");
    std::string after = ir_of(path, &text, kRoot / "stdlib");
    EXPECT_FALSE(before.empty()) << path;
    EXPECT_EQ(before, after) << path;
  }
}

TEST(FormatIr, AFormattedStdlibGivesTheSameIr) {
  fs::path tmp = fs::temp_directory_path() / ("zebc-fmt-stdlib-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::size_t zbd = 0;
  for (const auto& e : fs::directory_iterator(kRoot / "stdlib")) {
    if (!e.is_regular_file()) continue;
    if (e.path().extension() == ".zbd") {
      std::ofstream(tmp / e.path().filename(), std::ios::binary) << formatted(e.path());
      ++zbd;
    } else {
      fs::copy_file(e.path(), tmp / e.path().filename());
    }
  }
  ASSERT_GT(zbd, 0u);
  for (const auto& path : zbd_files(kRoot / "examples"))
    EXPECT_EQ(ir_of(path, nullptr, kRoot / "stdlib"), ir_of(path, nullptr, tmp)) << path;
  fs::remove_all(tmp);
}

}  // namespace
