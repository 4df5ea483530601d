// `zebc fmt`'s engine: a Zebedee file in its canonical layout (docs/fmt.md),
// comments kept in place.
//
// format_file never returns a text it has not checked: the result is parsed
// again and must give the same AST (ranges aside) and the same comments in
// the same order, and formatting it again must change nothing. A failed check
// is a formatter bug, reported as Status::Internal with the reason; the
// caller then leaves the file as it is.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "frontend/ast/ast.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"

namespace zebc::format {

struct Result {
  enum class Status {
    Ok,            // `text` is the formatted file
    SyntaxErrors,  // the file has syntax errors, reported to the engine; not formatted
    Internal,      // a formatter bug caught by the checks; `error` says which
  };
  Status status = Status::Ok;
  std::string text;
  std::string error;
};

// Parses `file` (registered with `sources`; syntax diagnostics go to
// `diags`) and formats it.
Result format_file(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags);

// The same on text in memory (tests, editors); syntax diagnostics are dropped.
Result format_text(std::string_view name, std::string_view text);

// The AST dump (ast/dump.h) with every source range null: two texts with
// the same shape parse to the same tree.
std::string ast_shape(const ast::File& file, const SourceManager& sources);

// The comments of `text` in order, as the formatter writes them (`//`
// comments without trailing blanks).
std::vector<std::string> comment_texts(std::string_view text);

}  // namespace zebc::format
