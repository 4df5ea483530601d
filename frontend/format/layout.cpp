// Canonical spellings and spacing, following docs/language.md section 1
// ([IMMEUBLE]): keywords as `SEQUENCE End DEP MACRO KEY_POSTURE TRANSITION
// KEEP HERE For Place at Orient along Accel Arc USE` and `DIR!` `NRM!`;
// two spaces per level; spaces around binary operators, `=`, `:=`, `|`, `:`
// (Arc) and `_|_`; no space inside brackets, nor after the commas of an
// expression (`@I_KN($h,2)`, `<0,0,0>`); one space after the commas of a
// statement (`#wrench($h, small)`, `For $h = s, w`, `MACRO m($a, $b)`).
#include "frontend/format/layout.h"
#include "frontend/source/overloaded.h"

#include <algorithm>
#include <variant>

#include "frontend/format/printer.h"

namespace zebc::format {
namespace {


class Layout {
 public:
  Layout(const ast::File& file, std::string_view source) : f_(file), p_(source) {}

  std::string run() {
    const ast::Item* previous = nullptr;
    for (const ast::Item& item : f_.items) {
      bool use_after_use = previous && std::holds_alternative<ast::Use>(*previous) && std::holds_alternative<ast::Use>(item);
      if (previous && !use_after_use) p_.blank_line();
      std::visit(Overloaded{[&](const ast::Use& u) { use(u); }, [&](const ast::Sequence& s) { sequence(s); },
                            [&](const ast::Macro& m) { macro(m); }},
                 item);
      previous = &item;
    }
    return p_.finish();
  }

 private:
  // ------------------------------------------------------------ items

  void use(const ast::Use& u) {
    p_.token("USE", Space::One);
    leaf(u.path_range, Space::One);
    p_.end_line();
  }

