#include "tools/zebc/lsp_code_actions.h"

#include <tuple>

#include "tools/zebc/lsp_positions.h"

namespace zebc::lsp {
namespace {

std::tuple<std::uint32_t, std::uint32_t> key(const json& position) {
  const auto p = position_from_json(position);
  return p ? std::tuple{p->line, p->character} : std::tuple{0u, 0u};
}

// Whether two LSP ranges meet (touching counts: a cursor at a range's end).
bool meet(const json& a, const json& b) {
  return !(key(a.at("end")) < key(b.at("start")) || key(b.at("end")) < key(a.at("start")));
}

bool quick_fixes_wanted(const json& context) {
  if (!context.is_object() || !context.contains("only") || !context["only"].is_array()) return true;
  for (const json& kind : context["only"])
    if (kind == "quickfix" || kind == "") return true;
  return false;
}

}  // namespace

json code_actions(const Document& doc, const json& params) {
  json out = json::array();
  const json& range = params.at("range");
  if (!quick_fixes_wanted(params.value("context", json::object()))) return out;
  for (const QuickFix& fix : doc.fixes) {
    if (!meet(fix.diagnostic.at("range"), range)) continue;
    out.push_back({{"title", fix.title},
                   {"kind", "quickfix"},
                   {"diagnostics", json::array({fix.diagnostic})},
                   {"edit", {{"changes", {{doc.uri, json::array({fix.edit})}}}}}});
  }
  return out;
}

}  // namespace zebc::lsp
