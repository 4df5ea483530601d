// The hand-written lexer: the tokens of the lexer rules of grammar/Zebedee.g4
// (the grammar stays the definition; tests/frontend/lexer_test.cpp compares
// the two lexers token by token). The generated ANTLR lexer spent most of a
// parse's instructions on its DFA (a lock and a hash-map search per
// character); this one decides each token from its first bytes.
#include <array>

#include "frontend/parse/internal.h"

namespace zebc::parse::detail {
namespace {

using L = ZebedeeLexer;

// What a skipped token (comment, white space) is matched as.
constexpr std::size_t kSkip = 0;

enum : unsigned char { kNameStart = 1, kNameChar = 2, kDigit = 4, kSpace = 8 };

constexpr std::array<unsigned char, 256> byte_classes() {
  std::array<unsigned char, 256> c{};
  for (int b = 'a'; b <= 'z'; ++b) c[b] = c[b - 'a' + 'A'] = kNameStart | kNameChar;
  c['_'] = kNameStart | kNameChar;
  for (int b = '0'; b <= '9'; ++b) c[b] = kNameChar | kDigit;
  for (unsigned char b : {' ', '\t', '\r', '\n', '\f'}) c[b] = kSpace;
  return c;
}
constexpr std::array<unsigned char, 256> kClasses = byte_classes();

// The one-byte tokens; 0 for every other byte.
constexpr std::array<unsigned char, 256> single_byte_tokens() {
  std::array<unsigned char, 256> t{};
  t['='] = L::EQ, t[','] = L::COMMA, t['('] = L::LPAREN, t[')'] = L::RPAREN, t['{'] = L::LBRACE;
  t['}'] = L::RBRACE, t['['] = L::LBRACK, t[']'] = L::RBRACK, t['<'] = L::LT, t['>'] = L::GT;
  t['|'] = L::PIPE, t['+'] = L::PLUS, t['-'] = L::MINUS, t['*'] = L::STAR, t['!'] = L::BANG;
  return t;
}
constexpr std::array<unsigned char, 256> kSingleByte = single_byte_tokens();

struct Keyword {
  std::string_view lower;
  std::size_t type;
};
constexpr Keyword kKeywords[] = {
    {"use", L::USE},       {"sequence", L::SEQUENCE},       {"end", L::END},       {"dep", L::DEP},
    {"macro", L::MACRO},   {"key_posture", L::KEY_POSTURE}, {"transition", L::TRANSITION},
    {"keep", L::KEEP},     {"here", L::HERE},               {"for", L::FOR},       {"place", L::PLACE},
    {"at", L::AT},         {"orient", L::ORIENT},           {"along", L::ALONG},   {"accel", L::ACCEL},
    {"arc", L::ARC}};
constexpr std::size_t kLongestKeyword = 11;

// A match: the token's type (kSkip for a skipped one) and where it ends.
struct Match {
  std::size_t type;
  std::size_t end;
};

class Scanner {
 public:
  explicit Scanner(std::string_view text) : s_(text) {}

  Match at(std::size_t p) const {
    const unsigned char c = byte(p);
    if (kClasses[c] & kNameStart) return word(p);
    if (kClasses[c] & kDigit) return number(p);
    if (kClasses[c] & kSpace) return {kSkip, skip_while(p + 1, kSpace)};
    if (kSingleByte[c] != 0) return {kSingleByte[c], p + 1};
    switch (c) {
      case '"': return string(p);
      case '@': return sigil(p, L::SITE);
      case '#': return sigil(p, L::MACRO_CALL);
      case '$': return sigil(p, L::VAR);
      case ':': return byte(p + 1) == '=' ? Match{L::ASSIGN, p + 2} : Match{L::COLON, p + 1};
      case '/': return slash(p);
      case '.':
        if (kClasses[byte(p + 1)] & kDigit) return {L::BAD_NUMBER, dotted_tail(skip_while(p + 1, kDigit))};
        break;
      default: break;
    }
    return {L::BAD_CHAR, p + 1};
  }

 private:
  // The byte at `p`, or 0 past the end: 0 is in no class and starts no
  // token but BAD_CHAR, so no test below matches past the end.
  unsigned char byte(std::size_t p) const { return p < s_.size() ? static_cast<unsigned char>(s_[p]) : 0; }
  std::size_t skip_while(std::size_t p, unsigned char cls) const {
    while (p < s_.size() && (kClasses[static_cast<unsigned char>(s_[p])] & cls)) ++p;
    return p;
  }

