// LSP positions: a 0-based line and a 0-based character offset counted in
// UTF-16 code units, the protocol's default encoding (the SourceManager's
// columns count code points, so they cannot be used as they are). A
// character outside the BMP (4 UTF-8 bytes) is two units; an invalid byte,
// which an editor shows as one U+FFFD, is one. Lines end at `\n`, `\r\n`
// or a lone `\r`, as the protocol says.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "tools/zebc/lsp_protocol.h"

namespace zebc::lsp {

struct Position {
  std::uint32_t line = 0;
  std::uint32_t character = 0;
  friend bool operator==(const Position&, const Position&) = default;
};

// The line starts of one text, which must outlive the index.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);

  // Offsets past the end clamp to the end; an offset inside a character
  // (or inside `\r\n`) counts from that character's start.
  Position position(std::uint32_t offset) const;
  // A character past the end of its line is the line's end, a line past
  // the last is the end of the text; a position between the two units of
  // a surrogate pair is the start of its character.
  std::uint32_t offset(Position p) const;
  std::uint32_t line_count() const { return static_cast<std::uint32_t>(starts_.size()); }
  // Where line `line` (0-based) ends, before its line break.
  std::uint32_t line_end(std::uint32_t line) const;
  std::string_view text() const { return text_; }

 private:
  std::string_view text_;
  std::vector<std::uint32_t> starts_;
};

// How many UTF-16 units the UTF-8 sequence at text[i] is, and its length.
struct Utf16Step {
  std::uint32_t bytes = 1;
  std::uint32_t units = 1;
};
Utf16Step utf16_step(std::string_view text, std::size_t i);

json position_json(Position p);
json range_json(const LineIndex& index, std::uint32_t begin, std::uint32_t end);
// `{"line": L, "character": C}` with non-negative integers; nullopt otherwise.
std::optional<Position> position_from_json(const json& j);

}  // namespace zebc::lsp
