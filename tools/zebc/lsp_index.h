// What the navigation requests read about a document: the parsed files of
// its program (the stdlib prelude, the files it USEs, the document itself,
// as semantic analysis loads them: frontend/load), the macros they define,
// the names of the document and their scopes. Built from the document's
// text when a request needs it and kept until the text changes; it owns
// its sources, and the syntax errors found while loading are dropped (the
// diagnostics already report them).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "frontend/diagnostics/engine.h"
#include "frontend/load/loader.h"
#include "tools/zebc/lsp_documents.h"
#include "tools/zebc/lsp_locations.h"
#include "tools/zebc/lsp_occurrences.h"

namespace zebc::lsp {

struct MacroDefinition {
  const ast::File* file = nullptr;
  const ast::Macro* macro = nullptr;
};

class SyntaxIndex {
 public:
  SyntaxIndex(const std::string& stdlib_dir, const Document& doc);
  SyntaxIndex(const SyntaxIndex&) = delete;
  SyntaxIndex& operator=(const SyntaxIndex&) = delete;

  // The document's tree (empty when the stdlib could not be read).
  const ast::File& main() const { return program_ ? program_->main().ast : empty_; }
  const std::vector<load::LoadedFile>& files() const;
  const Occurrences& occurrences() const { return *occurrences_; }
  const LineIndex& lines() { return where_->lines(document_); }
  LocationMapper& where() { return *where_; }
  FileId document() const { return document_; }
  const std::string& stdlib_dir() const { return stdlib_dir_; }
  const std::string& path() const { return path_; }

  // The macro of that name: the first definition loaded, as sema keeps it.
  const MacroDefinition* macro(const std::string& name) const;
  const std::map<std::string, MacroDefinition>& macros() const { return macros_; }
  std::string_view text(SourceRange r) const;
  // `#name($a, $b)`.
  std::string signature(const ast::Macro& m) const;
  // The comment just above a definition (`//` lines or a `/* */` block,
  // nothing between it and the definition but blanks), without its markers.
  std::string comment_above(SourceRange definition) const;
  // How a file is named to a reader: `<stdlib>/fingers.zbd`, or its path.
  const std::string& display_name(FileId file) const { return sources_.display_name(file); }

 private:
  std::string stdlib_dir_, path_;
  SourceManager sources_;
  diag::DiagnosticEngine diags_{sources_};
  FileId document_;
  std::optional<load::Program> program_;
  ast::File empty_;
  std::unique_ptr<Occurrences> occurrences_;
  std::unique_ptr<LocationMapper> where_;
  std::map<std::string, MacroDefinition> macros_;
};

}  // namespace zebc::lsp
