// textDocument/formatting: the document in the canonical layout of
// `zebc fmt` (docs/fmt.md), by the same engine (format::format_text, the
// same bytes). The answer is one edit replacing only what changes (the
// text between the longest common prefix and suffix, cut at character
// boundaries), [] when the text is already canonical, and null when it has
// syntax errors (nothing is formatted; the diagnostics say why). A failed
// self-check of the formatter is an InternalError naming it.
#pragma once

#include "tools/zebc/lsp_documents.h"

namespace zebc::lsp {

json format_document(const Document& doc);

// The one edit that turns `before` into `after` (tests and formatting).
json minimal_edit(std::string_view before, std::string_view after);

}  // namespace zebc::lsp
