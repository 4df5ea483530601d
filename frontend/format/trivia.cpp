#include "frontend/format/trivia.h"

#include <algorithm>

namespace zebc::format {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'; }

}  // namespace

std::vector<Comment> scan_comments(std::string_view text) {
  std::vector<Comment> out;
  const auto n = static_cast<std::uint32_t>(text.size());
  std::uint32_t i = 0;
  while (i < n) {
    char c = text[i];
    if (c == '"') {
      // A string: `\` escapes any character but a line break; the string
      // (terminated or not) ends at its line's end at the latest.
      ++i;
      while (i < n && text[i] != '"' && text[i] != '\n' && text[i] != '\r') i += (text[i] == '\\' && i + 1 < n && text[i + 1] != '\n' && text[i + 1] != '\r') ? 2 : 1;
      if (i < n && text[i] == '"') ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      std::uint32_t b = i;
      while (i < n && text[i] != '\n' && text[i] != '\r') ++i;
      out.push_back({b, i, true});
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      std::uint32_t b = i;
      auto close = text.find("*/", i + 2);
      if (close == std::string_view::npos) break;  // unclosed: a lexical error, nothing to format
      i = static_cast<std::uint32_t>(close + 2);
      out.push_back({b, i, false});
    } else {
      ++i;
    }
  }
  return out;
}

std::uint32_t next_token_offset(std::string_view text, const std::vector<Comment>& comments, std::uint32_t pos) {
  const auto n = static_cast<std::uint32_t>(text.size());
  // The first comment that ends after pos.
  auto it = std::lower_bound(comments.begin(), comments.end(), pos,
                             [](const Comment& c, std::uint32_t p) { return c.end <= p; });
  while (pos < n) {
    if (is_space(text[pos])) {
      ++pos;
    } else if (it != comments.end() && it->begin <= pos && pos < it->end) {
      pos = it->end;
      ++it;
    } else if (it != comments.end() && it->begin < pos) {
      ++it;
    } else {
      break;
    }
  }
  return std::min(pos, n);
}

bool has_line_break(std::string_view text, std::uint32_t begin, std::uint32_t end) {
  end = std::min<std::uint32_t>(end, static_cast<std::uint32_t>(text.size()));
  for (std::uint32_t i = begin; i < end; ++i)
    if (text[i] == '\n' || text[i] == '\r') return true;
  return false;
}

bool has_blank_line(std::string_view text, std::uint32_t begin, std::uint32_t end) {
  end = std::min<std::uint32_t>(end, static_cast<std::uint32_t>(text.size()));
  int breaks = 0;
  for (std::uint32_t i = begin; i < end; ++i) {
    char c = text[i];
    if (c == '\n') {
      if (++breaks == 2) return true;
    } else if (c == '\r') {
      if (i + 1 < end && text[i + 1] == '\n') ++i;
      if (++breaks == 2) return true;
    } else if (c != ' ' && c != '\t' && c != '\f') {
      breaks = 0;
    }
  }
  return false;
}

}  // namespace zebc::format
