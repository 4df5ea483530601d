// textDocument/codeAction: the quick fixes of the diagnostics published
// for the document's current text (their fix-its: "insert `at`", "replace
// with `@PA`"), for the diagnostics whose range meets the requested one.
// Each is a CodeAction of kind "quickfix" with the diagnostic it fixes and
// a WorkspaceEdit of the document.
#pragma once

#include "tools/zebc/lsp_documents.h"

namespace zebc::lsp {

json code_actions(const Document& doc, const json& params);

}  // namespace zebc::lsp
