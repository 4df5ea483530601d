#include "tools/zebc/lsp_positions.h"

#include <algorithm>
#include <limits>

#include "frontend/source/utf8.h"

namespace zebc::lsp {

LineIndex::LineIndex(std::string_view text) : text_(text) {
  starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    if (text[i] == '\n' || text[i] == '\r') starts_.push_back(static_cast<std::uint32_t>(i + 1));
  }
}

std::uint32_t LineIndex::line_end(std::uint32_t line) const {
  if (line + 1 >= starts_.size()) return static_cast<std::uint32_t>(text_.size());
  std::uint32_t end = starts_[line + 1] - 1;  // the `\n` or lone `\r`
  if (end > starts_[line] && text_[end] == '\n' && text_[end - 1] == '\r') --end;
  return end;
}

Utf16Step utf16_step(std::string_view text, std::size_t i) {
  const std::size_t n = utf8::sequence_length(text, i);
  if (n == 0) return {1, 1};  // an invalid byte: one U+FFFD
  return {static_cast<std::uint32_t>(n), n == 4 ? 2u : 1u};
}

Position LineIndex::position(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  const auto line = static_cast<std::uint32_t>(it - starts_.begin() - 1);
  const std::uint32_t stop = std::min(offset, line_end(line));
  std::uint32_t units = 0;
  for (std::uint32_t i = starts_[line]; i < stop;) {
    const Utf16Step step = utf16_step(text_, i);
    if (i + step.bytes > stop) break;  // `offset` is inside this character
    i += step.bytes;
    units += step.units;
  }
  return {line, units};
}

std::uint32_t LineIndex::offset(Position p) const {
  if (p.line >= starts_.size()) return static_cast<std::uint32_t>(text_.size());
  const std::uint32_t end = line_end(p.line);
  std::uint32_t i = starts_[p.line], units = 0;
  while (i < end) {
    const Utf16Step step = utf16_step(text_, i);
    if (units + step.units > p.character) break;
    i += step.bytes;
    units += step.units;
  }
  return i;
}

json position_json(Position p) { return {{"line", p.line}, {"character", p.character}}; }

json range_json(const LineIndex& index, std::uint32_t begin, std::uint32_t end) {
  return {{"start", position_json(index.position(begin))}, {"end", position_json(index.position(end))}};
}

std::optional<Position> position_from_json(const json& j) {
  if (!j.is_object()) return std::nullopt;
  const auto line = j.find("line"), character = j.find("character");
  if (line == j.end() || character == j.end()) return std::nullopt;
  if (!line->is_number_unsigned() || !character->is_number_unsigned()) return std::nullopt;
  const auto max = std::numeric_limits<std::uint32_t>::max();
  return Position{static_cast<std::uint32_t>(std::min<std::uint64_t>(line->get<std::uint64_t>(), max)),
                  static_cast<std::uint32_t>(std::min<std::uint64_t>(character->get<std::uint64_t>(), max))};
}

}  // namespace zebc::lsp
