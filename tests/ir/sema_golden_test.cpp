// File-based golden tests of semantic analysis: each tests/golden/sema/NAME.zbd
// is an input; NAME.expected beside it is the exact text of the diagnostics
// that lowering reports (the text renderer's output), compared byte for byte.
// Runs in-process from the repository root so paths in the output are
// relative. Options for one input are written in its first lines:
//
//   // zebc-sema: --dep height=UP --deps tests/golden/sema/x.json --left-handed --stdlib DIR
//
// (an argument runs to the next space). Regenerate with
// scripts/update-golden.sh (it sets ZEBC_UPDATE_GOLDEN=1) and review the diff.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/diagnostics/catalogue.h"
#include "frontend/diagnostics/render.h"
#include "ir/sema/lower.h"
#include "tests/support/golden.h"

namespace fs = std::filesystem;
using zebc::testing::read_file;

namespace {

const char* kDir = "tests/golden/sema";

std::vector<std::string> golden_inputs() { return zebc::testing::golden_stems(kDir); }

zebc::sema::LowerOptions options_of(const std::string& text) {
  zebc::sema::LowerOptions o;
  o.stdlib_dir = "stdlib";
  std::istringstream lines(text);
  std::string line;
  const std::string marker = "// zebc-sema:";
  while (std::getline(lines, line)) {
    if (line.rfind(marker, 0) != 0) continue;
    std::istringstream words(line.substr(marker.size()));
    std::string w;
    while (words >> w) {
      if (w == "--left-handed") o.handedness = zebc::ir::Handedness::Left;
      else if (w == "--deps" && words >> w) o.deps_json_path = w;
      else if (w == "--stdlib" && words >> w) o.stdlib_dir = w;
      else if (w == "--dep" && words >> w) {
        auto eq = w.find('=');
        o.dep_overrides.emplace_back(w.substr(0, eq), eq == std::string::npos ? "" : w.substr(eq + 1));
      }
    }
  }
  return o;
}

struct Outcome {
  std::string text;
  std::vector<zebc::diag::Diagnostic> diagnostics;
};

Outcome lower_golden(const std::string& name) {
  fs::current_path(ZEBC_SOURCE_DIR);
  std::string input = std::string(kDir) + "/" + name + ".zbd";
  zebc::SourceManager sources;
  zebc::diag::DiagnosticEngine diags(sources);
  std::ostringstream out;
  zebc::diag::TextRenderer renderer(out);
  diags.add_consumer(&renderer);
  auto module = zebc::sema::lower_file(input, options_of(read_file(input)), sources, diags);
  diags.finish();
  if (!module) out << "(no module: I/O failure)\n";
  return {out.str(), diags.diagnostics()};
}

class GoldenSema : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(GoldenSema, DiagnosticsMatchByteForByte) {
  const std::string name = GetParam();
  Outcome got = lower_golden(name);
  EXPECT_FALSE(got.diagnostics.empty()) << "a golden input must report something";
  zebc::testing::compare_or_update_golden(fs::path(ZEBC_SOURCE_DIR) / kDir / (name + ".expected"), got.text);
}

INSTANTIATE_TEST_SUITE_P(Inputs, GoldenSema, ::testing::ValuesIn(golden_inputs()), zebc::testing::golden_test_name);

// At least 30 cases, and every code of the sema sections (Z02xx-Z04xx, and
// Z0501-Z0529) reported by at least one of them.
TEST(GoldenSemaSet, CoversEverySemaDiagnosticCode) {
  auto names = golden_inputs();
  EXPECT_GE(names.size(), 30u);
  std::set<std::string> seen;
  for (const auto& n : names)
    for (const auto& d : lower_golden(n).diagnostics) seen.insert(std::string(zebc::diag::info(d.code).id));
  for (const auto& c : zebc::diag::catalogue()) {
    std::string id(c.id);
    bool sema = (id >= "Z0200" && id < "Z0500") || (id >= "Z0500" && id < "Z0530");
    if (sema) {
      EXPECT_TRUE(seen.count(id)) << "no golden reports " << id << " (" << c.summary << ")";
    }
  }
}
