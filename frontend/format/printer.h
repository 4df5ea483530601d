// The formatter's output side: lines, indentation, blank lines and comments.
//
// The layout walker (layout.cpp) calls it once per token, in source order,
// with the token's canonical spelling. The printer finds that token in the
// source (the next offset that is not whitespace or a comment), checks that
// the source has that token there, and emits every comment that lies before
// it first, so comments stay in place whatever the layout does:
//   - a comment on the same source line as the previous token stays on that
//     output line ("trailing"), one space after it; the trailing comments
//     that end consecutive lines are aligned one space after the longest;
//   - any other comment gets a line of its own at the indentation of what
//     follows it (a block comment followed on its source line by a token
//     keeps that token on its line).
// A `//` comment in the middle of a statement ends the line: the statement
// continues on a continuation line (indented two levels further).
// Blank lines: at most one, kept where the source had one between two
// statements (or comments), never right after a block opens or right before
// it closes, and forced where the layout asks (between items, before a key
// posture or transition).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/format/trivia.h"

namespace zebc::format {

// The source does not hold the token the layout expected: a formatter bug
// (or a tree that does not come from this text); nothing is written.
struct LayoutMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Space { None, One };

class Printer {
 public:
  explicit Printer(std::string_view source);

  // A fixed token (keyword or punctuation) spelled `text` canonically; the
  // source must hold it there, in any letter case.
  void token(std::string_view text, Space space);
  // A token whose spelling is kept as written (a name, number or string):
  // the source bytes [begin, end).
  void source_token(std::uint32_t begin, std::uint32_t end, Space space);

  // The current statement (or header line) is complete.
  void end_line();
  // The next line (after any comment) is preceded by a blank line.
  void blank_line();
  // One level deeper; no blank line before the next line.
  void open_block();
  // Emits the comments before the next token at the block's indentation,
  // then one level out; no blank line before the closing token.
  void close_block();
  // One level out, leaving the comments before the next token to the outer
  // level (a comment before `HERE:` belongs with the label).
  void leave_block();

  // Emits the comments left at the end of the file, checks that no token
  // was skipped, and returns the text (ending with one newline unless empty).
  std::string finish();

 private:
  enum class Break { None, Statement, Continuation };
  void emit(std::string_view text, std::uint32_t begin, std::uint32_t end, Space space);
  void flush_comments(std::uint32_t before);
  void start_line(Break kind, std::uint32_t unit_begin);
  // Aligns the trailing comments of consecutive lines in one column.
  void align_trailing_comments();
  bool line_has_content() const { return !out_.empty() && out_.back() != '\n'; }

  std::string_view src_;
  std::vector<Comment> comments_;
  std::size_t next_comment_ = 0;
  std::string out_;
  std::uint32_t cursor_ = 0;  // end of the last token or comment emitted
  int indent_ = 0;
  Break break_ = Break::Statement;  // how the next unit starts
  Break resume_ = Break::None;      // how a line led by a block comment resumes after it
  bool after_comment_ = false;      // the line ends with an inline block comment
  bool line_closed_ = false;        // the line ends with a `//` comment
  std::vector<std::size_t> trailing_;  // where each trailing comment starts in out_
  bool blank_requested_ = false;
  bool blank_suppressed_ = true;  // nothing before the first line
};

}  // namespace zebc::format
