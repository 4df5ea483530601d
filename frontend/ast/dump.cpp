#include "frontend/ast/dump.h"

#include <nlohmann/json.hpp>

#include "frontend/source/source_manager.h"

namespace zebc::ast {
namespace {
// ordered_json keeps fields in insertion order: the dump reads like the source.
using Json = nlohmann::ordered_json;

template <class... Fs>
struct Overload : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overload(Fs...) -> Overload<Fs...>;

class Dumper {
 public:
  Dumper(const File& f, const SourceManager& sm, bool ranges) : f_(f), sm_(sm), ranges_(ranges) {}

  Json range(SourceRange r) const {
    if (!ranges_ || !r.valid()) return nullptr;
    auto pos = [&](std::uint32_t off) {
      LineColumn lc = sm_.line_column(r.file, off);
      return Json{{"line", lc.line}, {"column", lc.column}, {"offset", off}};
    };
    return Json{{"file", sm_.name(r.file)}, {"begin", pos(r.begin)}, {"end", pos(r.end)}};
  }

  Json node(const char* kind, SourceRange r) const { return Json{{"kind", kind}, {"range", range(r)}}; }

  Json exprs(const std::vector<ExprId>& ids) const {
    Json a = Json::array();
    for (auto id : ids) a.push_back(expr(id));
    return a;
  }
  Json stmts(const std::vector<StmtId>& ids) const {
    Json a = Json::array();
    for (auto id : ids) a.push_back(stmt(id));
    return a;
  }

  Json expr(ExprId id) const {
    const Expr& e = f_.expr(id);
    Json j = node(kind_name(e.node), e.range);
    std::visit(Overload{
                   [&](const NumberExpr& n) { j["value"] = n.value; },
                   [&](const IdentExpr& n) { j["name"] = n.name; },
                   [&](const SiteExpr& n) {
                     j["name"] = n.name;
                     j["name_range"] = range(n.name_range);
                     j["has_args"] = n.has_args;
                     j["args"] = exprs(n.args);
                   },
                   [&](const BoneVectorExpr& n) {
                     j["vector"] = n.kind == BoneVectorKind::Dir   ? "DIR"
                                   : n.kind == BoneVectorKind::Nrm ? "NRM"
                                                                   : "plain";
                     j["bone"] = n.bone;
                     j["bone_range"] = range(n.bone_range);
                     j["has_args"] = n.has_args;
                     j["args"] = exprs(n.args);
                   },
                   [&](const VectorExpr& n) {
                     j["x"] = expr(n.x);
                     j["y"] = expr(n.y);
                     j["z"] = expr(n.z);
                   },
                   [&](const ScaledVectorExpr& n) {
                     j["vector"] = expr(n.vector);
                     j["length"] = expr(n.length);
                   },
                   [&](const DepRefExpr& n) { j["name"] = n.name; },
                   [&](const VarRefExpr& n) { j["name"] = n.name; },
                   [&](const BinaryExpr& n) {
                     j["op"] = n.op == BinaryOp::Add ? "+" : n.op == BinaryOp::Sub ? "-" : "*";
                     j["lhs"] = expr(n.lhs);
                     j["rhs"] = expr(n.rhs);
                   },
                   [&](const NegExpr& n) { j["operand"] = expr(n.operand); },
                   [&](const ParenExpr& n) { j["inner"] = expr(n.inner); },
                   [&](const ErrorExpr&) {},
               },
               e.node);
    return j;
  }

  Json stmt(StmtId id) const {
    const Stmt& s = f_.stmt(id);
    Json j = node(kind_name(s.node), s.range);
    std::visit(Overload{
                   [&](const PlaceStmt& n) {
                     j["site"] = expr(n.site);
                     j["point"] = expr(n.point);
                   },
                   [&](const OrientAlongStmt& n) {
                     j["vector"] = expr(n.vector);
                     j["direction"] = expr(n.direction);
                   },
                   [&](const OrientPerpStmt& n) {
                     j["vector"] = expr(n.vector);
                     j["direction"] = expr(n.direction);
                   },
                   [&](const CallStmt& n) {
                     j["macro"] = n.macro;
                     j["name_range"] = range(n.name_range);
                     j["args"] = exprs(n.args);
                   },
                   [&](const ForStmt& n) {
                     j["var"] = n.var;
                     j["var_range"] = range(n.var_range);
                     j["values"] = exprs(n.values);
                     j["body"] = stmts(n.body);
                   },
                   [&](const AliasStmt& n) {
                     j["name"] = n.name;
                     j["name_range"] = range(n.name_range);
                     j["value"] = expr(n.value);
                   },
                   [&](const AccelStmt& n) { j["value"] = expr(n.value); },
                   [&](const ArcStmt& n) {
                     j["site"] = expr(n.site);
                     j["bulge"] = expr(n.bulge);
                   },
               },
               s.node);
    return j;
  }

