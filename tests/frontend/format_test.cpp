// The formatter (frontend/format): the canonical layout of docs/fmt.md, on
// small inputs and on every example and stdlib file: idempotent, the same
// AST (ranges aside), comments kept; and on the mutants of the robustness
// corpus that parse without error.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "frontend/format/format.h"
#include "frontend/format/trivia.h"
#include "tests/frontend/parse_helpers.h"
#include "tests/support/mutations.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using namespace zebc;
using zebc::testing::parse_text;

namespace {

// Formats `text`, expecting success.
std::string fmt_ok(const std::string& text) {
  format::Result r = format::format_text("test.zbd", text);
  EXPECT_EQ(r.status, format::Result::Status::Ok) << r.error << "\n--- input:\n" << text;
  return r.text;
}

std::string shape(const std::string& text) {
  auto p = parse_text(text);
  EXPECT_EQ(p.diags->error_count(), 0u) << text;
  return format::ast_shape(p.file, *p.sources);
}

// The properties every formatted text has, checked independently of the
// formatter's own checks.
void expect_sound(const std::string& text, const std::string& where) {
  format::Result r = format::format_text("test.zbd", text);
  ASSERT_EQ(r.status, format::Result::Status::Ok) << where << ": " << r.error;
  EXPECT_EQ(shape(r.text), shape(text)) << where;
  EXPECT_EQ(format::comment_texts(r.text), format::comment_texts(text)) << where;
  EXPECT_EQ(fmt_ok(r.text), r.text) << where << ": not idempotent";
  // Layout invariants, outside block comments (whose inner lines are the
  // author's): no trailing blanks, no two blank lines in a row, one newline
  // at the end.
  std::string code = r.text, flat = r.text;
  for (const auto& c : format::scan_comments(code))
    if (!c.is_line)
      for (std::uint32_t i = c.begin; i < c.end; ++i) {
        flat[i] = 'x';
        if (code[i] != '\n') code[i] = 'x';
      }
  if (!r.text.empty()) {
    EXPECT_EQ(r.text.back(), '\n') << where;
    EXPECT_EQ(flat.find("\n\n\n"), std::string::npos) << where;
    EXPECT_NE(r.text.substr(r.text.size() >= 2 ? r.text.size() - 2 : 0), "\n\n") << where;
  }
  std::size_t line_start = 0;
  for (std::size_t i = 0; i <= code.size(); ++i) {
    if (i == code.size() || code[i] == '\n') {
      std::string line = code.substr(line_start, i - line_start);
      if (!line.empty()) {
        EXPECT_NE(line.back(), ' ') << where << ": trailing blank in `" << line << "`";
      }
      line_start = i + 1;
    }
  }
}

std::vector<fs::path> zbd_files(std::initializer_list<const char*> dirs) {
  std::vector<fs::path> out;
  for (const char* d : dirs)
    for (const auto& e : fs::recursive_directory_iterator(fs::path(ZEBC_SOURCE_DIR) / d))
      if (e.is_regular_file() && e.path().extension() == ".zbd") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------- rules

TEST(Format, ImmeubleIsCanonical) {
  std::string immeuble = zebc::testing::read_file(fs::path(ZEBC_SOURCE_DIR) / "tests/golden/fmt/immeuble.zbd");
  ASSERT_FALSE(immeuble.empty());
  EXPECT_EQ(fmt_ok(immeuble), immeuble);
}

TEST(Format, ImmeubleFromAMessyLayout) {
  std::string canonical = zebc::testing::read_file(fs::path(ZEBC_SOURCE_DIR) / "tests/golden/fmt/immeuble.zbd");
  std::string messy = zebc::testing::read_file(fs::path(ZEBC_SOURCE_DIR) / "tests/golden/fmt/immeuble_messy.zbd");
  ASSERT_FALSE(messy.empty());
  EXPECT_NE(messy, canonical);
  EXPECT_EQ(fmt_ok(messy), canonical);
}

TEST(Format, KeywordsSpacingAndIndentation) {
  EXPECT_EQ(fmt_ok("sequence \"s\" dep d=1 key_posture( 0 ){ keep : place @PA( s ) at @ST+< up|[ d ] > "
                   "orient dir! palm(s) _|_ nrm!palm(w) here: for $h=s,w #wrench( $h,small ) end } "
                   "transition(2){accel -1 arc @PA(s):< 0 , 0 , 1 >} key_posture(0){} end \"s\""),
            "SEQUENCE \"s\"\n"
            "  DEP d = 1\n"
            "\n"
            "  KEY_POSTURE(0) {\n"
            "    KEEP:\n"
            "      Place @PA(s) at @ST + <up | [d]>\n"
            "      Orient DIR!palm(s) _|_ NRM!palm(w)\n"
            "    HERE:\n"
            "      For $h = s, w\n"
            "        #wrench($h, small)\n"
            "      End\n"
            "  }\n"
            "\n"
            "  TRANSITION(2) {\n"
            "    Accel -1\n"
            "    Arc @PA(s) : <0,0,1>\n"
            "  }\n"
            "\n"
            "  KEY_POSTURE(0) {\n"
            "  }\n"
            "End \"s\"\n");
}

TEST(Format, MacrosUsesAliasesAndExpressions) {
  EXPECT_EQ(fmt_ok("use \"a.zbd\"\nUSE \"b.zbd\"\nmacro m( $a,$b ) x:=( $a+ -$b )*2 Orient ! palm($a) "
                   "along -(x) End"),
            "USE \"a.zbd\"\n"
            "USE \"b.zbd\"\n"
            "\n"
            "MACRO m($a, $b)\n"
            "  x := ($a + -$b) * 2\n"
            "  Orient !palm($a) along -(x)\n"
            "End\n");
}

TEST(Format, NumbersNamesAndStringsAsWritten) {
  EXPECT_EQ(fmt_ok("SEQUENCE \"\\\"q\\\"\" DEP Big_One = 1.50 KEY_POSTURE(00) { Place @ABST at @ABST + "
                   "<Up | Big_One> } End"),
            "SEQUENCE \"\\\"q\\\"\"\n"
            "  DEP Big_One = 1.50\n"
            "\n"
            "  KEY_POSTURE(00) {\n"
            "    Place @ABST at @ABST + <Up | Big_One>\n"
            "  }\n"
            "End\n");
}

TEST(Format, EmptyFileAndOnlyComments) {
  EXPECT_EQ(fmt_ok(""), "");
  EXPECT_EQ(fmt_ok("  \n\n"), "");
  EXPECT_EQ(fmt_ok("// a\n\n\n/* b */   \n"), "// a\n\n/* b */\n");
}

// ---------------------------------------------------------------- comments

TEST(Format, CommentsStayInPlace) {
  const std::string in =
      "// header\n"
      "\n"
      "\n"
      "SEQUENCE \"s\" // the sign\n"
      "   DEP d = 1      // trailing\n"
      "   /* before the key posture */\n"
      "   KEY_POSTURE(0) {\n"
      "   // before KEEP\n"
      "   KEEP:\n"
      "   Place @PA(s) /* inline */ at @ST\n"
      "   // end of KEEP\n"
      "   HERE:   // after a label\n"
      "   Place @PA(w)\n"
      "   // in the middle\n"
      "   at @ST\n"
      "   Place @I_TIP(s) at @ST // c1\n"
      "   + UP\n"
      "   /* last */\n"
      "   }\n"
      "End \"s\" // done\n"
      "// the end\n";
  EXPECT_EQ(fmt_ok(in),
            "// header\n"
            "\n"
            "SEQUENCE \"s\" // the sign\n"
            "  DEP d = 1  // trailing\n"
            "\n"
            "  /* before the key posture */\n"
            "  KEY_POSTURE(0) {\n"
            "    // before KEEP\n"
            "    KEEP:\n"
            "      Place @PA(s) /* inline */ at @ST\n"
            "    // end of KEEP\n"
            "    HERE: // after a label\n"
            "      Place @PA(w)\n"
            "          // in the middle\n"
            "          at @ST\n"
            "      Place @I_TIP(s) at @ST // c1\n"
            "          + UP\n"
            "    /* last */\n"
            "  }\n"
            "End \"s\" // done\n"
            "// the end\n");
  expect_sound(in, "comments");
}

TEST(Format, TrailingCommentsOfConsecutiveLinesAligned) {
  EXPECT_EQ(fmt_ok("SEQUENCE \"s\"\n DEP a = 1 // one\n DEP longer = @ST + UP /* two */\n\n DEP b = 2    // alone\n"
                   " KEY_POSTURE(0) { Place @PA(s) at [a] // x\n Place @PA(w) /* mid */ at [b] } End\n"),
            "SEQUENCE \"s\"\n"
            "  DEP a = 1             // one\n"
            "  DEP longer = @ST + UP /* two */\n"
            "\n"
            "  DEP b = 2 // alone\n"
            "\n"
            "  KEY_POSTURE(0) {\n"
            "    Place @PA(s) at [a] // x\n"
            "    Place @PA(w) /* mid */ at [b]\n"
            "  }\n"
            "End\n");
}

TEST(Format, BlockCommentLeadingATokenKeepsIt) {
  EXPECT_EQ(fmt_ok("MACRO m($h)\n/* why */ Place @PA($h) at @ST\n  /* a\n     b */\nEnd\n"),
            "MACRO m($h)\n  /* why */ Place @PA($h) at @ST\n  /* a\n     b */\nEnd\n");
}

TEST(Format, CommentMarkersInStringsAreNotComments) {
  EXPECT_EQ(fmt_ok("USE   \"a//b/*c*/.zbd\"   // real\n"), "USE \"a//b/*c*/.zbd\" // real\n");
}

TEST(Format, BlankLinesKeptAtMostOne) {
  EXPECT_EQ(fmt_ok("MACRO m($h)\n\n\n  #a($h)\n\n\n\n  #b($h)\n  #c($h)\n\nEnd\n"),
            "MACRO m($h)\n  #a($h)\n\n  #b($h)\n  #c($h)\nEnd\n");
}

TEST(Format, SyntaxErrorsAreNotFormatted) {
  format::Result r = format::format_text("bad.zbd", "SEQUENCE \"s\" KEY_POSTURE(0) { Place @PA(s) } End");
  EXPECT_EQ(r.status, format::Result::Status::SyntaxErrors);
  EXPECT_TRUE(r.text.empty());
}

// ---------------------------------------------------------------- corpus

TEST(Format, EveryExampleAndStdlibFile) {
  auto files = zbd_files({"examples", "stdlib", "tests/golden/parse", "tests/frontend/data"});
  ASSERT_GT(files.size(), 10u);
  std::size_t formatted = 0;
  for (const auto& path : files) {
    std::string text = zebc::testing::read_file(path);
    // Only the files that parse: the data folders hold broken inputs too.
    if (parse_text(text).diags->error_count() > 0) {
      EXPECT_EQ(path.string().find("/examples/"), std::string::npos) << path;
      EXPECT_EQ(path.string().find("/stdlib/"), std::string::npos) << path;
      continue;
    }
    expect_sound(text, path.string());
    ++formatted;
  }
  EXPECT_GE(formatted, 19u);
}

// Layout-only edits, which mostly keep a file valid: a run of whitespace
// replaced by other whitespace, a comment or a line break, a keyword's letter
// case changed.
std::string relayout(const std::string& seed, zebc::testing::mutations::Rng& rng) {
  static const char* const kGaps[] = {" ", "  ", "\n", "\n\n\n", "\t", "\r\n", " /* c */ ", "/**/", " // c\n",
                                      "\n// c\n", "\n\n/* a\n  b */\n", "\f"};
  std::string s = seed;
  int edits = 1 + static_cast<int>(rng.below(8));
  for (int e = 0; e < edits; ++e) {
    std::size_t at = rng.below(s.size() + 1);
    std::size_t gap = s.find_first_of(" \n\t", at);
    if (gap == std::string::npos) continue;
    std::size_t end = s.find_first_not_of(" \n\t\r", gap);
    if (end == std::string::npos) end = s.size();
    if (rng.below(3) == 0) {
      // Flip the case of the word after the gap (a keyword, or a name: then
      // the tree changes, which the checks see as another valid input).
      for (std::size_t i = end; i < s.size() && std::isalpha(static_cast<unsigned char>(s[i])); ++i)
        s[i] = static_cast<char>(rng.below(2) ? std::toupper(static_cast<unsigned char>(s[i]))
                                              : std::tolower(static_cast<unsigned char>(s[i])));
    } else {
      s.replace(gap, end - gap, kGaps[rng.below(std::size(kGaps))]);
    }
  }
  return s;
}

TEST(Format, ValidMutantsOfTheRobustnessCorpus) {
  using namespace zebc::testing::mutations;
  auto pool = seeds({"examples", "stdlib", "tests/frontend/data", "tests/golden/parse"});
  ASSERT_FALSE(pool.empty());
  Rng rng{20261214};
  int valid = 0, layout_valid = 0;
  // The shared mutations (most break the file; the valid ones are kept) ...
  for (int i = 0; i < 2500; ++i) {
    std::string input = mutate(pool, rng);
    if (parse_text(input).diags->error_count() > 0) continue;
    ++valid;
    expect_sound(input, "mutant " + std::to_string(i));
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "first failing mutant:\n" << input;
      return;
    }
  }
  // ... and layout mutations of the valid seeds.
  std::vector<std::string> valid_seeds;
  for (const auto& s : pool)
    if (parse_text(s).diags->error_count() == 0) valid_seeds.push_back(s);
  ASSERT_FALSE(valid_seeds.empty());
  for (int i = 0; i < 300; ++i) {
    std::string input = relayout(valid_seeds[rng.below(valid_seeds.size())], rng);
    if (parse_text(input).diags->error_count() > 0) continue;
    ++layout_valid;
    expect_sound(input, "layout mutant " + std::to_string(i));
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "first failing layout mutant:\n" << input;
      return;
    }
  }
  EXPECT_GE(valid, 100);
  EXPECT_GE(layout_valid, 100);
}

}  // namespace
