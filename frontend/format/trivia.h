// The trivia of a Zebedee source: whitespace and comments, which the parser
// skips and the formatter must keep. Scanned from the text with the lexer's
// own rules (grammar/Zebedee.g4): `//` to the end of the line, `/* ... */`
// (not nested), and neither inside a string literal.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace zebc::format {

struct Comment {
  std::uint32_t begin = 0, end = 0;  // half-open byte offsets; `//` comments exclude the newline
  bool is_line = false;              // `//` rather than `/* */`
};

// Every comment of `text`, in source order. Meant for text that lexed
// without error (an unterminated string or comment ends the scan).
std::vector<Comment> scan_comments(std::string_view text);

// The first offset at or after `pos` that is neither whitespace nor inside
// one of `comments` (sorted): where the next token starts, or text.size().
std::uint32_t next_token_offset(std::string_view text, const std::vector<Comment>& comments, std::uint32_t pos);

// True if text[begin, end) holds a line break / an empty line (two line
// breaks with only blanks between them).
bool has_line_break(std::string_view text, std::uint32_t begin, std::uint32_t end);
bool has_blank_line(std::string_view text, std::uint32_t begin, std::uint32_t end);

}  // namespace zebc::format
