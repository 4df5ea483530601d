#include "tools/zebc/lsp_symbols.h"

#include <fmt/format.h>

namespace zebc::lsp {
namespace {

namespace kind {
constexpr int kModule = 2, kFunction = 12, kVariable = 13, kConstant = 14, kObject = 19, kEvent = 24;
}

class Outline {
 public:
  explicit Outline(SyntaxIndex& index) : index_(index), file_(index.main()) {}

  json build() {
    json out = json::array();
    for (const ast::Item& item : file_.items) {
      if (const auto* seq = std::get_if<ast::Sequence>(&item)) out.push_back(sequence(*seq));
      if (const auto* m = std::get_if<ast::Macro>(&item)) out.push_back(macro(*m));
    }
    return out;
  }

 private:
  json symbol(std::string name, std::string detail, int kind, SourceRange range, SourceRange selection) {
    if (!selection.valid() || selection.begin < range.begin || selection.end > range.end) selection = range;
    return {{"name", name.empty() ? "(unnamed)" : name}, {"detail", detail}, {"kind", kind},
            {"range", index_.where().range(range)}, {"selectionRange", index_.where().range(selection)},
            {"children", json::array()}};
  }

  json sequence(const ast::Sequence& seq) {
    json s = symbol(seq.name, "SEQUENCE", kind::kModule, seq.range, seq.name_range);
    for (const ast::Decl& d : seq.decls) {
      if (const auto* dep = std::get_if<ast::Dep>(&d.node))
        s["children"].push_back(symbol(dep->name, fmt::format("= {}", text(dep->value)), kind::kConstant,
                                       dep->range, dep->name_range));
      else
        aliases({std::get<ast::StmtId>(d.node)}, s["children"]);
    }
    std::uint32_t postures = 0, transitions = 0;
    for (const ast::TimelineElement& el : seq.timeline) {
      if (const auto* kp = std::get_if<ast::KeyPosture>(&el)) {
        json k = symbol(fmt::format("key posture {}", ++postures), fmt::format("KEY_POSTURE({})", text(kp->duration)),
                        kind::kObject, kp->range, keyword(kp->range, 11));
        for (const ast::Section& sec : kp->sections) aliases(sec.stmts, k["children"]);
        s["children"].push_back(std::move(k));
      } else {
        const auto& t = std::get<ast::Transition>(el);
        s["children"].push_back(symbol(fmt::format("transition {}", ++transitions),
                                       fmt::format("TRANSITION({})", text(t.duration)), kind::kEvent, t.range,
                                       keyword(t.range, 10)));
      }
    }
    return s;
  }

  json macro(const ast::Macro& m) {
    const std::string sig = index_.signature(m);
    json s = symbol(m.name, sig.substr(sig.find('(')), kind::kFunction, m.range, m.name_range);
    aliases(m.body, s["children"]);
    return s;
  }

  // The aliases among `stmts`, those of `For` bodies included.
  void aliases(const std::vector<ast::StmtId>& stmts, json& into) {
    for (ast::StmtId id : stmts) {
      const ast::Stmt& st = file_.stmt(id);
      if (const auto* a = std::get_if<ast::AliasStmt>(&st.node))
        into.push_back(symbol(a->name, fmt::format(":= {}", text(a->value)), kind::kVariable, st.range, a->name_range));
      if (const auto* f = std::get_if<ast::ForStmt>(&st.node)) aliases(f->body, into);
    }
  }

  std::string text(ast::ExprId id) const {
    return file_.exprs.contains(id) ? std::string(index_.text(file_.expr(id).range)) : std::string();
  }
  static SourceRange keyword(SourceRange r, std::uint32_t length) {
    return {r.file, r.begin, std::min(r.end, r.begin + length)};
  }

  SyntaxIndex& index_;
  const ast::File& file_;
};

}  // namespace

json document_symbols(SyntaxIndex& index) { return Outline(index).build(); }

}  // namespace zebc::lsp
