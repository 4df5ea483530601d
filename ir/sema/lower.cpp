// lower_file: the vocabulary, the loader, the overrides, then each sequence.
#include "ir/sema/lower.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "frontend/diagnostics/load_error.h"
#include "frontend/load/loader.h"

#include "frontend/parse/parse_expression.h"
#include "frontend/sigml/import.h"
#include "frontend/vocabulary/vocabulary.h"
#include "ir/sema/lowerer.h"
#include "ir/sema/suggest.h"

namespace zebc::sema {
namespace {

struct ParsedOverride {
  std::string name;
  std::string source;
  parse::ParsedExpression parsed;
};

// Reads `--deps FILE.json` into (name, expression text) pairs; false (after a
// diagnostic) if the file cannot be read or is not an object of strings.
bool read_deps_json(const std::string& path, std::vector<std::pair<std::string, std::string>>& out,
                    diag::DiagnosticEngine& diags) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.report(diag::msg::DepsFileUnreadable(std::nullopt, path));
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    diags.report(diag::msg::DepsFileNotAnObject(std::nullopt, path));
    return false;
  }
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (!it.value().is_string()) {
      diags.report(diag::msg::DepsOverrideNotAString(std::nullopt, path, it.key()));
      return false;
    }
    out.emplace_back(it.key(), it.value().get<std::string>());
  }
  return true;
}

std::vector<std::string> declared_deps(const ast::File& file) {
  std::vector<std::string> names;
  for (const ast::Item& item : file.items)
    if (const auto* seq = std::get_if<ast::Sequence>(&item))
      for (const ast::Decl& d : seq->decls)
        if (const auto* dep = std::get_if<ast::Dep>(&d.node)) names.push_back(dep->name);
  return names;
}

}  // namespace

std::optional<ir::Module> lower_loaded(FileId file, const LowerOptions& options, SourceManager& sources,
                                       diag::DiagnosticEngine& diags) {
  std::optional<vocabulary::Vocabulary> vocab;
  try {
    vocab = vocabulary::Vocabulary::load(options.stdlib_dir + "/skeleton.json");
  } catch (const DataError& e) {
    diags.report(diag::msg::VocabularyUnreadable(std::nullopt, e.what()));
    return std::nullopt;
  }

  // Overrides: the JSON file first, then --dep, so the command line wins.
  std::vector<std::pair<std::string, std::string>> json_entries;
  if (!options.deps_json_path.empty() && !read_deps_json(options.deps_json_path, json_entries, diags))
    return std::nullopt;
  std::vector<ParsedOverride> parsed;
  bool override_syntax = false;
  auto parse_one = [&](const std::string& name, const std::string& text, const std::string& source,
                       const std::string& buffer_name) {
    FileId id = sources.add_file(buffer_name, text);
    ParsedOverride o{name, source, parse::parse_expression(sources, id, diags)};
    if (!o.parsed.expr) override_syntax = true;
    parsed.push_back(std::move(o));
  };
  for (const auto& [name, text] : json_entries)
    parse_one(name, text, options.deps_json_path, fmt::format("{}: {}", options.deps_json_path, name));
  for (const auto& [name, text] : options.dep_overrides) parse_one(name, text, "--dep", fmt::format("--dep {}", name));

  auto program = load::load_program(file, options.stdlib_dir, sources, diags);
  if (!program) return std::nullopt;
  ir::Module module;
  if (program->syntax_errors || override_syntax) return module;

  Lowerer lowerer(options, *vocab, sources, diags);
  for (const ParsedOverride& p : parsed) lowerer.overrides.push_back({p.name, p.source, &p.parsed.file, *p.parsed.expr, false});
  lowerer.collect_macros(*program);
  const ast::File& main = program->main().ast;
  for (const ast::Item& item : main.items) {
    const auto* seq = std::get_if<ast::Sequence>(&item);
    if (seq == nullptr) continue;
    if (auto sign = lowerer.lower_sequence(main, *seq)) module.signs.push_back(std::move(*sign));
  }

  std::set<std::string> reported;
  std::vector<std::string> declared = declared_deps(main);
  for (std::size_t i = 0; i < lowerer.overrides.size(); ++i) {
    const Override& o = lowerer.overrides[i];
    if (o.matched || !reported.insert(o.name).second) continue;
    auto d = diag::msg::OverridesUndeclared(o.file->range, o.source, o.name, sources.display_name(file));
    if (auto best = closest(o.name, declared)) d.message += diag::msg::DidYouMean(*best);
    diags.report(std::move(d));
  }
  return module;
}

// A SiGML file is read through its translation (docs/sigml.md): the signs'
// Zebedee text, one file registered beside the XML as `PATH.zbd`, so that
// every command takes `.sigml` as it takes `.zbd`. The importer's own
// diagnostics point into the XML.
struct TranslatedSigml {
  FileId file;
  sigml::ImportedFile imported;
};
static TranslatedSigml translate_sigml(FileId xml, SourceManager& sources, diag::DiagnosticEngine& diags) {
  sigml::ImportedFile imported = sigml::import_file(sources, xml, diags);
  const FileId file =
      sources.add_translation(sources.name(xml) + ".zbd", sigml::joined_text(imported), sigml::joined_origins(imported));
  return {file, std::move(imported)};
}

// Each lowered sign learns the SiGML sign it was translated from: the one
// whose text (in joined_text's order) holds the sign's range.
static void attach_origins(ir::Module& module, const sigml::ImportedFile& imported) {
  std::vector<const sigml::ImportedSign*> written;
  for (const sigml::ImportedSign& sign : imported.signs)
    if (sign.coverage != sigml::Coverage::None) written.push_back(&sign);
  const std::vector<std::uint32_t> starts = sigml::sign_offsets(imported);
  for (ir::Sign& sign : module.signs) {
    const auto after = std::upper_bound(starts.begin(), starts.end(), sign.range.begin);
    if (after == starts.begin()) continue;
    // written and starts are parallel: the sign starting last before this one's range.
    const sigml::ImportedSign& from = **std::next(written.begin(), std::prev(after) - starts.begin());
    sign.imported = ir::ImportedFrom{from.range, from.gloss, from.non_manual, from.missing};
  }
}

std::optional<ir::Module> lower_file(const std::string& path, const LowerOptions& options, SourceManager& sources,
                                     diag::DiagnosticEngine& diags) {
  LoadResult r = sources.load_file(path);
  if (!r.file) {
    diags.report(diag::cannot_read(*r.error));
    return std::nullopt;
  }
  return lower_registered(*r.file, options, sources, diags);
}

std::optional<ir::Module> lower_registered(FileId file, const LowerOptions& options, SourceManager& sources,
                                           diag::DiagnosticEngine& diags) {
  if (!sigml::is_sigml_path(sources.name(file))) return lower_loaded(file, options, sources, diags);
  const TranslatedSigml translated = translate_sigml(file, sources, diags);
  std::optional<ir::Module> module = lower_loaded(translated.file, options, sources, diags);
  if (module) attach_origins(*module, translated.imported);
  return module;
}

}  // namespace zebc::sema
