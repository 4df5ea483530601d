// The hand-written lexer (frontend/parse/lexer.cpp) against the lexer ANTLR
// generates from grammar/Zebedee.g4, the definition of the tokens: the same
// tokens (type, channel, offsets, line, column, text) on every .zbd of the
// repository, on deterministic mutants of them, on random byte soups and on
// the malformed inputs the lexer rules single out.
#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <vector>

#include "frontend/parse/internal.h"
#include "tests/support/mutations.h"

namespace {

using namespace zebc::parse::detail;
using namespace zebc::testing::mutations;

struct Token {
  std::size_t type, channel, start, stop, line, column;
  std::string text;
  bool operator==(const Token&) const = default;
};

std::string show(const std::vector<Token>& tokens, std::size_t i) {
  if (i >= tokens.size()) return "(none)";
  const Token& t = tokens[i];
  return "type " + std::to_string(t.type) + " [" + std::to_string(t.start) + ", " + std::to_string(t.stop) +
         "] line " + std::to_string(t.line) + ":" + std::to_string(t.column) + " channel " +
         std::to_string(t.channel) + " `" + t.text + "`";
}

std::vector<Token> plain(const std::vector<std::unique_ptr<antlr4::Token>>& tokens) {
  std::vector<Token> out;
  for (const auto& t : tokens)
    out.push_back({t->getType(), t->getChannel(), t->getStartIndex(), t->getStopIndex(), t->getLine(),
                   t->getCharPositionInLine(), t->getText()});
  return out;
}

// Both lexers on `text`, through the stream and the token source the
// parser uses; empty when they agree, else where they first differ.
std::string difference(const std::string& text) {
  std::lock_guard<std::mutex> lock(antlr_mutex());
  ByteStream input(text);
  ZebedeeLexer lexer(&input);
  lexer.removeErrorListeners();
  const std::vector<Token> generated = plain(lexer.getAllTokens());
  TokenList list(input);
  const std::vector<Token> hand = plain(lex_tokens(text, list));
  for (std::size_t i = 0; i < std::max(generated.size(), hand.size()); ++i)
    if (i >= generated.size() || i >= hand.size() || !(generated[i] == hand[i]))
      return "token " + std::to_string(i) + ": ANTLR " + show(generated, i) + ", hand-written " + show(hand, i);
  return "";
}

const std::vector<std::string>& repository_files() {
  static const std::vector<std::string> files = seeds({"examples", "stdlib", "tests"});
  return files;
}

// Bytes the lexer rules tell apart, weighted towards the delicate ones.
std::string soup(Rng& rng) {
  static const std::vector<std::string> pieces = {
      "a", "Z", "_", "9", "0", ".", "..", "\"", "\\", "\\\"", "\n", "\r", "\r\n", "\t", "\f", " ", "/", "*",
      "/*", "*/", "//", ":", "=", "|", "_|_", "@", "#", "$", "!", "DIR", "nrm", "dIr!", "Key_Posture", "end",
      "Ends", "e", "E5", "1.", ".5", "1.2.3", "12abc", "é", "\xff", "\x80", std::string(1, '\0'), "\x7f", ";",
      "<", ">", "(", ")", "{", "}", "[", "]", ",", "+", "-", "?", "~", "`", "'", "%", "^", "&"};
  std::string s;
  const std::size_t n = rng.below(60);
  for (std::size_t i = 0; i < n; ++i) {
    if (rng.below(8) == 0)
      s += static_cast<char>(rng.next() & 0xFF);
    else
      s += pieces[rng.below(pieces.size())];
  }
  return s;
}

TEST(Lexer, AgreesWithTheGeneratedLexerOnEveryRepositoryFile) {
  ASSERT_GT(repository_files().size(), 100u);
  for (const std::string& text : repository_files()) ASSERT_EQ(difference(text), "") << text.substr(0, 200);
}

TEST(Lexer, AgreesWithTheGeneratedLexerOnMutants) {
  Rng rng{0x1E3E0000ull};
  for (int i = 0; i < 3000; ++i) {
    const std::string text = mutate(repository_files(), rng);
    ASSERT_EQ(difference(text), "") << "mutant " << i << ": " << ::testing::PrintToString(text);
  }
}

TEST(Lexer, AgreesWithTheGeneratedLexerOnRandomBytes) {
  Rng rng{0xB17E5000ull};
  for (int i = 0; i < 5000; ++i) {
    const std::string text = soup(rng);
    ASSERT_EQ(difference(text), "") << "soup " << i << ": " << ::testing::PrintToString(text);
  }
}

TEST(Lexer, AgreesWithTheGeneratedLexerOnMalformedTokens) {
  const std::vector<std::string> inputs = {
      "", "\"abc", "\"ab\\", "\"ab\\\n\"", "\"a\rb\"", "\"\\\\\"x\"", "/* open", "/* a * / b", "/**/", "/*/",
      "/*** x **", "/* a */ */", "// c\r\nx", "1.2.3", "1.", "1..5", ".5", ".5.", ".5.6.", "12abc", "1.5e3",
      "1e.5", "1_", "1.5a.3", "0.5_|_x", "_|_", "__|_", "_|", "@", "@1", "#", "$ x", "DIR!x", "DIR !x", "dirs!",
      "NRM!", "KEY_POSTURE", "key_postures", "endx", "é", "\xff\xfe", std::string("a\0b", 3), ":=:", "::=",
      "a\n\n  b\r\n\tc"};
  for (const std::string& text : inputs) EXPECT_EQ(difference(text), "") << ::testing::PrintToString(text);
}

}  // namespace
