#include "tools/zebc/lsp_occurrences.h"

#include <algorithm>
#include <variant>

namespace zebc::lsp {

// Walks one file's tree, recording names and opening scopes as sema does.
class OccurrenceWalker {
 public:
  OccurrenceWalker(const ast::File& file, Occurrences& out) : file_(file), out_(out) {}

  void walk() {
    for (const ast::Item& item : file_.items) std::visit([&](const auto& i) { this->item(i); }, item);
    std::stable_sort(out_.all_.begin(), out_.all_.end(),
                     [](const Occurrence& a, const Occurrence& b) { return a.range.begin < b.range.begin; });
  }

 private:
  std::uint32_t open(std::uint32_t parent, bool barrier = false) {
    out_.scopes_.push_back({parent, barrier});
    return static_cast<std::uint32_t>(out_.scopes_.size() - 1);
  }
  void add(SymbolKind kind, const std::string& name, SourceRange range, std::uint32_t scope, bool decl = false) {
    if (range.valid()) out_.all_.push_back({kind, name, range, decl, scope});
  }

  void item(const ast::Use& use) { add(SymbolKind::Use, use.path, use.path_range, 0); }

  void item(const ast::Macro& m) {
    add(SymbolKind::Macro, m.name, m.name_range, 0, true);
    const std::uint32_t scope = open(0, /*barrier=*/true);
    for (const ast::Param& p : m.params) add(SymbolKind::Variable, p.name, p.range, scope, true);
    stmts(m.body, scope);
  }

  void item(const ast::Sequence& seq) {
    const std::uint32_t scope = open(0);
    for (const ast::Decl& d : seq.decls) {
      if (const auto* dep = std::get_if<ast::Dep>(&d.node)) {
        add(SymbolKind::Dep, dep->name, dep->name_range, scope, true);
        expr(dep->value, scope);
      } else {
        stmt(std::get<ast::StmtId>(d.node), scope);
      }
    }
    for (const ast::TimelineElement& el : seq.timeline) {
      if (const auto* kp = std::get_if<ast::KeyPosture>(&el)) {
        expr(kp->duration, scope);
        for (const ast::Section& s : kp->sections) stmts(s.stmts, open(scope));
      } else {
        const auto& t = std::get<ast::Transition>(el);
        expr(t.duration, scope);
        stmts(t.stmts, open(scope));
      }
    }
  }

  void stmts(const std::vector<ast::StmtId>& ids, std::uint32_t scope) {
    for (ast::StmtId id : ids) stmt(id, scope);
  }

  void stmt(ast::StmtId id, std::uint32_t scope) {
    std::visit([&](const auto& s) { this->statement(s, scope); }, file_.stmt(id).node);
  }
  void statement(const ast::PlaceStmt& s, std::uint32_t scope) { exprs({s.site, s.point}, scope); }
  void statement(const ast::OrientAlongStmt& s, std::uint32_t scope) { exprs({s.vector, s.direction}, scope); }
  void statement(const ast::OrientPerpStmt& s, std::uint32_t scope) { exprs({s.vector, s.direction}, scope); }
  void statement(const ast::AccelStmt& s, std::uint32_t scope) { expr(s.value, scope); }
  void statement(const ast::ArcStmt& s, std::uint32_t scope) { exprs({s.site, s.bulge}, scope); }
  void statement(const ast::CallStmt& s, std::uint32_t scope) {
    add(SymbolKind::Macro, s.macro, s.name_range, scope);
    exprs(s.args, scope);
  }
  void statement(const ast::AliasStmt& s, std::uint32_t scope) {
    expr(s.value, scope);  // the value is read before the name is bound
    add(SymbolKind::Alias, s.name, s.name_range, scope, true);
  }
  void statement(const ast::ForStmt& s, std::uint32_t scope) {
    exprs(s.values, scope);
    const std::uint32_t body = open(scope);
    add(SymbolKind::Variable, s.var, s.var_range, body, true);
    stmts(s.body, body);
  }

