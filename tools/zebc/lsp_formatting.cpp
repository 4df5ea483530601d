#include "tools/zebc/lsp_formatting.h"

#include <algorithm>

#include "frontend/format/format.h"
#include "tools/zebc/lsp_log.h"
#include "tools/zebc/lsp_positions.h"

namespace zebc::lsp {
namespace {

bool continuation(std::string_view s, std::size_t i) {
  return i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80;
}

}  // namespace

json minimal_edit(std::string_view before, std::string_view after) {
  const std::size_t shorter = std::min(before.size(), after.size());
  std::size_t prefix = 0;
  while (prefix < shorter && before[prefix] == after[prefix]) ++prefix;
  while (prefix > 0 && (continuation(before, prefix) || continuation(after, prefix))) --prefix;
  std::size_t suffix = 0;
  while (suffix < shorter - prefix && before[before.size() - 1 - suffix] == after[after.size() - 1 - suffix]) ++suffix;
  while (suffix > 0 && (continuation(before, before.size() - suffix) || continuation(after, after.size() - suffix)))
    --suffix;
  const LineIndex lines(before);
  const auto begin = static_cast<std::uint32_t>(prefix), end = static_cast<std::uint32_t>(before.size() - suffix);
  return {{"range", range_json(lines, begin, end)},
          {"newText", std::string(after.substr(prefix, after.size() - suffix - prefix))}};
}

json format_document(const Document& doc) {
  const format::Result r = format::format_text(doc.path, doc.text);
  switch (r.status) {
    case format::Result::Status::SyntaxErrors:
      log("formatting: `" + doc.path + "` has syntax errors; not formatted");
      return nullptr;
    case format::Result::Status::Internal:
      throw RequestError{error_code::kInternalError, "the formatter's self-check failed: " + r.error};
    case format::Result::Status::Ok: break;
  }
  if (r.text == doc.text) return json::array();
  return json::array({minimal_edit(doc.text, r.text)});
}

}  // namespace zebc::lsp
