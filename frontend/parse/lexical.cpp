// Lexical diagnostics and the nesting pre-scan, on the raw token list.
#include <fmt/format.h>

#include "frontend/parse/internal.h"
#include "frontend/source/utf8.h"

namespace zebc::parse::detail {
namespace {

std::string excerpt(std::string_view s, std::size_t max = 24) {
  std::string out;
  std::size_t i = 0, chars = 0;
  while (i < s.size() && chars < max) {
    std::size_t n = utf8::sequence_length(s, i);
    out.append(s.substr(i, n ? n : 1));
    i += n ? n : 1;
    ++chars;
  }
  if (i < s.size()) out += "...";
  return out;
}

void report_invalid_utf8(Reporter& r) {
  std::string_view text = r.text();
  for (std::size_t i = utf8::first_invalid(text); i < text.size(); i = utf8::first_invalid(text, i)) {
    std::size_t end = i + 1;
    while (end < text.size() && utf8::sequence_length(text, end) == 0) ++end;
    const SourceRange at = r.range(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(end));
    r.report(end - i == 1 ? diag::msg::InvalidUtf8Byte(at, static_cast<unsigned char>(text[i]))
                          : diag::msg::InvalidUtf8Bytes(at, end - i));
    i = end;
  }
}

// A run of adjacent bad characters from raw[i] (e.g. the bytes of one
// non-ASCII letter) made one diagnostic; returns the run's last index. A
// lone `@`, `#` or `$` is passed on as a nameless site, call or variable:
// fewer cascades.
std::size_t report_bad_characters(std::vector<std::unique_ptr<antlr4::Token>>& raw, std::size_t i, Reporter& r,
                                  std::vector<std::unique_ptr<antlr4::Token>>& out) {
  std::string_view text = r.text();
  std::size_t j = i;
  while (j + 1 < raw.size() && raw[j + 1]->getType() == ZebedeeLexer::BAD_CHAR &&
         raw[j + 1]->getStartIndex() == raw[j]->getStopIndex() + 1)
    ++j;
  SourceRange all = r.range(r.range(raw[i].get()).begin, static_cast<std::uint32_t>(raw[j]->getStopIndex() + 1));
  std::string_view chars = text.substr(all.begin, all.size());
  if (utf8::first_invalid(chars) != chars.size()) return j;  // already reported as invalid UTF-8
  std::string shown;
  for (unsigned char c : chars) {
    if (c < 0x20 || c == 0x7F)
      shown += fmt::format("\\x{:02X}", c);
    else
      shown += static_cast<char>(c);
  }
  auto d = diag::msg::UnexpectedCharacters(all, utf8::count_chars(chars) > 1 ? "s" : "", excerpt(shown));
  if (chars == "@" || chars == "#" || chars == "$") {
    d.note(diag::msg::SigilNeedsName(chars, chars == "@" ? "@PA(s)" : chars == "#" ? "#wrench($h, small)" : "$h"));
    auto* token = static_cast<antlr4::WritableToken*>(raw[j].get());
    token->setType(chars == "@" ? ZebedeeLexer::SITE : chars == "#" ? ZebedeeLexer::MACRO_CALL : ZebedeeLexer::VAR);
    out.push_back(std::move(raw[j]));
  } else if (chars == ";")
    d.fixit({diag::FixIt::Kind::Remove, all, "", diag::msg::NoSemicolons()});
  r.report(std::move(d));
  return j;
}

// An error token other than bad characters: reported, then repaired into
// the token it was meant to be (a number, a string) or dropped.
void report_bad_token(std::unique_ptr<antlr4::Token>& t, Reporter& r, std::optional<std::uint32_t>& unclosed_comment,
                      std::vector<std::unique_ptr<antlr4::Token>>& out) {
  const SourceRange range = r.range(t.get());
  const std::string_view tok = r.text().substr(range.begin, range.size());
  auto* token = static_cast<antlr4::WritableToken*>(t.get());
  if (t->getType() == ZebedeeLexer::BAD_NUMBER) {
    r.report(diag::msg::BadNumberText(range, excerpt(tok)));
    token->setType(ZebedeeLexer::NUMBER);
    out.push_back(std::move(t));
  } else if (t->getType() == ZebedeeLexer::UNTERMINATED_STRING) {
    auto d = diag::msg::StringUnterminated(range);
    d.note(diag::msg::StringEndsOnItsLine());
    d.fixit({diag::FixIt::Kind::Insert, r.range(range.end, range.end), "\"", diag::msg::InsertQuote()});
    r.report(std::move(d));
    token->setType(ZebedeeLexer::STRING);
    out.push_back(std::move(t));
  } else {  // UNCLOSED_COMMENT
    auto d = diag::msg::CommentUnclosed(r.range(range.begin, range.begin + 2));
    d.note(diag::msg::CommentRunsToEnd());
    unclosed_comment = range.begin;
    r.report(std::move(d));
  }
}

}  // namespace

std::mutex& antlr_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::unique_ptr<antlr4::Token>> check_tokens(std::vector<std::unique_ptr<antlr4::Token>> raw,
                                                         Reporter& r, std::optional<std::uint32_t>& unclosed_comment) {
  report_invalid_utf8(r);
  std::vector<std::unique_ptr<antlr4::Token>> out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    switch (raw[i]->getType()) {
      case ZebedeeLexer::BAD_CHAR: i = report_bad_characters(raw, i, r, out); break;
      case ZebedeeLexer::BAD_NUMBER:
      case ZebedeeLexer::UNTERMINATED_STRING:
      case ZebedeeLexer::UNCLOSED_COMMENT: report_bad_token(raw[i], r, unclosed_comment, out); break;
      default: out.push_back(std::move(raw[i]));
    }
  }
  return out;
}

bool check_depth(const std::vector<std::unique_ptr<antlr4::Token>>& tokens, std::size_t max_depth,
                 Reporter& r) {
  // Depth = open brackets + open blocks + the current run of prefix minus
  // signs: each is one level of recursion in the generated parser.
  std::size_t depth = 0, minus_run = 0;
  for (const auto& t : tokens) {
    std::size_t type = t->getType();
    switch (type) {
      case ZebedeeLexer::LPAREN:
      case ZebedeeLexer::LT:
      case ZebedeeLexer::LBRACK:
      case ZebedeeLexer::LBRACE:
      case ZebedeeLexer::SEQUENCE:
      case ZebedeeLexer::MACRO:
      case ZebedeeLexer::FOR:
        ++depth;
        break;
      case ZebedeeLexer::RPAREN:
      case ZebedeeLexer::GT:
      case ZebedeeLexer::RBRACK:
      case ZebedeeLexer::RBRACE:
      case ZebedeeLexer::END:
        if (depth > 0) --depth;
        break;
      default:
        break;
    }
    minus_run = type == ZebedeeLexer::MINUS ? minus_run + 1 : 0;
    if (depth + minus_run > max_depth) {
      r.report(diag::msg::FileNestsTooDeep(r.range(t.get()), max_depth));

      return false;
    }
  }
  return true;
}

}  // namespace zebc::parse::detail
