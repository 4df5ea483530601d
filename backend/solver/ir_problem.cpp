#include "backend/solver/ir_problem.h"

#include <memory>
#include <optional>

#include <fmt/format.h>

#include "backend/kinematics/forward_kinematics.h"
#include "backend/kinematics/jacobians.h"
#include "ir/passes/expression_program.h"

namespace zebc::solver {

std::string skeleton_key(const ir::SiteRef& site) {
  return skeleton::language_key(site.name, site.side, site.phalanx);
}
std::string skeleton_key(const ir::BoneVectorRef& vector) {
  return skeleton::language_key(vector.bone, vector.side, vector.phalanx);
}

namespace {

// What one leaf of a target's program reads, in the skeleton's terms: a
// site, or a bone vector.
struct BodyRead {
  std::optional<skeleton::SiteId> site;
  std::optional<skeleton::BoneAxes> vector;
  ir::VectorKind kind = ir::VectorKind::Dir;
  Eigen::Vector3d local = Eigen::Vector3d::UnitX();  // the vector's unit axis in its bone, as its Jacobian reads it
  skeleton::BoneId bone;                              // the bone carrying it
};

// A target expression compiled once (ir/passes/expression_program.h), with
// what its leaves read; shared (read-only) by the closures of its Target.
struct CompiledTarget {
  ir::Program program;
  std::vector<BodyRead> reads;  // reads[i] for the program's leaf i
};

// The program's leaves on the posture in `data`.
class BodyLeaves final : public ir::Leaves {
 public:
  BodyLeaves(const Model& model, const kinematics::Data& data, const std::vector<BodyRead>& reads)
      : model_(model), data_(data), reads_(reads) {}

  Eigen::Vector3d value(std::uint32_t leaf) const override {
    const BodyRead& r = reads_[leaf];
    if (r.site) return kinematics::site_position(model_, data_, *r.site);
    return r.kind == ir::VectorKind::Dir ? kinematics::bone_direction(data_, *r.vector)
                                         : kinematics::bone_normal(data_, *r.vector);
  }

  Eigen::Vector3d value(std::uint32_t leaf, Eigen::Matrix3Xd& jacobian) const override {
    const BodyRead& r = reads_[leaf];
    if (r.site) {
      kinematics::site_jacobian(model_, data_, *r.site, jacobian);
      return kinematics::site_position(model_, data_, *r.site);
    }
    kinematics::bone_vector_jacobian(model_, data_, r.bone, r.local, jacobian);
    return kinematics::bone_vector(data_, r.bone, r.local);
  }

