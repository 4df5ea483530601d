#include "tools/zebc/lsp_navigation.h"

#include <algorithm>
#include <array>
#include <cctype>

#include <fmt/format.h>

#include "tools/zebc/lsp_declarations.h"
#include "tools/zebc/lsp_uri.h"

namespace zebc::lsp {
namespace {

constexpr int kRequestFailed = -32803;

const Occurrence* under(SyntaxIndex& index, Position at) {
  return index.occurrences().at(index.lines().offset(at));
}

json file_start(const std::string& path) {
  const json zero = position_json({});
  return {{"uri", uri_from_path(path)}, {"range", {{"start", zero}, {"end", zero}}}};
}

// Every `#name` call and definition of `name` in the loaded files.
json macro_references(SyntaxIndex& index, const std::string& name, bool include_declaration) {
  json out = json::array();
  for (const load::LoadedFile& f : index.files()) {
    const Occurrences names(f.ast);
    for (const Occurrence& o : names.all())
      if (o.kind == SymbolKind::Macro && o.name == name && (include_declaration || !o.declaration))
        out.push_back(index.where().location(o.range));
  }
  return out;
}

bool renamable(const Occurrence* decl) {
  return decl != nullptr && (decl->kind == SymbolKind::Alias || decl->kind == SymbolKind::Dep ||
                             decl->kind == SymbolKind::Variable);
}

bool keyword(std::string name) {
  static constexpr std::array<std::string_view, 16> kKeywords = {
      "use", "sequence", "end", "dep", "macro", "key_posture", "transition", "keep",
      "here", "for", "place", "at", "orient", "along", "accel", "arc"};
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(kKeywords.begin(), kKeywords.end(), name) != kKeywords.end();
}

// `new_name` without the `$` a variable may be written with; throws when it
// is not a name (docs/language.md section 2).
std::string checked_name(const Occurrence& decl, std::string name) {
  if (decl.kind == SymbolKind::Variable && !name.empty() && name.front() == '$') name.erase(0, 1);
  const bool valid = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                     std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
  if (!valid) throw RequestError{error_code::kInvalidParams, fmt::format("`{}` is not a Zebedee name", name)};
  if (keyword(name)) throw RequestError{error_code::kInvalidParams, fmt::format("`{}` is a keyword", name)};
  return name;
}

}  // namespace

json definition(SyntaxIndex& index, Position at) {
  const Occurrence* o = under(index, at);
  if (o == nullptr) return nullptr;
  if (o->kind == SymbolKind::Macro) {
    const MacroDefinition* def = index.macro(o->name);
    return def != nullptr ? index.where().location(def->macro->name_range) : json(nullptr);
  }
  if (o->kind == SymbolKind::Use) {
    const auto found = resolve_use(index.path(), index.stdlib_dir(), o->name);
    return found ? file_start(*found) : json(nullptr);
  }
  const Occurrence* decl = index.occurrences().declaration_of(*o);
  return decl != nullptr ? index.where().location(decl->range) : json(nullptr);
}

json references(SyntaxIndex& index, Position at, bool include_declaration) {
  const Occurrence* o = under(index, at);
  if (o == nullptr || o->kind == SymbolKind::Use) return nullptr;
  if (o->kind == SymbolKind::Macro) return macro_references(index, o->name, include_declaration);
  json out = json::array();
  if (o->kind == SymbolKind::Site || o->kind == SymbolKind::Bone) {
    for (const Occurrence& other : index.occurrences().all())
      if (other.kind == o->kind && other.name == o->name) out.push_back(index.where().location(other.range));
    return out;
  }
  const Occurrence* decl = index.occurrences().declaration_of(*o);
  if (decl == nullptr) return nullptr;
  for (const Occurrence* r : index.occurrences().references_to(*decl))
    if (include_declaration || !r->declaration) out.push_back(index.where().location(r->range));
  return out;
}

json prepare_rename(SyntaxIndex& index, Position at) {
  const Occurrence* o = under(index, at);
  const Occurrence* decl = o == nullptr ? nullptr : index.occurrences().declaration_of(*o);
  if (!renamable(decl)) return nullptr;
  return {{"range", index.where().range(o->range)}, {"placeholder", std::string(index.text(o->range))}};
}

json rename(SyntaxIndex& index, Position at, const std::string& new_name) {
  const Occurrence* o = under(index, at);
  const Occurrence* decl = o == nullptr ? nullptr : index.occurrences().declaration_of(*o);
  if (!renamable(decl))
    throw RequestError{kRequestFailed, "only an alias, a DEP or a variable of this document can be renamed here"};
  const std::string name = checked_name(*decl, new_name);
  for (const Occurrence& other : index.occurrences().all())
    if (other.declaration && other.kind == decl->kind && other.scope == decl->scope && other.name == name)
      throw RequestError{kRequestFailed, fmt::format("`{}` is already declared in the same scope", name)};
  const std::string written = decl->kind == SymbolKind::Variable ? "$" + name : name;
  json edits = json::array();
  for (const Occurrence* r : index.occurrences().references_to(*decl))
    edits.push_back({{"range", index.where().range(r->range)}, {"newText", written}});
  return {{"changes", {{index.where().uri(index.document()), edits}}}};
}

}  // namespace zebc::lsp