  Json timeline_element(const TimelineElement& el) const {
    if (auto* kp = std::get_if<KeyPosture>(&el)) {
      Json j = node("KeyPosture", kp->range);
      j["duration"] = expr(kp->duration);
      Json sections = Json::array();
      for (const auto& s : kp->sections) {
        Json sj = node("Section", s.range);
        sj["label"] = s.label == SectionLabel::Keep   ? "KEEP"
                      : s.label == SectionLabel::Here ? "HERE"
                                                      : "none";
        sj["label_range"] = range(s.label_range);
        sj["stmts"] = stmts(s.stmts);
        sections.push_back(sj);
      }
      j["sections"] = sections;
      return j;
    }
    const auto& t = std::get<Transition>(el);
    Json j = node("Transition", t.range);
    j["duration"] = expr(t.duration);
    j["stmts"] = stmts(t.stmts);
    return j;
  }

  Json item(const Item& it) const {
    return std::visit(
        Overload{
            [&](const Use& u) {
              Json j = node("Use", u.range);
              j["path"] = u.path;
              j["path_range"] = range(u.path_range);
              return j;
            },
            [&](const Sequence& s) {
              Json j = node("Sequence", s.range);
              j["name"] = s.name;
              j["name_range"] = range(s.name_range);
              Json decls = Json::array();
              for (const auto& d : s.decls) {
                if (auto* dep = std::get_if<Dep>(&d.node)) {
                  Json dj = node("Dep", dep->range);
                  dj["name"] = dep->name;
                  dj["name_range"] = range(dep->name_range);
                  dj["value"] = expr(dep->value);
                  decls.push_back(dj);
                } else {
                  decls.push_back(stmt(std::get<StmtId>(d.node)));
                }
              }
              j["decls"] = decls;
              Json tl = Json::array();
              for (const auto& el : s.timeline) tl.push_back(timeline_element(el));
              j["timeline"] = tl;
              j["end_name"] = s.end_name ? Json(*s.end_name) : Json(nullptr);
              j["end_name_range"] = range(s.end_name_range);
              return j;
            },
            [&](const Macro& m) {
              Json j = node("Macro", m.range);
              j["name"] = m.name;
              j["name_range"] = range(m.name_range);
              Json params = Json::array();
              for (const auto& p : m.params) params.push_back({{"name", p.name}, {"range", range(p.range)}});
              j["params"] = params;
              j["body"] = stmts(m.body);
              return j;
            },
        },
        it);
  }

 private:
  const File& f_;
  const SourceManager& sm_;
  bool ranges_;  // false: every range null (the tree's shape alone)
};
}  // namespace

const char* kind_name(const ExprNode& node) {
  static const char* const kNames[] = {"Number", "Ident", "Site",   "BoneVector", "Vector", "ScaledVector",
                                       "DepRef", "VarRef", "Binary", "Neg",        "Paren",  "Error"};
  return kNames[node.index()];
}

const char* kind_name(const StmtNode& node) {
  static const char* const kNames[] = {"Place", "OrientAlong", "OrientPerp", "Call",
                                       "For",   "Alias",       "Accel",      "Arc"};
  return kNames[node.index()];
}

std::string dump_json(const File& file, const SourceManager& sources, int indent, bool ranges) {
  Dumper d(file, sources, ranges);
  Json j = d.node("File", file.range);
  Json items = Json::array();
  for (const auto& it : file.items) items.push_back(d.item(it));
  j["items"] = items;
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace zebc::ast
