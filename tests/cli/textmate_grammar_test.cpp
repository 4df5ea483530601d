// The TextMate grammar of Zebedee (editors/zebedee.tmLanguage.json, the
// highlighting of the VS Code extension in editors/vscode) run by a real
// client: vscode-textmate, VS Code's own engine, on the Oniguruma WASM build
// of vscode-oniguruma (tests/js/textmate_tokens.mjs). Each file's tokens and
// scopes match its golden, tests/golden/textmate/NAME.tokens, byte for byte
// (one line per token: LINE:COL, the text as a JSON string, every scope
// below source.zebedee); every scope the grammar names appears in some
// golden; and keywords, sigils, numbers and strings inside a comment, and
// keywords and comment markers inside a string, stay comment and string.
//
// ZEBC_UPDATE_GOLDEN=1 rewrites the goldens, as for the other golden suites:
//   ZEBC_UPDATE_GOLDEN=1 build/tests/zebc_cli_tests --gtest_filter='*TextMate*'
// then review the diff: every keyword, sigil, site, macro, number, string
// and comment must keep the scope it had. The client is installed by
// js_client.h; without Node or npm these tests fail: they are part of CI.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/golden.h"
#include "tests/support/js_client.h"
#include "tests/support/temp_dir.h"

namespace zebc::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = ZEBC_SOURCE_DIR;
const fs::path kGrammar = kSource / "editors" / "zebedee.tmLanguage.json";
const char* kGoldenDir = "tests/golden/textmate";
const char* kUpdate = "ZEBC_UPDATE_GOLDEN=1 build/tests/zebc_cli_tests --gtest_filter='*TextMate*'";

// Each golden (tests/golden/textmate/NAME.tokens) and the file it tokenizes,
// relative to the source tree: a sign, a lexicon entry with USE, DEP and
// macro calls, a library of macro definitions, and every kind of token.
struct Input {
  std::string name;
  std::string file;
};
// How CTest names the case (not the struct's bytes).
void PrintTo(const Input& input, std::ostream* os) { *os << input.file; }
const std::vector<Input> kInputs = {
    {"immeuble", "examples/immeuble.zbd"},
    {"acheter", "examples/lexicon/acheter.zbd"},
    {"gestes", "examples/lib/gestes.zbd"},
    {"all_constructs", "tests/data/textmate/all_constructs.zbd"},
};

// One line of textmate_tokens.mjs: `LINE:COL "TEXT" SCOPE SCOPE...`.
struct Token {
  std::string position;  // LINE:COL
  std::string text;
  std::string scopes;  // outermost first, space-separated
};

std::vector<Token> parse_tokens(const std::string& output) {
  std::vector<Token> tokens;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos || space + 1 >= line.size() || line[space + 1] != '"') {
      ADD_FAILURE() << "not a token line: " << line;
      continue;
    }
    std::size_t end = space + 2;  // the closing quote of the JSON string
    while (end < line.size() && line[end] != '"') end += line[end] == '\\' ? 2 : 1;
    if (end + 1 >= line.size()) {
      ADD_FAILURE() << "not a token line: " << line;
      continue;
    }
    tokens.push_back(Token{line.substr(0, space), json::parse(line.substr(space + 1, end - space)).get<std::string>(),
                           line.substr(end + 2)});
  }
  return tokens;
}

// textmate_tokens.mjs's output on `file`; "" after a test failure when it
// could not run.
std::string tokens_of(const fs::path& file) {
  const fs::path work = install_js_clients();
  if (work.empty()) return "";
  const std::string out = (work / fmt::format("textmate-{}.tokens", ::getpid())).string();
  const int code = run_shell(fmt::format("cd {} && timeout 120 node textmate_tokens.mjs {} {} >{} 2>{}.err",
                                         shell_quote(work.string()), shell_quote(kGrammar.string()),
                                         shell_quote(file.string()), shell_quote(out), shell_quote(out)));
  const std::string text = read_file(out), err = read_file(out + ".err");
  fs::remove(out);
  fs::remove(out + ".err");
  EXPECT_EQ(code, 0) << err;
  return code == 0 ? text : "";
}

class TextMateGolden : public ::testing::TestWithParam<Input> {};

