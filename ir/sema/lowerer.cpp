// Diagnostics with the expansion stack, and the macro table.
#include <fmt/format.h>

#include "ir/sema/lowerer.h"
#include "ir/sema/suggest.h"

namespace zebc::sema {
namespace {

// Beyond this many macro levels, the notes show the innermost and outermost
// few and say how many were left out (a recursion reaches 64).
constexpr std::size_t kNotesShown = 8;

std::string key(const diag::Diagnostic& d) {
  std::string k = fmt::format("{}|{}|", static_cast<int>(d.code), d.message);
  if (d.range) k += fmt::format("{}:{}-{}|", d.range->file.index, d.range->begin, d.range->end);
  for (const auto& n : d.notes) {
    k += n.message;
    if (n.range) k += fmt::format("@{}:{}", n.range->file.index, n.range->begin);
    k += "|";
  }
  return k;
}

}  // namespace

void Lowerer::report(diag::Diagnostic d) {
  std::vector<const ir::ExpansionFrame*> macros;
  for (auto it = stack_.rbegin(); it != stack_.rend(); ++it)
    if (!it->macro.empty()) macros.push_back(&*it);
  std::vector<diag::Note> notes;
  for (std::size_t i = 0; i < macros.size(); ++i) {
    bool elided = macros.size() > kNotesShown && i >= kNotesShown / 2 && i < macros.size() - kNotesShown / 2;
    if (elided) {
      if (i == kNotesShown / 2)
        notes.push_back({diag::msg::MoreLevelsOfExpansion(macros.size() - kNotesShown), {}});
      continue;
    }
    notes.push_back({diag::msg::InExpansionOfMacro(macros[i]->macro), macros[i]->call});
  }
  d.notes.insert(d.notes.begin(), notes.begin(), notes.end());
  if (!reported_.insert(key(d)).second) return;
  diags_.report(std::move(d));
}

void Lowerer::unknown(diag::Diagnostic d, const std::string& written, const std::vector<std::string>& candidates,
                      const std::string& sigil) {
  if (auto best = closest(written, candidates)) {
    d.message += diag::msg::DidYouMean(sigil + *best);
    d.fixit({diag::FixIt::Kind::Replace, *d.range, sigil + *best, diag::msg::ReplaceWith(sigil + *best)});
  }
  report(std::move(d));
}

void Lowerer::collect_macros(const load::Program& program) {
  for (const load::LoadedFile& f : program.files) {
    for (const ast::Item& item : f.ast.items) {
      const auto* m = std::get_if<ast::Macro>(&item);
      if (m == nullptr) continue;
      std::set<std::string> params;
      for (const ast::Param& p : m->params) {
        if (!params.insert(p.name).second) {
          diags_.report(diag::msg::ParameterTwice(p.range, p.name, m->name));
        }
      }
      auto [it, inserted] = macros_.emplace(m->name, MacroDef{&f.ast, m});
      if (!inserted) {
        auto d = diag::msg::MacroAlreadyDefined(m->name_range, m->name);
        d.note(diag::msg::FirstDefinedHere(), it->second.macro->name_range);

        diags_.report(std::move(d));
      }
    }
  }
}

}  // namespace zebc::sema
