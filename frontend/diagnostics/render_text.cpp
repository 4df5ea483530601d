// The human text renderer: location line, echoed source line, underline.
#include <algorithm>
#include <ostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "frontend/diagnostics/render.h"
#include "frontend/source/source_manager.h"
#include "frontend/source/utf8.h"

namespace zebc::diag {
namespace {

constexpr std::uint32_t kTabStop = 8;
// Bytes of context kept either side of the range on very long lines.
constexpr std::uint32_t kContextBytes = 120;

std::string location(const SourceManager& sm, SourceRange r) {
  LineColumn lc = sm.line_column(r.file, r.begin);
  return fmt::format("{}:{}:{}", sm.display_name(r.file), lc.line, lc.column);
}

// The part of a line an echo shows and its underline: bytes [from, to) of
// `line`, the range [b, e) marked `^~~~`.
struct Echo {
  std::string text, marks;
};

Echo echo_line(std::string_view line, std::uint32_t from, std::uint32_t to, std::uint32_t b, std::uint32_t e,
               char tilde) {
  Echo out;
  std::uint32_t column = 0;  // display column within the echoed text
  bool started = false;
  if (from > 0) {
    out.text += "...";
    out.marks += "   ";
    column = 3;
  }
  auto mark = [&](std::uint32_t i, std::uint32_t width) {
    char m = ' ';
    if (i == b && !started) {
      m = '^';
      started = true;
    } else if (started && i < e) {
      m = tilde;
    }
    for (std::uint32_t k = 0; k < width; ++k) out.marks += (k == 0 ? m : (m == '^' ? tilde : m));
  };
  for (std::uint32_t i = from; i < to;) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    std::size_t n = utf8::sequence_length(line, i);
    const std::uint32_t width = c == '\t' ? kTabStop - column % kTabStop : 1;
    if (c == '\t') out.text.append(width, ' ');
    else if (n == 0 || c < 0x20 || c == 0x7F) out.text += "\xEF\xBF\xBD";  // U+FFFD: invalid bytes, control characters
    else out.text.append(line.substr(i, n));
    mark(i, width);
    column += width;
    i += c == '\t' || n == 0 ? 1 : static_cast<std::uint32_t>(n);
  }
  if (to < static_cast<std::uint32_t>(line.size())) out.text += "...";
  if (!started) out.marks += '^';  // the range starts at the end of the line
  while (!out.marks.empty() && out.marks.back() == ' ') out.marks.pop_back();
  return out;
}

// Echoes the line holding `r.begin` and underlines `r` (to the end of that
// line if the range spans lines).
void snippet(std::string& out, const SourceManager& sm, SourceRange r, char tilde) {
  LineColumn lc = sm.line_column(r.file, r.begin);
  std::string_view line = sm.line_text(r.file, lc.line);
  std::uint32_t start = sm.line_start(r.file, lc.line);
  auto len = static_cast<std::uint32_t>(line.size());
  std::uint32_t b = std::min(r.begin - start, len);
  std::uint32_t e = r.end >= r.begin ? std::min(r.end - start, len) : b;
  if (r.end < start) e = b;

  // Window of the line to show, snapped to character starts.
  std::uint32_t from = b > kContextBytes ? b - kContextBytes : 0;
  std::uint32_t to = std::min(len, std::max(e, b + 1) + kContextBytes);
  auto is_continuation = [&](std::uint32_t i) {
    return i < len && (static_cast<unsigned char>(line[i]) & 0xC0) == 0x80;
  };
  while (from > 0 && is_continuation(from)) --from;
  while (to < len && is_continuation(to)) ++to;

  const Echo echo = echo_line(line, from, to, b, e, tilde);
  std::string number = std::to_string(lc.line);
  std::string gutter(number.size(), ' ');
  out += fmt::format(" {} | {}\n", number, echo.text);
  out += fmt::format(" {} | {}\n", gutter, echo.marks);
}

std::string fixit_message(const FixIt& f) {
  if (!f.message.empty()) return f.message;
  switch (f.kind) {
    case FixIt::Kind::Insert: return fmt::format("insert `{}`", f.text);
    case FixIt::Kind::Remove: return "remove this";
    case FixIt::Kind::Replace: return fmt::format("replace with `{}`", f.text);
  }
  return "";
}

}  // namespace

std::string render_text(const Diagnostic& d, const SourceManager& sm) {
  std::string out;
  const auto& ci = info(d.code);
  if (d.range && d.range->valid()) {
    out += fmt::format("{}: {}[{}]: {}\n", location(sm, *d.range), severity_name(d.severity), ci.id,
                       d.message);
    snippet(out, sm, *d.range, '~');
  } else {
    out += fmt::format("zebc: {}[{}]: {}\n", severity_name(d.severity), ci.id, d.message);
  }
  for (const auto& l : d.labels) {
    if (!l.range.valid()) continue;
    out += fmt::format("{}: note: {}\n", location(sm, l.range), l.message);
    snippet(out, sm, l.range, '-');
  }
  for (const auto& n : d.notes) {
    if (n.range && n.range->valid()) {
      out += fmt::format("{}: note: {}\n", location(sm, *n.range), n.message);
      snippet(out, sm, *n.range, '-');
    } else {
      out += fmt::format("note: {}\n", n.message);
    }
  }
  for (const auto& f : d.fixits) {
    if (f.range.valid())
      out += fmt::format("{}: help: {}\n", location(sm, f.range), fixit_message(f));
    else
      out += fmt::format("help: {}\n", fixit_message(f));
  }
  return out;
}

void TextRenderer::handle(const Diagnostic& d, const SourceManager& sources) {
  out_ << render_text(d, sources);
  out_.flush();
}

}  // namespace zebc::diag