  void exprs(const std::vector<ast::ExprId>& ids, std::uint32_t scope) {
    for (ast::ExprId id : ids) expr(id, scope);
  }

  void expr(ast::ExprId id, std::uint32_t scope) {
    if (!file_.exprs.contains(id)) return;
    const ast::Expr& e = file_.expr(id);
    std::visit([&](const auto& n) { this->expression(n, e.range, scope); }, e.node);
  }
  void expression(const ast::NumberExpr&, SourceRange, std::uint32_t) {}
  void expression(const ast::ErrorExpr&, SourceRange, std::uint32_t) {}
  void expression(const ast::IdentExpr& n, SourceRange at, std::uint32_t scope) {
    add(SymbolKind::Alias, n.name, at, scope);
  }
  void expression(const ast::SiteExpr& n, SourceRange, std::uint32_t scope) {
    add(SymbolKind::Site, n.name, n.name_range, scope);
    exprs(n.args, scope);
  }
  void expression(const ast::BoneVectorExpr& n, SourceRange, std::uint32_t scope) {
    add(SymbolKind::Bone, n.bone, n.bone_range, scope);
    exprs(n.args, scope);
  }
  void expression(const ast::VectorExpr& n, SourceRange, std::uint32_t scope) { exprs({n.x, n.y, n.z}, scope); }
  void expression(const ast::ScaledVectorExpr& n, SourceRange, std::uint32_t scope) {
    exprs({n.vector, n.length}, scope);
  }
  void expression(const ast::DepRefExpr& n, SourceRange, std::uint32_t scope) {
    add(SymbolKind::Dep, n.name, n.name_range, scope);
  }
  void expression(const ast::VarRefExpr& n, SourceRange at, std::uint32_t scope) {
    add(SymbolKind::Variable, n.name, at, scope);
  }
  void expression(const ast::BinaryExpr& n, SourceRange, std::uint32_t scope) { exprs({n.lhs, n.rhs}, scope); }
  void expression(const ast::NegExpr& n, SourceRange, std::uint32_t scope) { expr(n.operand, scope); }
  void expression(const ast::ParenExpr& n, SourceRange, std::uint32_t scope) { expr(n.inner, scope); }

  const ast::File& file_;
  Occurrences& out_;
};

Occurrences::Occurrences(const ast::File& file) { OccurrenceWalker(file, *this).walk(); }

const Occurrence* Occurrences::at(std::uint32_t offset) const {
  const Occurrence* touching = nullptr;
  for (const Occurrence& o : all_) {
    if (o.range.begin <= offset && offset < o.range.end) return &o;
    if (o.range.end == offset) touching = &o;
  }
  return touching;
}

const Occurrence* Occurrences::declaration_of(const Occurrence& o) const {
  if (o.declaration) return &o;
  if (o.kind != SymbolKind::Alias && o.kind != SymbolKind::Variable && o.kind != SymbolKind::Dep) return nullptr;
  for (std::uint32_t scope = o.scope;; scope = scopes_[scope].parent) {
    const Occurrence* best = nullptr;
    for (const Occurrence& d : all_) {
      if (!d.declaration || d.kind != o.kind || d.name != o.name || d.scope != scope) continue;
      // DEPs come before the timeline; aliases and variables bind where written.
      if (o.kind != SymbolKind::Dep && d.range.begin > o.range.begin) continue;
      if (best == nullptr || (o.kind != SymbolKind::Dep && d.range.begin > best->range.begin)) best = &d;
    }
    if (best != nullptr) return best;
    if (scope == 0 || scopes_[scope].barrier) return nullptr;
  }
}

std::vector<const Occurrence*> Occurrences::references_to(const Occurrence& decl) const {
  std::vector<const Occurrence*> out;
  for (const Occurrence& o : all_)
    if (o.kind == decl.kind && o.name == decl.name && declaration_of(o) == &decl) out.push_back(&o);
  return out;
}

}  // namespace zebc::lsp
