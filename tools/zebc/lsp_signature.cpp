// textDocument/signatureHelp (declared in lsp_completion.h): the macro call
// whose parentheses hold the cursor, found by scanning back over the text
// (brackets balanced, so the commas of `<0,0,0>` or `@I_KN($h,2)` are not
// taken for the call's).
#include <cctype>

#include "tools/zebc/lsp_completion.h"

namespace zebc::lsp {
namespace {

constexpr std::uint32_t kLookBack = 4096;  // no call is written over more

struct OpenCall {
  std::string macro;
  std::uint32_t parameter = 0;
};

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The `#name` right before the `(` at `paren`, if that is what it is.
std::string macro_before(std::string_view text, std::uint32_t paren) {
  std::uint32_t begin = paren;
  while (begin > 0 && name_char(text[begin - 1])) --begin;
  if (begin == 0 || begin == paren || text[begin - 1] != '#') return {};
  return std::string(text.substr(begin, paren - begin));
}

std::optional<OpenCall> open_call(std::string_view text, std::uint32_t offset) {
  int depth = 0;
  std::uint32_t commas = 0;
  const std::uint32_t stop = offset > kLookBack ? offset - kLookBack : 0;
  for (std::uint32_t i = offset; i > stop; --i) {
    const char c = text[i - 1];
    if (c == ')' || c == '>' || c == ']') ++depth;
    if (c == '(' || c == '<' || c == '[') {
      if (depth > 0) {
        --depth;
        continue;
      }
      if (c != '(') {
        commas = 0;  // inside a vector or a dependency of the argument
        continue;
      }
      const std::string macro = macro_before(text, i - 1);
      if (macro.empty()) return std::nullopt;  // a site's or a bone's arguments
      return OpenCall{macro, commas};
    }
    if (c == ',' && depth == 0) ++commas;
    if (c == '{' || c == '}') return std::nullopt;  // left the statement
  }
  return std::nullopt;
}

}  // namespace

json signature_help(SyntaxIndex& index, Position at) {
  const auto call = open_call(index.lines().text(), index.lines().offset(at));
  const MacroDefinition* def = call ? index.macro(call->macro) : nullptr;
  if (def == nullptr) return nullptr;
  const std::string label = index.signature(*def->macro);
  json parameters = json::array();
  std::size_t from = label.find('(') + 1;
  for (const ast::Param& p : def->macro->params) {
    const std::size_t begin = label.find("$" + p.name, from);
    parameters.push_back({{"label", {begin, begin + p.name.size() + 1}}});
    from = begin + p.name.size() + 1;
  }
  json signature = {{"label", label}, {"parameters", parameters}};
  if (const std::string doc = index.comment_above(def->macro->range); !doc.empty())
    signature["documentation"] = {{"kind", "markdown"}, {"value", doc}};
  const std::uint32_t active = def->macro->params.empty() ? 0 : std::min<std::uint32_t>(call->parameter, static_cast<std::uint32_t>(def->macro->params.size() - 1));
  return {{"signatures", json::array({signature})}, {"activeSignature", 0}, {"activeParameter", active}};
}

}  // namespace zebc::lsp
