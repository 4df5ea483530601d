#include "tools/zebc/lsp_inlay_hints.h"

#include "tools/zebc/lsp_hover.h"
#include "tools/zebc/lsp_positions.h"

namespace zebc::lsp {

json inlay_hints(const Document& doc, const json& range) {
  json out = json::array();
  const auto first = position_from_json(range.at("start")), last = position_from_json(range.at("end"));
  if (!first || !last) throw RequestError{error_code::kInvalidParams, "`range` must hold two positions"};
  const LineIndex lines(doc.text);
  for (const SolvedKeyPosture& k : doc.solved) {
    const std::uint32_t line = lines.position(k.begin).line;
    if (line < first->line || line > last->line) continue;
    const Position at = lines.position(lines.line_end(line));
    std::string tooltip = "key posture " + std::to_string(k.index) + " of `" + k.sign + "`";
    tooltip += k.accepted ? ", accepted" : ", not accepted";
    out.push_back({{"position", position_json(at)}, {"label", figures_text(k)}, {"paddingLeft", true},
                   {"tooltip", tooltip}});
  }
  return out;
}

}  // namespace zebc::lsp
