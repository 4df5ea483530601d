// One analysis of a document's text, as publishDiagnostics reports it on
// every change: lowering and the IR checks (no solving), in a
// CompilationUnit of its own that is gone when the function returns, so
// that memory stays flat however many edits come. USE paths are resolved
// beside the document's path; the toolchain is only read.
#pragma once

#include <map>
#include <string>

#include "backend/pipeline/toolchain.h"
#include "tools/zebc/lsp_diagnostics.h"
#include "tools/zebc/lsp_documents.h"

namespace zebc::lsp {

struct Analysis {
  Published published;
  std::map<std::string, std::string> dep_types;  // `sign/dep` -> its type ("point", "length", ...)
};

Analysis analyze(const pipeline::Toolchain& toolchain, const Document& doc);

}  // namespace zebc::lsp