  void sequence(const ast::Sequence& s) {
    p_.token("SEQUENCE", Space::One);
    leaf(s.name_range, Space::One);
    p_.end_line();
    p_.open_block();
    // Declarations and timeline elements may interleave: source order.
    struct Entry {
      std::uint32_t begin;
      const ast::Decl* decl;
      const ast::TimelineElement* element;
    };
    std::vector<Entry> entries;
    for (const ast::Decl& d : s.decls) entries.push_back({decl_begin(d), &d, nullptr});
    for (const ast::TimelineElement& e : s.timeline)
      entries.push_back({std::visit([](const auto& x) { return x.range.begin; }, e), nullptr, &e});
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.begin < b.begin; });
    bool after_element = false;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      // A blank line before each key posture and transition and after the last.
      if (i > 0 && (entries[i].element || after_element)) p_.blank_line();
      if (entries[i].decl) {
        decl(*entries[i].decl);
        after_element = false;
      } else {
        std::visit(Overloaded{[&](const ast::KeyPosture& k) { key_posture(k); },
                              [&](const ast::Transition& t) { transition(t); }},
                   *entries[i].element);
        after_element = true;
      }
    }
    p_.close_block();
    p_.token("End", Space::One);
    if (s.end_name) leaf(s.end_name_range, Space::One);
    p_.end_line();
  }

  std::uint32_t decl_begin(const ast::Decl& d) const {
    if (auto* dep = std::get_if<ast::Dep>(&d.node)) return dep->range.begin;
    return f_.stmt(std::get<ast::StmtId>(d.node)).range.begin;
  }

  void decl(const ast::Decl& d) {
    if (auto* dep = std::get_if<ast::Dep>(&d.node)) {
      p_.token("DEP", Space::One);
      leaf(dep->name_range, Space::One);
      p_.token("=", Space::One);
      expr(dep->value, Space::One);
      p_.end_line();
    } else {
      stmt(std::get<ast::StmtId>(d.node));
    }
  }

  void macro(const ast::Macro& m) {
    p_.token("MACRO", Space::One);
    leaf(m.name_range, Space::One);
    p_.token("(", Space::None);
    for (std::size_t i = 0; i < m.params.size(); ++i) {
      if (i > 0) p_.token(",", Space::None);
      leaf(m.params[i].range, i > 0 ? Space::One : Space::None);
    }
    p_.token(")", Space::None);
    p_.end_line();
    block(m.body);
    p_.token("End", Space::One);
    p_.end_line();
  }

  // ------------------------------------------------------------ timeline

  void key_posture(const ast::KeyPosture& k) {
    p_.token("KEY_POSTURE", Space::One);
    duration(k.duration);
    p_.open_block();
    for (const ast::Section& s : k.sections) {
      if (s.label == ast::SectionLabel::None) {
        for (ast::StmtId id : s.stmts) stmt(id);
        continue;
      }
      p_.token(s.label == ast::SectionLabel::Keep ? "KEEP" : "HERE", Space::One);
      p_.token(":", Space::None);
      p_.end_line();
      p_.open_block();
      for (ast::StmtId id : s.stmts) stmt(id);
      // Comments between sections go with the next label; before `}`, at the
      // labels' level.
      p_.leave_block();
    }
    p_.close_block();
    p_.token("}", Space::One);
    p_.end_line();
  }

  void transition(const ast::Transition& t) {
    p_.token("TRANSITION", Space::One);
    duration(t.duration);
    block(t.stmts);
    p_.token("}", Space::One);
    p_.end_line();
  }

  // `(duration) {`, the header's end.
  void duration(ast::ExprId d) {
    p_.token("(", Space::None);
    expr(d, Space::None);
    p_.token(")", Space::None);
    p_.token("{", Space::One);
    p_.end_line();
  }

  void block(const std::vector<ast::StmtId>& body) {
    p_.open_block();
    for (ast::StmtId id : body) stmt(id);
    p_.close_block();
  }

  // ------------------------------------------------------------ statements

  void stmt(ast::StmtId id) {
    std::visit(Overloaded{
                   [&](const ast::PlaceStmt& s) {
                     p_.token("Place", Space::One);
                     expr(s.site, Space::One);
                     p_.token("at", Space::One);
                     expr(s.point, Space::One);
                   },
                   [&](const ast::OrientAlongStmt& s) {
                     p_.token("Orient", Space::One);
                     expr(s.vector, Space::One);
                     p_.token("along", Space::One);
                     expr(s.direction, Space::One);
                   },
                   [&](const ast::OrientPerpStmt& s) {
                     p_.token("Orient", Space::One);
                     expr(s.vector, Space::One);
                     p_.token("_|_", Space::One);
                     expr(s.direction, Space::One);
                   },
                   [&](const ast::CallStmt& s) {
                     leaf(s.name_range, Space::One);
                     p_.token("(", Space::None);
                     for (std::size_t i = 0; i < s.args.size(); ++i) {
                       if (i > 0) p_.token(",", Space::None);
                       expr(s.args[i], i > 0 ? Space::One : Space::None);
                     }
                     p_.token(")", Space::None);
                   },
                   [&](const ast::ForStmt& s) {
                     p_.token("For", Space::One);
                     leaf(s.var_range, Space::One);
                     p_.token("=", Space::One);
                     for (std::size_t i = 0; i < s.values.size(); ++i) {
                       if (i > 0) p_.token(",", Space::None);
                       expr(s.values[i], Space::One);
                     }
                     p_.end_line();
                     block(s.body);
                     p_.token("End", Space::One);
                   },
                   [&](const ast::AliasStmt& s) {
                     leaf(s.name_range, Space::One);
                     p_.token(":=", Space::One);
                     expr(s.value, Space::One);
                   },
                   [&](const ast::AccelStmt& s) {
                     p_.token("Accel", Space::One);
                     expr(s.value, Space::One);
                   },
                   [&](const ast::ArcStmt& s) {
                     p_.token("Arc", Space::One);
                     expr(s.site, Space::One);
                     p_.token(":", Space::One);
                     expr(s.bulge, Space::One);
                   },
               },
               f_.stmt(id).node);
    p_.end_line();
  }

  // ------------------------------------------------------------ expressions

  // `space`: before the expression's first token.
  void expr(ast::ExprId id, Space space) {
    const ast::Expr& e = f_.expr(id);
    std::visit(Overloaded{
                   [&](const ast::NumberExpr&) { leaf(e.range, space); },
                   [&](const ast::IdentExpr&) { leaf(e.range, space); },
                   [&](const ast::VarRefExpr&) { leaf(e.range, space); },
                   [&](const ast::SiteExpr& s) {
                     leaf(s.name_range, space);
                     if (s.has_args) arguments(s.args);
                   },
                   [&](const ast::BoneVectorExpr& b) {
                     p_.token(b.kind == ast::BoneVectorKind::Dir   ? "DIR!"
                              : b.kind == ast::BoneVectorKind::Nrm ? "NRM!"
                                                                   : "!",
                              space);
                     leaf(b.bone_range, Space::None);
                     if (b.has_args) arguments(b.args);
                   },
                   [&](const ast::VectorExpr& v) {
                     p_.token("<", space);
                     expr(v.x, Space::None);
                     p_.token(",", Space::None);
                     expr(v.y, Space::None);
                     p_.token(",", Space::None);
                     expr(v.z, Space::None);
                     p_.token(">", Space::None);
                   },
                   [&](const ast::ScaledVectorExpr& v) {
                     p_.token("<", space);
                     expr(v.vector, Space::None);
                     p_.token("|", Space::One);
                     expr(v.length, Space::One);
                     p_.token(">", Space::None);
                   },
                   [&](const ast::DepRefExpr& d) {
                     p_.token("[", space);
                     leaf(d.name_range, Space::None);
                     p_.token("]", Space::None);
                   },
                   [&](const ast::BinaryExpr& b) {
                     expr(b.lhs, space);
                     p_.token(b.op == ast::BinaryOp::Add ? "+" : b.op == ast::BinaryOp::Sub ? "-" : "*", Space::One);
                     expr(b.rhs, Space::One);
                   },
                   [&](const ast::NegExpr& n) {
                     p_.token("-", space);
                     expr(n.operand, Space::None);
                   },
                   [&](const ast::ParenExpr& n) {
                     p_.token("(", space);
                     expr(n.inner, Space::None);
                     p_.token(")", Space::None);
                   },
                   [&](const ast::ErrorExpr&) { throw LayoutMismatch("the tree holds an error expression"); },
               },
               e.node);
  }

  // `(a,b)` of a site or bone vector.
  void arguments(const std::vector<ast::ExprId>& args) {
    p_.token("(", Space::None);
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (i > 0) p_.token(",", Space::None);
      expr(args[i], Space::None);
    }
    p_.token(")", Space::None);
  }

  void leaf(SourceRange r, Space space) { p_.source_token(r.begin, r.end, space); }

  const ast::File& f_;
  Printer p_;
};

}  // namespace

std::string lay_out(const ast::File& file, std::string_view source) { return Layout(file, source).run(); }

}  // namespace zebc::format
