// textDocument/inlayHint: once the background solver has solved the
// document's current text, each key posture's IK score and comfort at the
// end of its `KEY_POSTURE(...) {` line (lsp_solving.h). Nothing for a text
// not solved yet (or changed since: the figures would be of another text).
#pragma once

#include "tools/zebc/lsp_documents.h"

namespace zebc::lsp {

json inlay_hints(const Document& doc, const json& range);

}  // namespace zebc::lsp