  // A keyword (case-insensitive), `DIR!`, `NRM!`, `_|_` or a name.
  Match word(std::size_t p) const {
    if (s_[p] == '_' && byte(p + 1) == '|' && byte(p + 2) == '_') return {L::PERP, p + 3};
    const std::size_t end = skip_while(p + 1, kNameChar);
    if (end - p > kLongestKeyword) return {L::IDENT, end};
    std::array<char, kLongestKeyword> lower{};
    for (std::size_t i = p; i < end; ++i) lower[i - p] = (s_[i] >= 'A' && s_[i] <= 'Z') ? s_[i] - 'A' + 'a' : s_[i];
    const std::string_view name(lower.data(), end - p);
    for (const Keyword& k : kKeywords)
      if (k.lower == name) return {k.type, end};
    if (byte(end) == '!' && (name == "dir" || name == "nrm")) return {name == "dir" ? L::DIR_BANG : L::NRM_BANG, end + 1};
    return {L::IDENT, end};
  }

  // `('.' DIGITS?)*` from `p`.
  std::size_t dotted_tail(std::size_t p) const {
    while (byte(p) == '.') p = skip_while(p + 1, kDigit);
    return p;
  }

  // NUMBER, or the longest of BAD_NUMBER's alternatives when it is longer
  // (NUMBER, the earlier rule, wins a tie).
  Match number(std::size_t p) const {
    const std::size_t digits = skip_while(p, kDigit);
    std::size_t number = digits;
    if (byte(digits) == '.' && (kClasses[byte(digits + 1)] & kDigit)) number = skip_while(digits + 1, kDigit);
    std::size_t bad = number;
    if (byte(digits) == '.') bad = std::max(bad, dotted_tail(digits));
    if (kClasses[byte(number)] & kNameStart) bad = std::max(bad, skip_while(number + 1, kNameChar));
    return bad > number ? Match{L::BAD_NUMBER, bad} : Match{L::NUMBER, number};
  }

  // STRING, or UNTERMINATED_STRING when the line or the file ends first (or
  // at a backslash that escapes nothing).
  Match string(std::size_t p) const {
    std::size_t q = p + 1;
    while (q < s_.size()) {
      const char c = s_[q];
      if (c == '"') return {L::STRING, q + 1};
      if (c == '\r' || c == '\n') break;
      if (c == '\\') {
        if (q + 1 >= s_.size() || s_[q + 1] == '\r' || s_[q + 1] == '\n') break;
        ++q;
      }
      ++q;
    }
    return {L::UNTERMINATED_STRING, q};
  }

  Match sigil(std::size_t p, std::size_t type) const {
    if (!(kClasses[byte(p + 1)] & kNameStart)) return {L::BAD_CHAR, p + 1};
    return {type, skip_while(p + 2, kNameChar)};
  }

  // A line comment, a block comment (to the first `*/`), a block comment
  // still open at the end of the file, or a stray `/`.
  Match slash(std::size_t p) const {
    if (byte(p + 1) == '/') {
      std::size_t q = p + 2;
      while (q < s_.size() && s_[q] != '\r' && s_[q] != '\n') ++q;
      return {kSkip, q};
    }
    if (byte(p + 1) != '*') return {L::BAD_CHAR, p + 1};
    const std::size_t close = s_.find("*/", p + 2);
    if (close == std::string_view::npos) return {L::UNCLOSED_COMMENT, s_.size()};
    return {kSkip, close + 2};
  }

  std::string_view s_;
};

}  // namespace

std::vector<std::unique_ptr<antlr4::Token>> lex_tokens(std::string_view text, TokenList& list) {
  std::vector<std::unique_ptr<antlr4::Token>> tokens;
  tokens.reserve(text.size() / 4);
  const Scanner scanner(text);
  // Lines and columns as ANTLR counts them: from 1 and from 0, in bytes.
  std::size_t line = 1, column = 0;
  for (std::size_t p = 0; p < text.size();) {
    const Match m = scanner.at(p);
    if (m.type != kSkip) tokens.push_back(list.make(m.type, p, m.end - 1, line, column));
    for (; p < m.end; ++p) {
      if (text[p] == '\n') {
        ++line;
        column = 0;
      } else {
        ++column;
      }
    }
  }
  return tokens;
}

}  // namespace zebc::parse::detail