TEST_P(TextMateGolden, TokensAndScopesMatchTheGolden) {
  const Input& input = GetParam();
  const std::string actual = tokens_of(kSource / input.file);
  if (actual.empty()) return;  // the failure is reported
  const fs::path golden = kSource / kGoldenDir / (input.name + ".tokens");
  if (updating_goldens()) {
    std::ofstream(golden, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << "no golden " << golden << " (run " << kUpdate << ")";
  EXPECT_EQ(actual, read_file(golden)) << golden.string() << " (the tokens of " << input.file
                                       << "): if the change of the grammar or of the file is intended, regenerate with "
                                       << kUpdate << " and review the diff";
}

std::string input_name(const ::testing::TestParamInfo<Input>& param) { return param.param.name; }

INSTANTIATE_TEST_SUITE_P(Inputs, TextMateGolden, ::testing::ValuesIn(kInputs), input_name);

// Every golden has its input, and every input its golden.
TEST(TextMateGrammar, TheGoldensAreTheInputs) {
  std::set<std::string> inputs;
  for (const Input& input : kInputs) inputs.insert(input.name);
  const std::vector<std::string> stems = golden_stems(kGoldenDir, ".tokens");
  EXPECT_EQ(std::set<std::string>(stems.begin(), stems.end()), inputs);
}

// Every scope the grammar can give (each rule's and each capture's `name`)
// is in some golden: a new rule comes with an input that shows it.
TEST(TextMateGrammar, EveryScopeOfTheGrammarIsInAGolden) {
  const json grammar = json::parse(read_file(kGrammar));
  EXPECT_EQ(grammar["scopeName"], "source.zebedee");
  EXPECT_EQ(grammar["fileTypes"], json::array({"zbd"}));
  std::set<std::string> named;
  std::vector<const json*> todo{&grammar["patterns"], &grammar["repository"]};
  while (!todo.empty()) {
    const json* node = todo.back();
    todo.pop_back();
    if (node->is_object() && node->contains("name") && (*node)["name"].is_string())
      named.insert((*node)["name"].get<std::string>());
    if (node->is_structured())
      for (const json& child : *node) todo.push_back(&child);
  }
  EXPECT_GT(named.size(), 40u);
  std::set<std::string> seen;
  for (const Input& input : kInputs) {
    for (const Token& t : parse_tokens(read_file(kSource / kGoldenDir / (input.name + ".tokens")))) {
      std::istringstream scopes(t.scopes);
      for (std::string s; scopes >> s;) seen.insert(s);
    }
  }
  for (const std::string& name : named) EXPECT_TRUE(seen.count(name)) << name << " is in no golden of " << kGoldenDir;
}

// What looks like code inside a comment is comment, and inside a string is
// string; the same words outside are keywords, sites, macros...
TEST(TextMateGrammar, KeywordsInCommentsAndStringsAreNotKeywords) {
  TempDir dir;
  std::ofstream(dir.path() / "shielded.zbd")
      << "// SEQUENCE \"x\" End KEY_POSTURE(0) { Place @PA(s) at [loc] + <UP | 1.5> } #m($h) DIR!palm _|_ \"y\n"
      << "/* MACRO m($h) For $h = s, w Orient NRM!palm($h) along UP End\n"
      << "   TRANSITION(10) { Accel 1 Arc @PA(s) : <0,0,0> } USE \"a.zbd\" DEP d = 2 // KEEP: HERE: */\n"
      << "USE \"SEQUENCE End Place @PA #m $h [loc] 1.5 // not a comment /* nor this */ \\\" still\"\n"
      << "Place @PA(s) at UP /* c */ // Place\n";
  const std::vector<Token> tokens = parse_tokens(tokens_of(dir.path() / "shielded.zbd"));
  ASSERT_FALSE(tokens.empty());
  std::vector<std::string> last_line;
  for (const Token& t : tokens) {
    const std::string line = t.position.substr(0, t.position.find(':'));
    if (line == "1" || line == "2" || line == "3") {
      EXPECT_EQ(t.scopes.rfind("comment.", 0), 0u) << t.position << " " << t.text << ": " << t.scopes;
    } else if (line == "4") {
      if (t.position == "4:1") {
        EXPECT_EQ(t.scopes, "keyword.control.import.zebedee");
      } else {
        EXPECT_EQ(t.scopes.rfind("string.quoted.double.zebedee", 0), 0u) << t.position << " " << t.text << ": " << t.scopes;
      }
    } else {
      last_line.push_back(t.text + " " + t.scopes);
    }
  }
  const std::vector<std::string> expected{
      "Place keyword.other.place.zebedee",
      "@ variable.other.site.zebedee punctuation.definition.variable.site.zebedee",
      "PA variable.other.site.zebedee",
      "( punctuation.section.parens.begin.zebedee",
      "s constant.language.hand.zebedee",
      ") punctuation.section.parens.end.zebedee",
      "at keyword.other.at.zebedee",
      "UP constant.language.direction.zebedee",
      "/* comment.block.zebedee punctuation.definition.comment.begin.zebedee",
      " c  comment.block.zebedee",
      "*/ comment.block.zebedee punctuation.definition.comment.end.zebedee",
      "// comment.line.double-slash.zebedee punctuation.definition.comment.zebedee",
      " Place comment.line.double-slash.zebedee",
  };
  EXPECT_EQ(last_line, expected);
}

}  // namespace
}  // namespace zebc::testing
