#include "backend/emit/source_text.h"

#include <fmt/format.h>

#include "frontend/source/stdlib_name.h"

namespace zebc::emit {
namespace {

std::string file_name(const SourceManager& sources, FileId f, const std::string& stdlib_dir) {
  const std::string& name = sources.name(f);
  std::string in_stdlib = stdlib_name(name, stdlib_dir);
  return in_stdlib.empty() ? name : in_stdlib;
}

bool known(const SourceManager& sources, const SourceRange& range) {
  return sources.files().contains(range.file);
}

}  // namespace

std::string range_text(const SourceManager& sources, const SourceRange& range, const std::string& stdlib_dir) {
  if (!known(sources, range)) return {};
  const LineColumn b = sources.line_column(range.file, range.begin);
  const LineColumn e = sources.line_column(range.file, range.end);
  return fmt::format("{}:{}:{}-{}:{}", file_name(sources, range.file, stdlib_dir), b.line, b.column, e.line, e.column);
}

std::string covered_text(const SourceManager& sources, const SourceRange& range) {
  if (!known(sources, range)) return {};
  const std::string_view all = sources.contents(range.file);
  if (range.begin >= all.size() || range.end < range.begin) return {};
  return std::string(all.substr(range.begin, range.end - range.begin));
}

}  // namespace zebc::emit
