#include "tools/zebc/lsp_completion.h"

#include <array>
#include <cctype>
#include <set>

#include "tools/zebc/lsp_declarations.h"

namespace zebc::lsp {
namespace {

namespace item_kind {
constexpr int kFunction = 3, kField = 5, kVariable = 6, kProperty = 10, kKeyword = 14, kConstant = 21;
}

enum class Context { Site, Macro, Bone, Dep, Variable, Other, None };

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// What is being typed at `offset`, and where its name starts.
Context context_at(std::string_view text, std::uint32_t offset, std::uint32_t& word) {
  word = offset;
  while (word > 0 && name_char(text[word - 1])) --word;
  if (word == 0) return Context::Other;
  const std::size_t nl = text.rfind('\n', word - 1);
  const std::size_t line = nl == std::string_view::npos ? 0 : nl + 1;
  if (text.substr(line, word - line).find("//") != std::string_view::npos) return Context::None;
  switch (text[word - 1]) {
    case '@': return Context::Site;
    case '#': return Context::Macro;
    case '!': return Context::Bone;
    case '$': return Context::Variable;
    default: break;
  }
  std::uint32_t i = word;
  while (i > 0 && (text[i - 1] == ' ' || text[i - 1] == '\t')) --i;
  return i > 0 && text[i - 1] == '[' ? Context::Dep : Context::Other;
}

class Items {
 public:
  Items(SyntaxIndex& index, std::uint32_t word, std::uint32_t offset)
      : edit_range_(range_json(index.lines(), word, offset)) {}

  void add(const std::string& label, int kind, const std::string& detail, const std::string& doc = {}) {
    if (!seen_.insert(label).second) return;
    json item = {{"label", label}, {"kind", kind}, {"textEdit", {{"range", edit_range_}, {"newText", label}}}};
    if (!detail.empty()) item["detail"] = detail;
    if (!doc.empty()) item["documentation"] = {{"kind", "markdown"}, {"value", doc}};
    items_.push_back(std::move(item));
  }
  json result() { return {{"isIncomplete", false}, {"items", std::move(items_)}}; }

 private:
  json edit_range_;
  json items_ = json::array();
  std::set<std::string> seen_;
};

void vocabulary_items(const std::map<std::string, VocabularyEntry>& entries, int kind, Items& out) {
  for (const auto& [name, e] : entries) {
    std::string doc;
    for (const std::string& form : e.forms) doc += "- " + form + "\n";
    out.add(name, kind, e.summary, doc);
  }
}

void keyword_items(Items& out) {
  static constexpr std::array<std::string_view, 16> kKeywords = {
      "USE", "SEQUENCE", "End", "DEP", "MACRO", "KEY_POSTURE", "TRANSITION", "KEEP",
      "HERE", "For", "Place", "at", "Orient", "along", "Accel", "Arc"};
  static constexpr std::array<std::string_view, 13> kConstants = {
      "UP", "DOWN", "FWD", "BWD", "LEFT", "RIGHT", "small", "medium", "large", "s", "w", "l", "r"};
  for (std::string_view k : kKeywords) out.add(std::string(k), item_kind::kKeyword, "keyword");
  for (std::string_view c : kConstants) out.add(std::string(c), item_kind::kConstant, "");
}

// How a declaration reads in a completion list: `DEP reach = 4`,
// `lift := <UP | 1>`, `$k`.
std::string declaration_detail(SyntaxIndex& index, const Occurrence& o) {
  if (const ast::Dep* dep = o.kind == SymbolKind::Dep ? dep_named_at(index.main(), o.range) : nullptr)
    return std::string(index.text(dep->range));
  if (const ast::Stmt* alias = o.kind == SymbolKind::Alias ? alias_named_at(index.main(), o.range) : nullptr)
    return std::string(index.text(alias->range));
  return std::string(index.text(o.range));
}

// The declarations of `kind` visible from `offset`: those of the sequence
// or macro around it, written before it (a `For` variable, inside its loop).
void declared_items(SyntaxIndex& index, std::uint32_t offset, SymbolKind kind, Items& out) {
  const ast::Sequence* seq = sequence_at(index.main(), offset);
  const ast::Macro* macro = macro_at(index.main(), offset);
  const SourceRange around = seq != nullptr ? seq->range : macro != nullptr ? macro->range : SourceRange{};
  if (!around.valid()) return;
  for (const Occurrence& o : index.occurrences().all()) {
    if (!o.declaration || o.kind != kind || o.range.begin < around.begin || o.range.end > around.end) continue;
    if (kind != SymbolKind::Dep && o.range.begin > offset) continue;
    const ast::Stmt* loop = kind == SymbolKind::Variable ? for_declaring(index.main(), o.range) : nullptr;
    if (loop != nullptr && offset > loop->range.end) continue;
    const int k = kind == SymbolKind::Dep ? item_kind::kConstant : item_kind::kVariable;
    out.add(o.name, k, declaration_detail(index, o));
  }
}

}  // namespace

json completion(SyntaxIndex& index, const BodyVocabulary& vocabulary, Position at) {
  const std::uint32_t offset = index.lines().offset(at);
  std::uint32_t word = offset;
  const Context context = context_at(index.lines().text(), offset, word);
  Items items(index, word, offset);
  switch (context) {
    case Context::Site: vocabulary_items(vocabulary.sites(), item_kind::kProperty, items); break;
    case Context::Bone: vocabulary_items(vocabulary.bones(), item_kind::kField, items); break;
    case Context::Macro:
      for (const auto& [name, def] : index.macros())
        items.add(name, item_kind::kFunction, index.signature(*def.macro), index.comment_above(def.macro->range));
      break;
    case Context::Dep: declared_items(index, offset, SymbolKind::Dep, items); break;
    case Context::Variable: declared_items(index, offset, SymbolKind::Variable, items); break;
    case Context::Other:
      keyword_items(items);
      declared_items(index, offset, SymbolKind::Alias, items);
      break;
    case Context::None: break;
  }
  return items.result();
}

}  // namespace zebc::lsp
