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

  std::string text, marks;
  std::uint32_t column = 0;  // display column within the echoed text
  bool started = false;
  if (from > 0) {
    text += "...";
    marks += "   ";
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
    for (std::uint32_t k = 0; k < width; ++k) marks += (k == 0 ? m : (m == '^' ? tilde : m));
  };
  for (std::uint32_t i = from; i < to;) {
    unsigned char c = static_cast<unsigned char>(line[i]);
    std::size_t n = utf8::sequence_length(line, i);
    if (c == '\t') {
      std::uint32_t w = kTabStop - column % kTabStop;
      text.append(w, ' ');
      mark(i, w);
      column += w;
      i += 1;
      continue;
    }
    if (n == 0 || c < 0x20 || c == 0x7F) {
      text += "\xEF\xBF\xBD";  // U+FFFD for invalid bytes and control characters
      n = n ? n : 1;
    } else {
      text.append(line.substr(i, n));
    }
    mark(i, 1);
    column += 1;
    i += static_cast<std::uint32_t>(n);
  }
  if (to < len) text += "...";
  if (!started) marks += '^';  // the range starts at the end of the line
  while (!marks.empty() && marks.back() == ' ') marks.pop_back();

  std::string number = std::to_string(lc.line);
  std::string gutter(number.size(), ' ');
  out += fmt::format(" {} | {}\n", number, text);
  out += fmt::format(" {} | {}\n", gutter, marks);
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
