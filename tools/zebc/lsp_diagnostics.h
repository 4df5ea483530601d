// The compiler's diagnostics as textDocument/publishDiagnostics gives them
// to an editor: severity (error 1, warning 2, note 3 "information"), the
// catalogue code ("Z0201"), source "zebc", the message (with the notes
// that have no location appended, one a line), the range, and the notes
// and labels that have one as relatedInformation, wherever they point (a
// `USE`d file, the stdlib). Only the document's own diagnostics are
// published, plus those without a location (an unreadable stdlib): one
// whose range lies in another file belongs to that file. Each fix-it in the
// document becomes a quick fix (lsp_code_actions.h).
#pragma once

#include <optional>
#include <vector>

#include "frontend/diagnostics/diagnostic.h"
#include "tools/zebc/lsp_documents.h"
#include "tools/zebc/lsp_locations.h"

namespace zebc::lsp {

struct Published {
  json diagnostics = json::array();
  std::vector<QuickFix> fixes;
};

Published publishable(const std::vector<diag::Diagnostic>& diagnostics, LocationMapper& where);

// The publishDiagnostics notification; without a version when the
// document is closed.
json publish_notification(const std::string& uri, std::optional<std::int64_t> version, const json& diagnostics);

}  // namespace zebc::lsp