 private:
  const Model& model_;
  const kinematics::Data& data_;
  const std::vector<BodyRead>& reads_;
};

// The skeleton's site or bone vector a leaf names; the reason when it has none.
std::optional<std::string> resolve(const Model& model, const ir::ExprNode& node, BodyRead& r) {
  if (const auto* s = std::get_if<ir::SiteValue>(&node)) {
    r.site = skeleton::find_site(model, skeleton_key(s->site));
    if (!r.site) return fmt::format("no site `{}` in the skeleton", skeleton_key(s->site));
    r.bone = model.site(*r.site).bone;
    return std::nullopt;
  }
  const ir::BoneVectorRef& v = std::get<ir::BoneVectorValue>(node).vector;
  r.vector = skeleton::find_bone_vector(model, skeleton_key(v));
  if (!r.vector) return fmt::format("no bone `{}` in the skeleton", skeleton_key(v));
  r.kind = v.kind;
  r.local = (v.kind == ir::VectorKind::Dir ? r.vector->dir : r.vector->nrm).normalized();
  r.bone = r.vector->bone;
  return std::nullopt;
}

// The target's program with its leaves resolved, or why it cannot be
// evaluated: the first name the skeleton lacks, in reading order, or a
// malformed expression (after those read before it).
std::variant<std::shared_ptr<const CompiledTarget>, std::string> compile_target(const Model& model,
                                                                                const ir::Sign& sign,
                                                                                ir::ExprId target) {
  auto t = std::make_shared<CompiledTarget>();
  t->program = ir::compile(sign, target, ir::Reading::Posture);
  t->reads.resize(t->program.leaves.size());
  for (std::size_t i = 0; i < t->reads.size(); ++i) {
    if (auto why = resolve(model, sign.expr(t->program.leaves[i]).node, t->reads[i])) return *why;
  }
  if (!t->program.well_formed) return std::string("malformed expression");
  return std::shared_ptr<const CompiledTarget>(std::move(t));
}

// The constraint's subject and kind in the skeleton's terms; the reason
// when the skeleton has no such site or bone, or the kind does not fit.
std::optional<std::string> set_subject(const Model& model, const ir::Constraint& ic, Constraint& c) {
  if (const auto* s = std::get_if<ir::SiteRef>(&ic.subject)) {
    const auto site = skeleton::find_site(model, skeleton_key(*s));
    if (!site || ic.kind != ir::ConstraintKind::Place)
      return site ? "Place needs a site subject" : fmt::format("no site `{}` in the skeleton", skeleton_key(*s));
    c.subject = Subject::of_site(model, *site);
    c.kind = ic.kind;
    return std::nullopt;
  }
  const auto& v = std::get<ir::BoneVectorRef>(ic.subject);
  const auto ref = skeleton::find_bone_vector(model, skeleton_key(v));
  if (!ref || ic.kind == ir::ConstraintKind::Place)
    return ref ? "Orient needs a bone vector subject" : fmt::format("no bone `{}` in the skeleton", skeleton_key(v));
  c.subject = v.kind == ir::VectorKind::Dir ? Subject::direction(*ref) : Subject::normal(*ref);
  c.kind = ic.kind;
  return std::nullopt;
}

// A target that reads the body and is no plain site or bone vector: its
// program, evaluated (value and Jacobian) on the current posture. A rigid
// expression is rigid in the lowest common ancestor of the bones it reads
// (a finger's target built from its palm, a thumb pad placed from the index
// pad and the palm): the solver can then split the hand from the arm.
Target expression_target(const Model& model, const std::shared_ptr<const CompiledTarget>& t,
                         std::vector<skeleton::BoneId> reads) {
  skeleton::BoneId rigid;
  if (t->program.rigid) {
    rigid = reads.front();
    for (skeleton::BoneId b : reads) {
      while (rigid.valid() && !skeleton::is_ancestor_or_self(model, rigid, b)) rigid = model.parent(rigid);
    }
  }
  Target target = Target::expression(
      [t](const Model& m, const kinematics::Data& d) {
        return ir::evaluate(t->program, BodyLeaves(m, d, t->reads)).vector;
      },
      std::move(reads), rigid);
  target.jacobian = [t](const Model& m, const kinematics::Data& d, const std::vector<int>& cols,
                        Eigen::Matrix3Xd& jacobian) {
    ir::evaluate(t->program, BodyLeaves(m, d, t->reads), cols, m.dof_count(), jacobian);
  };
  return target;
}

// The target: a fixed point or direction when it reads nothing of the body,
// a site or bone vector itself, or an expression.
Target target_of(const Model& model, const ir::Sign& sign, const std::shared_ptr<const CompiledTarget>& t,
                 const ir::Constraint& ic, ConstraintKind kind) {
  // Reading nothing, the program is one constant.
  if (t->reads.empty()) return Target::fixed(t->program.constants.front().vector);
  const ir::ExprNode& node = sign.expr(ic.target).node;
  if (std::holds_alternative<ir::SiteValue>(node) && kind == ConstraintKind::Place)
    return Target::site_of(model, *t->reads.front().site);
  if (const auto* bv = std::get_if<ir::BoneVectorValue>(&node); bv && kind != ConstraintKind::Place) {
    const skeleton::BoneAxes& ref = *t->reads.front().vector;
    return bv->vector.kind == ir::VectorKind::Dir ? Target::direction(ref) : Target::normal(ref);
  }
  std::vector<skeleton::BoneId> reads;
  for (const BodyRead& r : t->reads) reads.push_back(r.bone);
  return expression_target(model, t, std::move(reads));
}

}  // namespace

IrProblem problem_from_key_posture(const Model& model, const ir::Sign& sign, const ir::KeyPosture& key) {
  IrProblem out;
  for (ir::ConstraintId id : key.constraints) {
    const ir::Constraint& ic = sign.constraint(id);
    Constraint c;
    c.label = fmt::format("constraint #{}", id.index);
    if (std::optional<std::string> why = set_subject(model, ic, c)) {
      out.errors.push_back({id, std::move(*why)});
      continue;
    }
    auto compiled = compile_target(model, sign, ic.target);
    if (auto* why = std::get_if<std::string>(&compiled)) {
      out.errors.push_back({id, std::move(*why)});
      continue;
    }
    c.target = target_of(model, sign, std::get<0>(compiled), ic, c.kind);
    out.problem.constraints.push_back(std::move(c));
    out.ids.push_back(id);
  }
  return out;
}

}  // namespace zebc::solver
