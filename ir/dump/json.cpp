#include "ir/dump/json.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "frontend/source/overloaded.h"
#include "frontend/source/stdlib_name.h"
#include "ir/passes/names.h"

namespace zebc::ir {
namespace {
using nlohmann::json;


class Dumper {
 public:
  Dumper(const Sign& sign, const SourceManager& sources, const DumpOptions& options)
      : sign_(sign), sources_(sources), options_(options), posture_of_(sign.constraints.size(), nullptr) {
    for (std::size_t k = sign.key_postures.size(); k-- > 0;)
      for (ConstraintId c : sign.key_postures[k].constraints)
        if (posture_of_.contains(c)) posture_of_[c] = k;
  }

  json sign() const {
    json s;
    s["name"] = sign_.name;
    s["range"] = range(sign_.range);
    s["handedness"] = sign_.handedness == Handedness::Right ? "right" : "left";
    s["deps"] = json::array();
    for (const DepBinding& d : sign_.deps) s["deps"].push_back(dep(d));
    s["key_postures"] = json::array();
    for (std::size_t k = 0; k < sign_.key_postures.size(); ++k) s["key_postures"].push_back(key_posture(k));
    s["transitions"] = json::array();
    for (std::size_t t = 0; t < sign_.transitions.size(); ++t) s["transitions"].push_back(transition(t));
    s["constraints"] = json::array();
    for (ConstraintId c : sign_.constraints.ids()) s["constraints"].push_back(constraint(c));
    return s;
  }

 private:
  static json number(double v) {
    if (v == 0) return 0.0;  // no "-0.0"
    if (!std::isfinite(v)) return nullptr;
    return v;
  }

  std::string file_name(FileId f) const {
    const std::string& name = sources_.name(f);
    std::string in_stdlib = stdlib_name(name, options_.stdlib_dir);
    return in_stdlib.empty() ? name : in_stdlib;
  }

  json range(const SourceRange& r) const {
    if (!sources_.files().contains(r.file)) return nullptr;
    LineColumn b = sources_.line_column(r.file, r.begin), e = sources_.line_column(r.file, r.end);
    return fmt::format("{}:{}:{}-{}:{}", file_name(r.file), b.line, b.column, e.line, e.column);
  }

  static json site(const SiteRef& s) {
    return {{"name", s.name}, {"side", std::string(side_word(s.side))}, {"phalanx", s.phalanx}, {"text", describe(s)}};
  }

  static json vector(const BoneVectorRef& v) {
    return {{"kind", v.kind == VectorKind::Dir ? "DIR" : "NRM"},
            {"bone", v.bone},
            {"side", std::string(side_word(v.side))},
            {"phalanx", v.phalanx},
            {"text", describe(v)}};
  }

  static json id(ConstraintId c) { return c.valid() ? json(c.index) : json(nullptr); }

  static const char* op_name(Op op) {
    switch (op) {
      case Op::Add: return "add";
      case Op::Sub: return "sub";
      case Op::Mul: return "mul";
      case Op::Neg: return "neg";
    }
    return "add";
  }

  // Depth is the expression's; the parser bounds it.
  json expr(ExprId e) const {
    if (!sign_.exprs.contains(e)) return nullptr;
    const Expr& x = sign_.expr(e);
    json j = std::visit(
        Overloaded{
            [](const ConstNumber& n) { return json{{"node", "number"}, {"value", number(n.value)}}; },
            [](const ConstVector& v) {
              return json{{"node", "vector"},
                          {"value", json::array({number(v.value[0]), number(v.value[1]), number(v.value[2])})}};
            },
            [](const SiteValue& s) { return json{{"node", "site"}, {"site", site(s.site)}}; },
            [](const BoneVectorValue& v) { return json{{"node", "bone_vector"}, {"vector", vector(v.vector)}}; },
            [&](const VectorOf& v) {
              return json{{"node", "vector_of"}, {"x", expr(v.x)}, {"y", expr(v.y)}, {"z", expr(v.z)}};
            },
            [&](const Scaled& s) {
              return json{{"node", "scaled"}, {"vector", expr(s.vector)}, {"length", expr(s.length)}};
            },
            [&](const Arith& a) {
              json k{{"node", op_name(a.op)}, {"lhs", expr(a.lhs)}};
              if (a.op != Op::Neg) k["rhs"] = expr(a.rhs);
              return k;
            },
            [](const TargetOf& t) { return json{{"node", "target_of"}, {"constraint", id(t.constraint)}}; },
        },
        x.node);
    j["type"] = type_name(x.type);
    j["range"] = range(x.range);
    return j;
  }

  json dep(const DepBinding& d) const {
    return {{"name", d.name},
            {"type", type_name(d.type)},
            {"value", expr(d.value)},
            {"declared", range(d.declared)},
            {"overridden", d.overridden},
            {"override_source", d.overridden ? json(d.override_source) : json(nullptr)},
            {"used", d.used}};
  }

  static json ids(const std::vector<ConstraintId>& list) {
    json a = json::array();
    for (ConstraintId c : list) a.push_back(id(c));
    return a;
  }

  json key_posture(std::size_t k) const {
    const KeyPosture& kp = sign_.key_postures[k];
    return {{"index", k}, {"duration", number(kp.duration)}, {"range", range(kp.range)},
            {"constraints", ids(kp.constraints)}};
  }

  json transition(std::size_t t) const {
    const Transition& tr = sign_.transitions[t];
    json arcs = json::array();
    for (const Arc& a : tr.arcs) arcs.push_back({{"site", site(a.site)}, {"bulge", expr(a.bulge)}, {"range", range(a.range)}});
    return {{"index", t},         {"duration", number(tr.duration)}, {"accel", number(tr.accel)},
            {"range", range(tr.range)}, {"arcs", arcs},                    {"kept", ids(tr.kept)}};
  }

  json constraint(ConstraintId at) const {
    const Constraint& c = sign_.constraint(at);
    json j;
    j["id"] = at.index;
    j["key_posture"] = posture_of_[at];
    j["kind"] = kind_name(c.kind);
    j["scope"] = scope_name(c.scope);
    j["subject"] = std::visit(Overloaded{[](const SiteRef& s) { return json{{"site", site(s)}}; },
                                         [](const BoneVectorRef& v) { return json{{"vector", vector(v)}}; }},
                              c.subject);
    j["target"] = expr(c.target);
    j["range"] = range(c.range);
    j["expansion"] = json::array();
    for (const ExpansionFrame& f : c.expansion)
      j["expansion"].push_back({{"macro", f.macro.empty() ? json(nullptr) : json(f.macro)}, {"call", range(f.call)}});
    j["depends_on"] = ids(c.depends_on);
    j["live"] = c.live;
    j["origin"] = id(c.origin);
    return j;
  }

  const Sign& sign_;
  const SourceManager& sources_;
  const DumpOptions& options_;
  PerConstraint<json> posture_of_;  // the key posture listing each constraint (the first), or null
};
}  // namespace

nlohmann::json to_json(const Module& module, const SourceManager& sources, const DumpOptions& options) {
  json j;
  j["format"] = "zebc-ir";
  j["version"] = kDumpVersion;
  j["signs"] = json::array();
  for (const Sign& s : module.signs) j["signs"].push_back(Dumper(s, sources, options).sign());
  return j;
}

std::string dump_json(const Module& module, const SourceManager& sources, const DumpOptions& options) {
  // Names come from user files and may hold invalid UTF-8: replace, never throw.
  return to_json(module, sources, options).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace zebc::ir
