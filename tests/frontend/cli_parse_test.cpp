// `zebc parse` and `zebc explain` end to end: exit codes, I/O errors, output
// formats, the AST dump.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/process.h"

namespace fs = std::filesystem;
using zebc::testing::run_zebc;

namespace {
std::string data(const std::string& name) { return std::string(ZEBC_SOURCE_DIR) + "/tests/frontend/data/" + name; }
std::string golden(const std::string& name) {
  return std::string(ZEBC_SOURCE_DIR) + "/tests/golden/parse/" + name + ".zbd";
}

// Collects every node object (with a "kind") in a dump.
void collect(const nlohmann::json& j, std::vector<const nlohmann::json*>& out) {
  if (j.is_object()) {
    if (j.contains("kind")) out.push_back(&j);
    for (const auto& [k, v] : j.items()) collect(v, out);
  } else if (j.is_array()) {
    for (const auto& v : j) collect(v, out);
  }
}
}  // namespace

TEST(CliParse, ValidFileExitsZeroSilently) {
  auto r = run_zebc({"parse", data("immeuble.zbd")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliParse, DumpAstHasEveryStatementWithItsRange) {
  auto r = run_zebc({"parse", "--dump-ast", data("immeuble.zbd")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  std::vector<const nlohmann::json*> nodes;
  collect(j, nodes);
  std::map<std::string, int> kinds;
  for (const auto* n : nodes) {
    kinds[(*n)["kind"].get<std::string>()]++;
    const auto& range = (*n)["range"];
    ASSERT_TRUE(range.is_object()) << n->dump();
    EXPECT_GE(range["begin"]["line"].get<int>(), 1);
    EXPECT_LE(range["begin"]["offset"].get<int>(), range["end"]["offset"].get<int>());
  }
  // [IMMEUBLE]: 3 DEPs, 2 key postures and a transition, 4 For loops, 4
  // hand-shape calls, 2 Orient _|_ ... and 1 along, 2 Place, 1 Accel, 1 Arc.
  EXPECT_EQ(kinds["Sequence"], 1);
  EXPECT_EQ(kinds["Dep"], 3);
  EXPECT_EQ(kinds["KeyPosture"], 2);
  EXPECT_EQ(kinds["Transition"], 1);
  EXPECT_EQ(kinds["For"], 4);
  EXPECT_EQ(kinds["Call"], 4);
  EXPECT_EQ(kinds["OrientPerp"], 1);
  EXPECT_EQ(kinds["OrientAlong"], 1);
  EXPECT_EQ(kinds["Place"], 2);
  EXPECT_EQ(kinds["Accel"], 1);
  EXPECT_EQ(kinds["Arc"], 1);
  EXPECT_EQ(kinds["Section"], 3);
}

TEST(CliParse, SyntaxErrorsExitOne) {
  auto r = run_zebc({"parse", golden("missing_at")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error[Z0101]: expected `at`, found `@ST`"), std::string::npos) << r.err;
}

TEST(CliParse, MissingFileIsAnIoErrorNamingIt) {
  auto r = run_zebc({"parse", "/nonexistent/sign.zbd"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error[Z0001]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("`/nonexistent/sign.zbd`"), std::string::npos) << r.err;
}

TEST(CliParse, DirectoryIsAnIoErrorNamingIt) {
  std::string dir = std::string(ZEBC_SOURCE_DIR) + "/tests";
  auto r = run_zebc({"parse", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error[Z0002]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST(CliParse, IoErrorWinsOverSyntaxErrorsButAllFilesAreParsed) {
  auto r = run_zebc({"parse", golden("missing_at"), "/nonexistent/x.zbd", data("immeuble.zbd")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected `at`"), std::string::npos);
  EXPECT_NE(r.err.find("/nonexistent/x.zbd"), std::string::npos);
}

TEST(CliParse, NoFileIsAUsageError) {
  auto r = run_zebc({"parse"});
  EXPECT_EQ(r.exit_code, 2);
  auto bad = run_zebc({"parse", "--format", "xml", data("immeuble.zbd")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("`xml`"), std::string::npos);
}

TEST(CliParse, JsonFormatIsOneObjectPerLine) {
  auto r = run_zebc({"parse", "--format", "json", golden("multiple_errors")});
  EXPECT_EQ(r.exit_code, 1);
  std::istringstream lines(r.err);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["severity"], "error");
    EXPECT_EQ(j["code"].get<std::string>().rfind("Z01", 0), 0u);
    EXPECT_GE(j["range"]["begin"]["line"].get<int>(), 3);
    ++n;
  }
  EXPECT_EQ(n, 3);
}

TEST(CliParse, SarifFormatIsOneLogWithResults) {
  auto r = run_zebc({"parse", "--format", "sarif", golden("multiple_errors")});
  EXPECT_EQ(r.exit_code, 1);
  auto log = nlohmann::json::parse(r.err);
  EXPECT_EQ(log["version"], "2.1.0");
  EXPECT_EQ(log["runs"][0]["results"].size(), 3u);
  EXPECT_EQ(log["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["region"]["startLine"], 3);
}

TEST(CliParse, DumpAstOfSeveralFilesIsAnArray) {
  auto r = run_zebc({"parse", "--dump-ast", data("immeuble.zbd"), data("immeuble.zbd")});
  EXPECT_EQ(r.exit_code, 0);
  auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.size(), 2u);
}

TEST(CliExplain, KnownCodePrintsItsExplanation) {
  auto r = run_zebc({"explain", "Z0102"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("Z0102 (error): block not closed\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("`End`"), std::string::npos);
  auto lower = run_zebc({"explain", "z0102"});
  EXPECT_EQ(lower.exit_code, 0);
}

TEST(CliExplain, ListsTheMessagesOfTheCodeWithEllipsesForArguments) {
  auto r = run_zebc({"explain", "Z0102"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\nMessages:\n  expected \u2026 to close `\u2026`, found \u2026\n"), std::string::npos) << r.out;
  // A note is context, not one of the code's messages.
  EXPECT_EQ(r.out.find("started here"), std::string::npos) << r.out;
}

TEST(CliExplain, UnknownCodeSuggestsTheClosest) {
  auto r = run_zebc({"explain", "Z0199"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown diagnostic code `Z0199`"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean `Z01"), std::string::npos) << r.err;
}
