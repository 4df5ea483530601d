// The renderers: exact text layout (tabs, UTF-8, notes, fix-its), JSON and
// SARIF structure.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "frontend/diagnostics/render.h"
#include "frontend/source/source_manager.h"

using namespace zebc;
using namespace zebc::diag;

namespace {
struct Fixture {
  SourceManager sm;
  FileId f = sm.add_file("dir/x.zbd", "SEQUENCE \"a\"\n\t\"\xC3\xA9\" Place @PA(s) @ST\nEnd\n");
};
}  // namespace

TEST(RenderText, LocationSourceLineAndUnderline) {
  Fixture fx;
  // `@ST` on line 2: bytes 13 + 1 (tab) + 4 ("é") + 1 + 13 ...
  std::string_view text = fx.sm.contents(fx.f);
  auto at = static_cast<std::uint32_t>(text.find("@ST"));
  auto d = Diagnostic::make(Code::UnexpectedToken, "expected `at`, found `@ST`", SourceRange{fx.f, at, at + 3});
  d.note("`SEQUENCE` started here", SourceRange{fx.f, 0, 8});
  d.note("a note without a place");
  d.fixit({FixIt::Kind::Insert, SourceRange{fx.f, at, at}, "at ", ""});
  std::string out = render_text(d, fx.sm);
  // Column 19: the tab and "é" count one character each; the echoed tab
  // is expanded to 8 columns and the caret follows.
  EXPECT_EQ(out,
            "dir/x.zbd:2:19: error[Z0101]: expected `at`, found `@ST`\n"
            " 2 |         \"\xC3\xA9\" Place @PA(s) @ST\n"
            "   |                          ^~~\n"
            "dir/x.zbd:1:1: note: `SEQUENCE` started here\n"
            " 1 | SEQUENCE \"a\"\n"
            "   | ^-------\n"
            "note: a note without a place\n"
            "dir/x.zbd:2:19: help: insert `at `\n");
}

TEST(RenderText, EmptyRangeAndFilelessDiagnostics) {
  Fixture fx;
  auto end = static_cast<std::uint32_t>(fx.sm.contents(fx.f).size());
  auto d = Diagnostic::make(Code::UnclosedBlock, "x", SourceRange{fx.f, end, end});
  std::string out = render_text(d, fx.sm);
  EXPECT_NE(out.find("dir/x.zbd:4:1: error[Z0102]: x\n"), std::string::npos) << out;
  EXPECT_NE(out.find("^"), std::string::npos);
  auto io = Diagnostic::make(Code::FileNotFound, "cannot read `q`: no such file or directory");
  EXPECT_EQ(render_text(io, fx.sm), "zebc: error[Z0001]: cannot read `q`: no such file or directory\n");
}

TEST(RenderText, LongLinesAreWindowedAndControlBytesReplaced) {
  SourceManager sm;
  std::string line(5000, 'a');
  line[2500] = '\0';
  FileId f = sm.add_file("long.zbd", line);
  auto d = Diagnostic::make(Code::BadCharacter, "x", SourceRange{f, 2500, 2501});
  std::string out = render_text(d, sm);
  EXPECT_LT(out.size(), 800u);
  EXPECT_NE(out.find("..."), std::string::npos);
  EXPECT_EQ(out.find('\0'), std::string::npos);
  EXPECT_NE(out.find("\xEF\xBF\xBD"), std::string::npos);
}

TEST(RenderJson, OneObjectWithRangesNotesAndFixits) {
  Fixture fx;
  auto d = Diagnostic::make(Code::BadNumber, "bad number `1.2.3`", SourceRange{fx.f, 0, 8});
  d.note("n", SourceRange{fx.f, 14, 15});
  d.fixit({FixIt::Kind::Replace, SourceRange{fx.f, 0, 8}, "X", ""});
  auto j = nlohmann::json::parse(render_json(d, fx.sm));
  EXPECT_EQ(j["code"], "Z0105");
  EXPECT_EQ(j["severity"], "error");
  EXPECT_EQ(j["file"], "dir/x.zbd");
  EXPECT_EQ(j["range"]["begin"]["line"], 1);
  EXPECT_EQ(j["range"]["begin"]["column"], 1);
  EXPECT_EQ(j["range"]["end"]["column"], 9);
  EXPECT_EQ(j["notes"][0]["range"]["begin"]["line"], 2);
  EXPECT_EQ(j["fixits"][0]["kind"], "replace");
  EXPECT_EQ(j["fixits"][0]["text"], "X");
}

