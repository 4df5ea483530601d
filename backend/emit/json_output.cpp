#include "backend/emit/json_output.h"

#include <cmath>
#include <functional>
#include <optional>

#include "backend/emit/key_posture_times.h"
#include "backend/emit/posture_geometry.h"
#include "backend/emit/source_text.h"
#include "backend/kinematics/forward_kinematics.h"
#include "frontend/diagnostics/render.h"
#include "ir/passes/names.h"

namespace zebc::emit {
namespace {
using nlohmann::json;

json vec3(const Eigen::Vector3d& v, double scale = 1.0) {
  return json::array({fixed_number(v.x() * scale), fixed_number(v.y() * scale), fixed_number(v.z() * scale)});
}

// w, x, y, z with w >= 0: q and -q are the same rotation, print one of them.
json quaternion(Eigen::Quaterniond q) {
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return json::array({fixed_number(q.w()), fixed_number(q.x()), fixed_number(q.y()), fixed_number(q.z())});
}

json text_or_null(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

// The value of an expression that reads nothing of the body (a number in
// skeleton units for a length, a 3-vector), or nullopt.
std::optional<json> constant_value(const ir::Sign& sign, ir::ExprId id, int depth = 0) {
  struct Value {
    bool number = false;
    double scalar = 0;
    Eigen::Vector3d vec = Eigen::Vector3d::Zero();
  };
  std::function<std::optional<Value>(ir::ExprId, int)> eval = [&](ir::ExprId e, int d) -> std::optional<Value> {
    if (!sign.exprs.contains(e) || d > 64) return std::nullopt;
    const ir::Expr& x = sign.expr(e);
    std::optional<Value> v = Value{};
    if (const auto* n = std::get_if<ir::ConstNumber>(&x.node)) {
      v->number = true;
      v->scalar = n->value;
    } else if (const auto* c = std::get_if<ir::ConstVector>(&x.node)) {
      v->vec = Eigen::Vector3d(c->value[0], c->value[1], c->value[2]);
    } else if (const auto* o = std::get_if<ir::VectorOf>(&x.node)) {
      auto a = eval(o->x, d + 1), b = eval(o->y, d + 1), z = eval(o->z, d + 1);
      if (!a || !b || !z) return std::nullopt;
      v->vec = Eigen::Vector3d(a->scalar, b->scalar, z->scalar);
    } else if (const auto* s = std::get_if<ir::Scaled>(&x.node)) {
      auto dir = eval(s->vector, d + 1), len = eval(s->length, d + 1);
      if (!dir || !len) return std::nullopt;
      v->vec = dir->vec.norm() > 0 ? Eigen::Vector3d(dir->vec.normalized() * len->scalar) : Eigen::Vector3d::Zero();
    } else if (const auto* a = std::get_if<ir::Arith>(&x.node)) {
      auto l = eval(a->lhs, d + 1);
      if (!l) return std::nullopt;
      if (a->op == ir::Op::Neg) {
        v = Value{l->number, -l->scalar, -l->vec};
      } else {
        auto r = eval(a->rhs, d + 1);
        if (!r) return std::nullopt;
        v->number = l->number && r->number;
        if (a->op == ir::Op::Add) {
          v->scalar = l->scalar + r->scalar;
          v->vec = l->vec + r->vec;
        } else if (a->op == ir::Op::Sub) {
          v->scalar = l->scalar - r->scalar;
          v->vec = l->vec - r->vec;
        } else {
          v->scalar = l->scalar * r->scalar;
          v->vec = l->number ? Eigen::Vector3d(l->scalar * r->vec) : Eigen::Vector3d(l->vec * r->scalar);
        }
      }
    } else {
      return std::nullopt;  // reads a site, a bone vector or another constraint's target
    }
    if (x.type == ir::Type::Direction && !v->number && v->vec.norm() > 0) v->vec.normalize();
    return v;
  };
  auto v = eval(id, depth);
  if (!v) return std::nullopt;
  return v->number ? json(fixed_number(v->scalar)) : vec3(v->vec);
}

class Writer {
 public:
  Writer(const Compilation& c, const JsonOutputOptions& o) : c_(c), o_(o) {}

  json document(const std::vector<diag::Diagnostic>& diagnostics) const {
    json j;
    j["format"] = "zebc-output";
    j["schema_version"] = kOutputSchemaVersion;
    j["generator"] = {{"name", "zebc"}, {"version", ZEBC_VERSION}};
    j["input"] = o_.input;
    j["options"] = options();
    j["solver"] = solver_params();
    j["skeleton"] = {{"name", c_.model.name},
                     {"hash", o_.skeleton_hash},
                     {"unit_cm", fixed_number(c_.model.unit_cm)},
                     {"bones", c_.model.bone_count()},
                     {"dofs", c_.model.dof_count()}};
    j["units"] = {{"length", "cm"}, {"angle", "deg"}, {"time", "s"},
                  {"frame", "world: +X the signer's left, +Y up, +Z forward"}};
    j["signs"] = json::array();
    for (std::size_t i = 0; i < c_.solved.signs.size(); ++i) {
      json s = sign(c_.solved.signs[i]);
      if (i < o_.frames.size()) s["animation"] = animation(o_.frames[i]);
      j["signs"].push_back(std::move(s));
    }
    j["diagnostics"] = json::array();
    for (const diag::Diagnostic& d : diagnostics) j["diagnostics"].push_back(json::parse(diag::render_json(d, c_.sources)));
    return j;
  }

 private:
  json options() const {
    return {{"dep_overrides", o_.dep_overrides},
            {"deps_file", text_or_null(o_.deps_file)},
            {"left_handed", o_.left_handed},
            {"comfort", o_.neutral_comfort ? "neutral" : "stdlib"},
            {"time_unit_s", fixed_number(o_.time_unit_s)}};
  }

  json solver_params() const {
    const solver::SolverParams& p = o_.params;
    return {{"exploration_count", p.exploration_count},
            {"min_distance_deg", fixed_number(p.min_distance_deg)},
            {"refine_count", p.refine_count},
            {"max_iterations", p.max_iterations},
            {"refine_round", p.refine_round},
            {"refine_grace", p.refine_grace},
            {"step", fixed_number(p.step)},
            {"max_step_deg", fixed_number(p.max_step_deg)},
            {"damping", fixed_number(p.damping)},
            {"acceptance", fixed_number(p.acceptance)},
            {"method", std::string(solver::method_name(p.method))},
            {"selection", std::string(solver::selection_name(p.selection))},
            {"w_comfort", fixed_number(p.w_comfort)},
            {"w_ik", fixed_number(p.w_ik)},
            {"continuity", fixed_number(p.continuity)},
            {"continuity_pull", fixed_number(p.continuity_pull)},
            {"stop_at_first_accepted", p.stop_at_first_accepted},
            {"split_subproblems", p.split_subproblems},
            {"upright_first", p.upright_first},
            {"hold_trunk", p.hold_trunk},
            {"hold_references", p.hold_references},
            {"natural", p.natural},
            {"natural_iterations", p.natural_iterations},
            {"straighten_steps", p.straighten_steps},
            {"seed", p.seed}};
  }

  json animation(const SignFrames& a) const {
    json names = json::array();
    for (const skeleton::Dof& d : c_.model.dofs) names.push_back(d.name);
    json frames = json::array();
    for (const FrameRecord& f : a.frames) {
      json angles = json::array();
      for (Eigen::Index d = 0; d < f.posture.size(); ++d) angles.push_back(fixed_number(f.posture[d]));
      frames.push_back({{"time_s", fixed_number(f.time_s)},
                        {"key_posture", f.key_posture >= 0 ? json(f.key_posture) : json(nullptr)},
                        {"transition", f.transition >= 0 ? json(f.transition) : json(nullptr)},
                        {"angles", std::move(angles)}});
    }
    return {{"fps", fixed_number(a.fps)},
            {"frame_time_s", fixed_number(a.frame_time_s)},
            {"frame_count", a.frames.size()},
            {"dofs", std::move(names)},
            {"frames", std::move(frames)}};
  }

  std::string range(const SourceRange& r) const { return range_text(c_.sources, r, o_.stdlib_dir); }

  json sign(const compile::SolvedSign& solved) const {
    const ir::Sign& s = c_.module.signs[solved.sign];
    json j;
    j["name"] = s.name;
    j["range"] = text_or_null(range(s.range));
    j["handedness"] = s.handedness == ir::Handedness::Right ? "right" : "left";
    const double units = sign_duration(s);
    j["duration"] = {{"units", fixed_number(units)}, {"seconds", fixed_number(units * o_.time_unit_s)}};
    j["dependencies"] = json::array();
    for (const ir::DepBinding& d : s.deps) {
      const std::optional<json> value = constant_value(s, d.value);
      std::string expression;
      if (s.exprs.contains(d.value)) expression = covered_text(c_.sources, s.expr(d.value).range);
      j["dependencies"].push_back({{"name", d.name},
                                   {"type", ir::type_name(d.type)},
                                   {"value", value ? *value : json(nullptr)},
                                   {"expression", text_or_null(expression)},
                                   {"declared", text_or_null(range(d.declared))},
                                   {"overridden", d.overridden},
                                   {"source", d.overridden ? d.override_source : std::string("default")},
                                   {"used", d.used}});
    }
    const std::vector<KeyPostureTime> times = key_posture_times(s);
    j["key_postures"] = json::array();
    for (const compile::SolvedKeyPosture& k : solved.key_postures) j["key_postures"].push_back(key_posture(s, k, times));
    if (s.imported) j["imported"] = imported(*s.imported);
    return j;
  }

  // A sign read from SiGML: its origin, its non-manual features (carried,
  // not animated) and what the translation left out (docs/sigml.md).
  json imported(const ir::ImportedFrom& from) const {
    json features = json::array();
    for (const sigml::NonManualFeature& f : from.non_manual) {
      json attributes = json::object();
      for (const auto& [name, value] : f.attributes) attributes[name] = value;
      features.push_back({{"tier", f.tier}, {"feature", f.feature}, {"attributes", std::move(attributes)}, {"animated", false}});
    }
    return {{"notation", "sigml"},
            {"gloss", from.gloss},
            {"range", text_or_null(range(from.range))},
            {"non_manual", std::move(features)},
            {"not_translated", from.not_translated}};
  }

  json key_posture(const ir::Sign& s, const compile::SolvedKeyPosture& k,
                   const std::vector<KeyPostureTime>& times) const {
    const skeleton::Model& m = c_.model;
    const solver::Solution& sol = k.solution;
    const PostureGeometry g = posture_geometry(m, k);
    json j;
    j["index"] = k.key_posture;
    j["range"] = text_or_null(range(s.key_postures[k.key_posture].range));
    const KeyPostureTime t = times[k.key_posture];
    j["time"] = {{"start", fixed_number(t.start)},
                 {"duration", fixed_number(t.duration)},
                 {"start_s", fixed_number(t.start * o_.time_unit_s)},
                 {"duration_s", fixed_number(t.duration * o_.time_unit_s)}};
    j["ik_score"] = fixed_number(sol.ik_score);
    j["comfort"] = fixed_number(sol.comfort);
    j["accepted"] = sol.accepted;

    json dofs = json::object();
    for (skeleton::DofId d : m.dofs.ids()) dofs[m.dofs[d].name] = fixed_number(g.data.posture[d.index]);
    j["dofs"] = std::move(dofs);
    json joints = json::object();
    for (skeleton::BoneId b : m.bones())
      joints[m.bone_name[b]] = {{"local_rotation", quaternion(g.local_rotation[b])},
                                {"position", vec3(g.data.joint_position[b], m.unit_cm)}};
    j["joints"] = std::move(joints);
    json sites = json::object();
    for (skeleton::SiteId site : g.constrained_sites)
      sites[m.site(site).name] = vec3(kinematics::site_position(m, g.data, site), m.unit_cm);
    j["sites"] = std::move(sites);

    j["constraints"] = json::array();
    for (std::size_t i = 0; i < sol.constraints.size() && i < k.problem.ids.size(); ++i)
      j["constraints"].push_back(constraint(s, k.problem.ids[i], sol.constraints[i], g.constraints[i]));
    j["unmapped"] = json::array();
    for (const solver::IrMappingError& e : k.problem.errors) {
      const ir::Constraint& ic = s.constraint(e.constraint);
      j["unmapped"].push_back({{"id", e.constraint.index},
                               {"subject", ir::describe(ic.subject)},
                               {"range", text_or_null(range(ic.range))},
                               {"message", e.message}});
    }
    j["at_limit"] = json::array();
    for (skeleton::DofId d : sol.at_limit) j["at_limit"].push_back(m.dof(d).name);
    j["statistics"] = {{"subproblems", sol.stats.subproblems},
                       {"explored", sol.stats.explored},
                       {"refined", sol.stats.refined},
                       {"iterations", sol.stats.iterations},
                       {"from_exploration", sol.stats.from_exploration}};
    return j;
  }

  json constraint(const ir::Sign& s, ir::ConstraintId id, const solver::ConstraintResult& r,
                  const ConstraintGeometry& geo) const {
    const ir::Constraint& ic = s.constraint(id);
    const bool place = ic.kind == ir::ConstraintKind::Place;
    const double scale = place ? c_.model.unit_cm : 1.0;
    json expansion = json::array();
    for (const ir::ExpansionFrame& f : ic.expansion)
      expansion.push_back({{"macro", text_or_null(f.macro)}, {"call", text_or_null(range(f.call))}});
    return {{"id", id.index},
            {"kind", ir::kind_name(ic.kind)},
            {"scope", ir::scope_name(ic.scope)},
            {"subject", ir::describe(ic.subject)},
            {"label", r.label},
            {"range", text_or_null(range(ic.range))},
            {"expansion", std::move(expansion)},
            {"target", vec3(geo.target, scale)},
            {"value", vec3(geo.subject, scale)},
            {"score", fixed_number(r.score)},
            {"residual", fixed_number(r.residual)},
            {"residual_unit", place ? "cm" : "deg"},
            {"met", r.met},
            {"out_of_reach", r.out_of_reach},
            {"out_of_reach_cm", fixed_number(r.out_of_reach_cm)},
            {"origin", place ? json(nullptr) : vec3(geo.anchor, c_.model.unit_cm)}};
  }

  const Compilation& c_;
  const JsonOutputOptions& o_;
};

}  // namespace

json fixed_number(double value) {
  if (!std::isfinite(value)) return nullptr;
  const double scale = std::pow(10.0, kDecimals);
  double r = std::round(value * scale) / scale;
  if (r == 0) r = 0;  // no "-0.0"
  return r;
}

json output_json(const Compilation& compilation, const std::vector<diag::Diagnostic>& diagnostics,
                 const JsonOutputOptions& options) {
  return Writer(compilation, options).document(diagnostics);
}

std::string output_json_text(const Compilation& compilation, const std::vector<diag::Diagnostic>& diagnostics,
                             const JsonOutputOptions& options) {
  // Names come from user files and may hold invalid UTF-8: replace, never throw.
  return output_json(compilation, diagnostics, options).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace zebc::emit
