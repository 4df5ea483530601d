#include "tools/zebc/lsp_diagnostics.h"

#include <optional>
#include <string>

namespace zebc::lsp {
namespace {

int lsp_severity(diag::Severity s) {
  switch (s) {
    case diag::Severity::Error: return 1;
    case diag::Severity::Warning: return 2;
    case diag::Severity::Note: return 3;
  }
  return 1;
}

json related(LocationMapper& where, SourceRange r, const std::string& message) {
  return {{"location", where.location(r)}, {"message", message}};
}

json lsp_diagnostic(const diag::Diagnostic& d, LocationMapper& where) {
  json out = {{"severity", lsp_severity(d.severity)},
              {"code", std::string(diag::info(d.code).id)},
              {"source", "zebc"}};
  const bool located = d.range && d.range->valid();
  out["range"] = located ? where.range(*d.range)
                         : json{{"start", position_json({})}, {"end", position_json({})}};
  std::string message = d.message;
  json info = json::array();
  for (const diag::Note& n : d.notes) {
    if (n.range && n.range->valid()) info.push_back(related(where, *n.range, n.message));
    else message += "\n" + n.message;
  }
  for (const diag::Label& l : d.labels)
    if (l.range.valid()) info.push_back(related(where, l.range, l.message));
  out["message"] = message;
  if (!info.empty()) out["relatedInformation"] = info;
  return out;
}

json text_edit(const diag::FixIt& f, LocationMapper& where) {
  return {{"range", where.range(f.range)}, {"newText", f.kind == diag::FixIt::Kind::Remove ? "" : f.text}};
}

// A diagnostic found in another file (a macro of a USE'd file or of the
// stdlib) is shown where the document calls it: at the outermost expansion
// note inside the document ("in expansion of macro `#HS_flat` called
// here"), its own place kept as related information. Nullopt when nothing
// of it is in the document.
std::optional<diag::Diagnostic> at_call_site(const diag::Diagnostic& d, LocationMapper& where) {
  for (auto n = d.notes.rbegin(); n != d.notes.rend(); ++n) {
    if (!n->range || !n->range->valid() || !where.in_document(*n->range)) continue;
    diag::Diagnostic moved = d;
    moved.range = *n->range;
    moved.notes.insert(moved.notes.begin(), diag::Note{"the error is here, in the macro's text", d.range});
    return moved;
  }
  return std::nullopt;
}

}  // namespace

Published publishable(const std::vector<diag::Diagnostic>& diagnostics, LocationMapper& where) {
  Published out;
  for (const diag::Diagnostic& found : diagnostics) {
    const bool located = found.range && found.range->valid();
    std::optional<diag::Diagnostic> moved;
    if (located && !where.in_document(*found.range) && !(moved = at_call_site(found, where))) continue;
    const diag::Diagnostic& d = moved ? *moved : found;
    json lsp = lsp_diagnostic(d, where);
    for (const diag::FixIt& f : d.fixits)
      if (where.in_document(f.range)) out.fixes.push_back({f.message, lsp, text_edit(f, where)});
    out.diagnostics.push_back(std::move(lsp));
  }
  return out;
}

json publish_notification(const std::string& uri, std::optional<std::int64_t> version, const json& diagnostics) {
  json params = {{"uri", uri}, {"diagnostics", diagnostics}};
  if (version) params["version"] = *version;
  return notification("textDocument/publishDiagnostics", std::move(params));
}

}  // namespace zebc::lsp