TEST(RenderSarif, LogWithRulesAndResults) {
  Fixture fx;
  std::vector<Diagnostic> ds{Diagnostic::make(Code::UnexpectedToken, "m", SourceRange{fx.f, 13, 16})};
  auto log = nlohmann::json::parse(render_sarif(ds, fx.sm));
  EXPECT_EQ(log["version"], "2.1.0");
  ASSERT_EQ(log["runs"].size(), 1u);
  const auto& run = log["runs"][0];
  EXPECT_EQ(run["tool"]["driver"]["name"], "zebc");
  EXPECT_EQ(run["tool"]["driver"]["rules"].size(), catalogue().size());
  const auto& r = run["results"][0];
  EXPECT_EQ(r["ruleId"], "Z0101");
  EXPECT_EQ(r["level"], "error");
  EXPECT_EQ(r["message"]["text"], "m");
  const auto& loc = r["locations"][0]["physicalLocation"];
  EXPECT_EQ(loc["artifactLocation"]["uri"], "dir/x.zbd");
  EXPECT_EQ(loc["region"]["startLine"], 2);
  EXPECT_EQ(loc["region"]["startColumn"], 1);
  EXPECT_EQ(loc["region"]["endColumn"], 4);
}

TEST(Engine, CountsAndForwards) {
  SourceManager sm;
  DiagnosticEngine e(sm);
  std::ostringstream out;
  JsonRenderer json(out);
  e.add_consumer(&json);
  e.report(Diagnostic::make(Code::FileNotFound, "a"));
  e.report(Diagnostic::make(Code::TooManyErrors, "b"));
  EXPECT_EQ(e.error_count(), 1u);
  EXPECT_EQ(e.warning_count(), 0u);
  EXPECT_EQ(e.diagnostics().size(), 2u);
  std::istringstream lines(out.str());
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(nlohmann::json::accept(line)) << line;
    ++n;
  }
  EXPECT_EQ(n, 2);
}

// A diagnostic in a translated file is reported where its text came from,
// the translation's range kept as the first note; a fix-it of the
// translation is dropped (it would edit a file the user does not have).
TEST(Engine, PlacesADiagnosticOfATranslationAtItsOrigin) {
  SourceManager sm;
  const FileId xml = sm.add_file("s.sigml", "<a/>\n<b/>\n");
  const SourceRange a{xml, 0, 2}, b{xml, 5, 7};
  const FileId zbd = sm.add_translation("s.sigml.zbd", "one\ntwo\nthree\n", {{0, a}, {8, b}});
  DiagnosticEngine e(sm);
  Diagnostic d = Diagnostic::make(Code::UnexpectedToken, "m", SourceRange{zbd, 9, 11});
  d.fixit({FixIt::Kind::Remove, SourceRange{zbd, 9, 11}, "", "remove it"});
  e.report(std::move(d));
  e.report(Diagnostic::make(Code::UnexpectedToken, "m", SourceRange{zbd, 4, 5}));
  e.report(Diagnostic::make(Code::UnexpectedToken, "m", SourceRange{xml, 5, 6}));
  const Diagnostic& first = e.diagnostics()[0];
  EXPECT_EQ(*first.range, b);
  ASSERT_FALSE(first.notes.empty());
  EXPECT_EQ(*first.notes[0].range, (SourceRange{zbd, 9, 11}));
  EXPECT_TRUE(first.fixits.empty());
  EXPECT_EQ(*e.diagnostics()[1].range, a);  // "two" is still from the first origin
  EXPECT_EQ(*e.diagnostics()[2].range, (SourceRange{xml, 5, 6}));  // not a translation: as it was
  EXPECT_TRUE(e.diagnostics()[2].notes.empty());
}
