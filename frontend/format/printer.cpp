#include "frontend/format/printer.h"

#include <algorithm>

#include <fmt/format.h>

namespace zebc::format {
namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool same_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return lower(x) == lower(y); });
}

std::string_view trim_right(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\f')) s.remove_suffix(1);
  return s;
}

}  // namespace

Printer::Printer(std::string_view source) : src_(source), comments_(scan_comments(source)) {}

void Printer::token(std::string_view text, Space space) {
  std::uint32_t pos = next_token_offset(src_, comments_, cursor_);
  if (!same_ignoring_case(src_.substr(pos, text.size()), text))
    throw LayoutMismatch(fmt::format("expected `{}` at byte {}, found `{}`", text, pos, src_.substr(pos, text.size())));
  emit(text, pos, pos + static_cast<std::uint32_t>(text.size()), space);
}

void Printer::source_token(std::uint32_t begin, std::uint32_t end, Space space) {
  std::uint32_t pos = next_token_offset(src_, comments_, cursor_);
  if (pos != begin || end < begin || end > src_.size())
    throw LayoutMismatch(fmt::format("expected a token at byte {}, the next one is at byte {}", begin, pos));
  emit(src_.substr(begin, end - begin), begin, end, space);
}

void Printer::emit(std::string_view text, std::uint32_t begin, std::uint32_t end, Space space) {
  flush_comments(begin);
  if (break_ != Break::None) {
    start_line(break_, begin);
  } else if ((space == Space::One || after_comment_) && line_has_content()) {
    out_ += ' ';
  }
  out_ += text;
  cursor_ = end;
  after_comment_ = false;
  resume_ = Break::None;
}

void Printer::flush_comments(std::uint32_t before) {
  while (next_comment_ < comments_.size() && comments_[next_comment_].begin < before) {
    const Comment& c = comments_[next_comment_++];
    std::string_view text = src_.substr(c.begin, c.end - c.begin);
    if (c.is_line) text = trim_right(text);
    // Where the source continues after this comment: is it on the same line?
    std::uint32_t next = next_token_offset(src_, comments_, c.end);
    if (next_comment_ < comments_.size()) next = std::min(next, comments_[next_comment_].begin);
    bool followed_on_line = next < src_.size() && !has_line_break(src_, c.end, next);

    bool trailing = line_has_content() && !line_closed_ && !has_line_break(src_, cursor_, c.begin);
    if (trailing) {
      out_ += ' ';
      trailing_.push_back(out_.size());
      out_ += text;
      if (c.is_line) {
        line_closed_ = true;
        if (break_ == Break::None) break_ = resume_ != Break::None ? resume_ : Break::Continuation;
      } else {
        after_comment_ = true;
        if (resume_ != Break::None && !followed_on_line) break_ = resume_;
      }
    } else {
      Break kind = break_ == Break::None ? Break::Continuation : break_;
      start_line(kind, c.begin);
      out_ += text;
      if (c.is_line) {
        line_closed_ = true;
        break_ = kind;
      } else if (followed_on_line) {
        // `/* note */ Place ...`: what follows stays on the comment's line.
        after_comment_ = true;
        resume_ = kind;
      } else {
        break_ = kind;
      }
    }
    cursor_ = c.end;
  }
}

void Printer::start_line(Break kind, std::uint32_t unit_begin) {
  if (!out_.empty()) {
    if (line_has_content()) out_ += '\n';
    bool blank = kind == Break::Statement &&
                 (blank_requested_ || (!blank_suppressed_ && has_blank_line(src_, cursor_, unit_begin)));
    if (blank) out_ += '\n';
  }
  if (kind == Break::Statement) blank_requested_ = false;
  blank_suppressed_ = false;
  out_.append(static_cast<std::size_t>(2 * indent_ + (kind == Break::Continuation ? 4 : 0)), ' ');
  break_ = Break::None;
  line_closed_ = false;
  after_comment_ = false;
}

void Printer::end_line() { break_ = Break::Statement; resume_ = Break::None; }

void Printer::blank_line() { blank_requested_ = true; }

void Printer::open_block() {
  ++indent_;
  blank_suppressed_ = true;
}

void Printer::close_block() {
  flush_comments(next_token_offset(src_, comments_, cursor_));
  if (indent_ > 0) --indent_;
  blank_suppressed_ = true;
}

void Printer::leave_block() {
  if (indent_ > 0) --indent_;
}

void Printer::align_trailing_comments() {
  // The trailing comments that end their line and fit on it.
  struct Line {
    std::size_t start, comment;
  };
  auto width = [](std::string_view s) {  // in code points
    std::size_t n = 0;
    for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return n;
  };
  std::vector<Line> lines;
  for (std::size_t pos : trailing_) {
    std::size_t end = out_.find('\n', pos);
    std::string_view comment(out_.data() + pos, (end == std::string::npos ? out_.size() : end) - pos);
    // `comment` runs to the end of its line: a `//` comment, or a block
    // comment that closes there and nowhere before (one line, nothing after).
    bool ends_line = comment.starts_with("//") || (comment.ends_with("*/") && comment.find("*/") + 2 == comment.size());
    if (!ends_line) continue;
    std::size_t start = out_.rfind('\n', pos);
    lines.push_back({start == std::string::npos ? 0 : start + 1, pos});
  }
  if (lines.empty()) return;
  std::string aligned;
  aligned.reserve(out_.size() + 64);
  std::size_t copied = 0;
  for (std::size_t i = 0; i < lines.size();) {
    // A run: each line starts where the previous one ended.
    std::size_t j = i + 1;
    while (j < lines.size() && out_.find('\n', lines[j - 1].comment) + 1 == lines[j].start) ++j;
    std::size_t column = 0;
    for (std::size_t k = i; k < j; ++k)
      column = std::max(column, width(std::string_view(out_).substr(lines[k].start, lines[k].comment - 1 - lines[k].start)));
    for (std::size_t k = i; k < j; ++k) {
      std::size_t code_end = lines[k].comment - 1;  // the one space before the comment
      aligned.append(out_, copied, code_end - copied);
      std::size_t w = width(std::string_view(out_).substr(lines[k].start, code_end - lines[k].start));
      aligned.append(column - w + 1, ' ');
      copied = lines[k].comment;
    }
    i = j;
  }
  aligned.append(out_, copied, std::string::npos);
  out_ = std::move(aligned);
}

std::string Printer::finish() {
  flush_comments(static_cast<std::uint32_t>(src_.size()) + 1);
  std::uint32_t rest = next_token_offset(src_, comments_, cursor_);
  if (rest < src_.size())
    throw LayoutMismatch(fmt::format("the layout stopped at byte {}, before the end of the text", rest));
  if (line_has_content()) out_ += '\n';
  align_trailing_comments();
  return std::move(out_);
}

}  // namespace zebc::format
