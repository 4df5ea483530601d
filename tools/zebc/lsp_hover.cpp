#include "tools/zebc/lsp_hover.h"

#include <fstream>

#include <fmt/format.h>

#include "tools/zebc/lsp_declarations.h"

namespace zebc::lsp {
namespace {

std::string vocabulary_text(const std::string& shown, const VocabularyEntry& e) {
  std::string out = fmt::format("**`{}`** {}\n", shown, e.summary);
  for (const std::string& form : e.forms) out += "\n- " + form;
  return out;
}

std::string macro_text(SyntaxIndex& index, const MacroDefinition& def) {
  std::string out = fmt::format("```zebedee\nMACRO {}\n```\n", index.signature(*def.macro).substr(1));
  if (const std::string comment = index.comment_above(def.macro->range); !comment.empty()) out += "\n" + comment + "\n";
  const FileId file = def.macro->name_range.file;
  const Position p = index.where().lines(file).position(def.macro->name_range.begin);
  out += fmt::format("\ndefined in `{}`, line {}", index.display_name(file), p.line + 1);
  return out;
}

// Where the server's command line overrides a DEP: `--dep NAME=EXPR` (the
// last one wins, as in `zebc check`) or the `--deps` file.
std::string overrides_text(const sema::LowerOptions& lower, const std::string& name) {
  for (auto o = lower.dep_overrides.rbegin(); o != lower.dep_overrides.rend(); ++o)
    if (o->first == name) return fmt::format("\noverridden by `--dep {}={}`", name, o->second);
  if (lower.deps_json_path.empty()) return {};
  std::ifstream in(lower.deps_json_path, std::ios::binary);
  const json deps = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (deps.is_object() && deps.contains(name) && deps[name].is_string())
    return fmt::format("\noverridden by `{}`: `{}`", lower.deps_json_path, deps[name].get<std::string>());
  return {};
}

std::string dep_text(const Document& doc, SyntaxIndex& index, const sema::LowerOptions& lower, const Occurrence& decl) {
  const ast::Dep* dep = dep_named_at(index.main(), decl.range);
  if (dep == nullptr) return {};
  std::string out = fmt::format("```zebedee\nDEP {} = {}\n```\n", dep->name, index.text(index.main().expr(dep->value).range));
  const ast::Sequence* seq = sequence_at(index.main(), decl.range.begin);
  const auto type = seq == nullptr ? doc.dep_types.end() : doc.dep_types.find(seq->name + "/" + dep->name);
  if (type != doc.dep_types.end()) out += fmt::format("\ntype: {}", type->second);
  return out + overrides_text(lower, dep->name);
}

std::string variable_text(SyntaxIndex& index, const Occurrence& decl) {
  if (const ast::Stmt* loop = for_declaring(index.main(), decl.range)) {
    const std::string_view head = index.text(loop->range);
    return fmt::format("```zebedee\n{}\n```\n", head.substr(0, head.find('\n')));
  }
  if (const ast::Macro* m = macro_at(index.main(), decl.range.begin))
    return fmt::format("parameter `${}` of `{}`", decl.name, index.signature(*m));
  return {};
}

std::string use_text(SyntaxIndex& index, const Occurrence& o) {
  const auto found = resolve_use(index.path(), index.stdlib_dir(), o.name);
  return found ? fmt::format("`USE \"{}\"`: `{}`", o.name, *found) : fmt::format("`{}` is not found", o.name);
}

std::string occurrence_text(const Document& doc, SyntaxIndex& index, const HoverSources& from, const Occurrence& o) {
  const BodyVocabulary& vocabulary = from.vocabulary;
  const Occurrence* decl = index.occurrences().declaration_of(o);
  switch (o.kind) {
    case SymbolKind::Site:
      if (const VocabularyEntry* e = vocabulary.site(o.name)) return vocabulary_text("@" + o.name, *e);
      return {};
    case SymbolKind::Bone:
      if (const VocabularyEntry* e = vocabulary.bone(o.name)) return vocabulary_text(o.name, *e);
      return {};
    case SymbolKind::Macro:
      if (const MacroDefinition* def = index.macro(o.name)) return macro_text(index, *def);
      return {};
    case SymbolKind::Dep: return decl != nullptr ? dep_text(doc, index, from.lower, *decl) : std::string();
    case SymbolKind::Alias:
      if (const ast::Stmt* s = decl != nullptr ? alias_named_at(index.main(), decl->range) : nullptr)
        return fmt::format("```zebedee\n{}\n```\n", index.text(s->range));
      return {};
    case SymbolKind::Variable: return decl != nullptr ? variable_text(index, *decl) : std::string();
    case SymbolKind::Use: return use_text(index, o);
  }
  return {};
}

// The key posture whose keyword `KEY_POSTURE` holds `offset`, and its place.
std::string key_posture_text(const Document& doc, SyntaxIndex& index, std::uint32_t offset, SourceRange& range) {
  const ast::Sequence* seq = sequence_at(index.main(), offset);
  if (seq == nullptr) return {};
  std::uint32_t n = 0;
  for (const ast::TimelineElement& el : seq->timeline) {
    const auto* kp = std::get_if<ast::KeyPosture>(&el);
    if (kp == nullptr) continue;
    ++n;
    range = {kp->range.file, kp->range.begin, std::min(kp->range.end, kp->range.begin + 11)};
    if (offset < range.begin || offset > range.end) continue;
    std::string out = fmt::format("key posture {} of `{}`, duration {}", n, seq->name,
                                  index.text(index.main().expr(kp->duration).range));
    for (const SolvedKeyPosture& k : doc.solved)
      if (k.begin == kp->range.begin) out += "\n\n" + figures_text(k) + (k.accepted ? " (accepted)" : " (not accepted)");
    return out;
  }
  return {};
}

}  // namespace

std::string figures_text(const SolvedKeyPosture& k) {
  return fmt::format("IK score {:.3f} · comfort {:.3f}", k.ik_score, k.comfort);
}

json hover(const Document& doc, SyntaxIndex& index, const HoverSources& from, Position at) {
  const std::uint32_t offset = index.lines().offset(at);
  SourceRange range;
  std::string text;
  if (const Occurrence* o = index.occurrences().at(offset)) {
    text = occurrence_text(doc, index, from, *o);
    range = o->range;
  } else {
    text = key_posture_text(doc, index, offset, range);
  }
  if (text.empty()) return nullptr;
  return {{"contents", {{"kind", "markdown"}, {"value", text}}}, {"range", index.where().range(range)}};
}

}  // namespace zebc::lsp
