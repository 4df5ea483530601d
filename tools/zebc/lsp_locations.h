// Source ranges (a SourceManager's byte offsets) as LSP ranges and
// locations: the document's own file under the URI the editor gave it, any
// other file (a `USE`d one, the stdlib's) under the `file://` URI of the
// path it was read from. Each file's line index is built once per mapper.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "frontend/source/source_manager.h"
#include "tools/zebc/lsp_positions.h"

namespace zebc::lsp {

class LocationMapper {
 public:
  LocationMapper(const SourceManager& sources, FileId document, std::string document_uri)
      : sources_(sources), document_(document), document_uri_(std::move(document_uri)) {}

  bool in_document(SourceRange r) const { return r.valid() && r.file == document_; }
  json range(SourceRange r);
  json location(SourceRange r);  // {"uri", "range"}
  std::string uri(FileId file) const;
  const LineIndex& lines(FileId file);

 private:
  const SourceManager& sources_;
  FileId document_;
  std::string document_uri_;
  std::map<FileId, std::unique_ptr<LineIndex>> lines_;
};

// The file registered first under `path`: the document a unit lowered from
// an editor's text (CompilationUnit::lower_text registers it before the
// files it loads).
std::optional<FileId> file_named(const SourceManager& sources, const std::string& path);

}  // namespace zebc::lsp
