#include "tools/zebc/lsp_locations.h"

#include "tools/zebc/lsp_uri.h"

namespace zebc::lsp {

const LineIndex& LocationMapper::lines(FileId file) {
  auto& slot = lines_[file];
  if (!slot) slot = std::make_unique<LineIndex>(sources_.contents(file));
  return *slot;
}

json LocationMapper::range(SourceRange r) { return range_json(lines(r.file), r.begin, r.end); }

std::string LocationMapper::uri(FileId file) const {
  return file == document_ ? document_uri_ : uri_from_path(sources_.name(file));
}

json LocationMapper::location(SourceRange r) { return {{"uri", uri(r.file)}, {"range", range(r)}}; }

std::optional<FileId> file_named(const SourceManager& sources, const std::string& path) {
  for (FileId f : sources.files())
    if (sources.name(f) == path) return f;
  return std::nullopt;
}

}  // namespace zebc::lsp
