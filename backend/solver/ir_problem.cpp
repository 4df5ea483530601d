#include "backend/solver/ir_problem.h"

#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "backend/kinematics/forward_kinematics.h"
#include "backend/kinematics/jacobians.h"

namespace zebc::solver {
namespace {

// A value of the expression language: a number, or a 3-vector (direction,
// vector or point alike).
struct Value {
  bool number = false;
  double scalar = 0;
  Eigen::Vector3d vec = Eigen::Vector3d::Zero();
};

Value negated(const Value& a) {
  Value v = a;
  v.scalar = -a.scalar;
  v.vec = -a.vec;
  return v;
}

// `a OP b` for the binary operators: numbers, or vectors (a sum, a
// difference, a vector scaled by a number).
Value combined(ir::Op op, const Value& a, const Value& b) {
  Value v;
  switch (op) {
    case ir::Op::Add:
      v.number = a.number && b.number;
      v.scalar = a.scalar + b.scalar;
      v.vec = a.vec + b.vec;
      break;
    case ir::Op::Sub:
      v.number = a.number && b.number;
      v.scalar = a.scalar - b.scalar;
      v.vec = a.vec - b.vec;
      break;
    case ir::Op::Mul:
      if (a.number && b.number) {
        v.number = true;
        v.scalar = a.scalar * b.scalar;
      } else {
        v.vec = a.number ? Eigen::Vector3d(a.scalar * b.vec) : Eigen::Vector3d(a.vec * b.scalar);
      }
      break;
    case ir::Op::Neg: break;
  }
  return v;
}

// Evaluates expressions of one sign on a posture; shared (read-only) by the
// live targets built from it.
class Evaluator {
 public:
  static constexpr int kMaxDepth = 64;  // deeper expressions are refused (a malformed IR)

  Evaluator(const Model& model, const ir::Sign& sign) : sign_(sign) {
    const std::size_t n = sign.exprs.size();
    sites_.resize(n);
    vectors_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const ir::ExprNode& node = sign.exprs[i].node;
      if (const auto* s = std::get_if<ir::SiteValue>(&node)) {
        sites_[i] = skeleton::find_site(model, skeleton_key(s->site));
        if (!sites_[i]) missing_.push_back(fmt::format("no site `{}` in the skeleton", skeleton_key(s->site)));
      } else if (const auto* v = std::get_if<ir::BoneVectorValue>(&node)) {
        vectors_[i] = skeleton::find_bone_vector(model, skeleton_key(v->vector));
        if (!vectors_[i]) missing_.push_back(fmt::format("no bone `{}` in the skeleton", skeleton_key(v->vector)));
      }
    }
  }

  // The first unknown name an expression reads, or "".
  std::string unknown_in(ir::ExprId id, int depth = 0) const {
    if (!id.valid() || id.index >= sign_.exprs.size() || depth > kMaxDepth) return "malformed expression";
    const ir::ExprNode& node = sign_.exprs[id.index].node;
    if (std::holds_alternative<ir::SiteValue>(node) && !sites_[id.index]) {
      return fmt::format("no site `{}` in the skeleton", skeleton_key(std::get<ir::SiteValue>(node).site));
    }
    if (std::holds_alternative<ir::BoneVectorValue>(node) && !vectors_[id.index]) {
      return fmt::format("no bone `{}` in the skeleton", skeleton_key(std::get<ir::BoneVectorValue>(node).vector));
    }
    std::string found;
    for_children(id, [&](ir::ExprId c) {
      if (found.empty()) found = unknown_in(c, depth + 1);
    });
    return found;
  }

  // Every bone the expression reads (following TargetOf).
  void reads(ir::ExprId id, std::vector<skeleton::BoneId>& out, int depth = 0) const {
    if (!id.valid() || depth > kMaxDepth) return;
    if (sites_[id.index]) out.push_back(model_site_bone_[id.index]);
    if (vectors_[id.index]) out.push_back(vectors_[id.index]->bone);
    for_children(id, [&](ir::ExprId c) { reads(c, out, depth + 1); });
  }

  void bind_bones(const Model& model) {
    model_site_bone_.assign(sign_.exprs.size(), skeleton::BoneId());
    for (std::size_t i = 0; i < sites_.size(); ++i) {
      if (sites_[i]) model_site_bone_[i] = model.site(*sites_[i]).bone;
    }
    varies_.assign(sign_.exprs.size(), 0);
    for (std::size_t i = 0; i < sign_.exprs.size(); ++i) {
      std::vector<skeleton::BoneId> read;
      reads(ir::ExprId{static_cast<std::uint32_t>(i)}, read);
      varies_[i] = read.empty() ? 0 : 1;
    }
    constant_.assign(sign_.exprs.size(), Value{});
    known_.assign(sign_.exprs.size(), 0);
  }

  // The constants under `id` (numbers, fixed vectors, DEPs and what is
  // built from them only) evaluated once: the descent asks for them at
  // every iteration, and they read nothing of the posture. Called on the
  // live targets, before any thread evaluates them; a constant past the
  // nesting limit is left to fail where it is evaluated.
  void fold_constants(const Model& model, ir::ExprId id) {
    const kinematics::Data unused(model);
    fold_constants(model, unused, id, 0);
  }

  Value eval(const Model& model, const kinematics::Data& data, ir::ExprId id, int depth = 0) const {
    if (depth > kMaxDepth) throw std::runtime_error("expression nested too deep");
    if (id.index < known_.size() && known_[id.index]) return constant_[id.index];
    const ir::Expr& e = sign_.expr(id);
    return std::visit(
        [&](const auto& n) -> Value {
          using T = std::decay_t<decltype(n)>;
          Value v;
          if constexpr (std::is_same_v<T, ir::ConstNumber>) {
            v.number = true;
            v.scalar = n.value;
          } else if constexpr (std::is_same_v<T, ir::ConstVector>) {
            v.vec = Eigen::Vector3d(n.value[0], n.value[1], n.value[2]);
          } else if constexpr (std::is_same_v<T, ir::SiteValue>) {
            v.vec = kinematics::site_position(model, data, *sites_[id.index]);
          } else if constexpr (std::is_same_v<T, ir::BoneVectorValue>) {
            const skeleton::BoneAxes& ref = *vectors_[id.index];
            v.vec = n.vector.kind == ir::VectorKind::Dir ? kinematics::bone_direction(data, ref)
                                                         : kinematics::bone_normal(data, ref);
          } else if constexpr (std::is_same_v<T, ir::VectorOf>) {
            v.vec = Eigen::Vector3d(eval(model, data, n.x, depth + 1).scalar, eval(model, data, n.y, depth + 1).scalar,
                                    eval(model, data, n.z, depth + 1).scalar);
          } else if constexpr (std::is_same_v<T, ir::Scaled>) {
            const Eigen::Vector3d dir = eval(model, data, n.vector, depth + 1).vec;
            const double len = eval(model, data, n.length, depth + 1).scalar;
            v.vec = dir.norm() > 0 ? Eigen::Vector3d(dir.normalized() * len) : Eigen::Vector3d::Zero();
          } else if constexpr (std::is_same_v<T, ir::Arith>) {
            const Value a = eval(model, data, n.lhs, depth + 1);
            v = n.op == ir::Op::Neg ? negated(a) : combined(n.op, a, eval(model, data, n.rhs, depth + 1));
          } else if constexpr (std::is_same_v<T, ir::TargetOf>) {
            v = eval(model, data, sign_.constraint(n.constraint).target, depth + 1);
          }
          if (e.type == ir::Type::Direction && !v.number && v.vec.norm() > 0) v.vec.normalize();
          return v;
        },
        e.node);
  }

  // The value and its Jacobian (3 x dof_count, per degree) on the posture in
  // `data`, exact in the columns `cols` (the solving group's DOFs; the others
  // are left as they were: a group never reads them). Numbers do not depend
  // on the posture (they are constants and DEPs), so only vectors carry a
  // derivative. Runs at every descent iteration: the sub-expressions'
  // Jacobians live in per-thread scratch matrices (two per depth), so that no
  // call allocates once they are sized.
  Value eval_jacobian(const Model& model, const kinematics::Data& data, ir::ExprId id, Eigen::Matrix3Xd& jac,
                      const std::vector<int>& cols, int depth = 0) const {
    if (depth > kMaxDepth) throw std::runtime_error("expression nested too deep");
    const ir::Expr& e = sign_.expr(id);
    if (jac.cols() != model.dof_count()) jac.setZero(3, model.dof_count());
    if (!varies(id)) {
      // Constants and DEPs: no derivative, nothing to build below.
      for (int k : cols) jac.col(k).setZero();
      return eval(model, data, id, depth);
    }
    Value v;
    std::visit(
        [&](const auto& n) {
          using T = std::decay_t<decltype(n)>;
          if constexpr (std::is_same_v<T, ir::ConstNumber>) {
            v.number = true;
            v.scalar = n.value;
          } else if constexpr (std::is_same_v<T, ir::ConstVector>) {
            v.vec = Eigen::Vector3d(n.value[0], n.value[1], n.value[2]);
          } else if constexpr (std::is_same_v<T, ir::SiteValue>) {
            v.vec = kinematics::site_position(model, data, *sites_[id.index]);
            kinematics::site_jacobian(model, data, *sites_[id.index], jac);
          } else if constexpr (std::is_same_v<T, ir::BoneVectorValue>) {
            const skeleton::BoneAxes& ref = *vectors_[id.index];
            const Eigen::Vector3d local =
                (n.vector.kind == ir::VectorKind::Dir ? ref.dir : ref.nrm).normalized();
            v.vec = kinematics::bone_vector(data, ref.bone, local);
            kinematics::bone_vector_jacobian(model, data, ref.bone, local, jac);
          } else if constexpr (std::is_same_v<T, ir::VectorOf>) {
            v.vec = Eigen::Vector3d(eval(model, data, n.x, depth + 1).scalar, eval(model, data, n.y, depth + 1).scalar,
                                    eval(model, data, n.z, depth + 1).scalar);
          } else if constexpr (std::is_same_v<T, ir::Scaled>) {
            Eigen::Matrix3Xd& dj = scratch(depth, 0);
            const Eigen::Vector3d dir = eval_jacobian(model, data, n.vector, dj, cols, depth + 1).vec;
            const double len = eval(model, data, n.length, depth + 1).scalar;
            const double norm = dir.norm();
            if (norm > 0) {
              const Eigen::Vector3d u = dir / norm;
              v.vec = u * len;
              const Eigen::Matrix3d project = (len / norm) * (Eigen::Matrix3d::Identity() - u * u.transpose());
              for (int k : cols) jac.col(k).noalias() = project * dj.col(k);
            }
          } else if constexpr (std::is_same_v<T, ir::Arith>) {
            // The varying side's Jacobian is built in `jac` itself when the
            // other side is a constant (a site plus a fixed offset: most
            // targets), so that nothing is copied or zeroed twice.
            const bool both = n.op != ir::Op::Neg && varies(n.lhs) && varies(n.rhs);
            if (!both) {
              const bool left = n.op == ir::Op::Neg || varies(n.lhs);
              const Value a =
                  left ? eval_jacobian(model, data, n.lhs, jac, cols, depth + 1) : eval(model, data, n.lhs, depth + 1);
              const Value b = n.op == ir::Op::Neg ? Value{}
                              : left             ? eval(model, data, n.rhs, depth + 1)
                                                 : eval_jacobian(model, data, n.rhs, jac, cols, depth + 1);
              switch (n.op) {
                case ir::Op::Neg:
                  v = a;
                  v.scalar = -a.scalar;
                  v.vec = -a.vec;
                  for (int k : cols) jac.col(k) = -jac.col(k);
                  break;
                case ir::Op::Add:
                  v.vec = a.vec + b.vec;
                  break;
                case ir::Op::Sub:
                  v.vec = a.vec - b.vec;
                  if (!left) {
                    for (int k : cols) jac.col(k) = -jac.col(k);
                  }
                  break;
                case ir::Op::Mul:
                  // Numbers do not vary: the varying side is the vector.
                  v.vec = a.number ? Eigen::Vector3d(a.scalar * b.vec) : Eigen::Vector3d(a.vec * b.scalar);
                  for (int k : cols) jac.col(k) *= a.number ? a.scalar : b.scalar;
                  break;
              }
            } else {
              Eigen::Matrix3Xd& ja = scratch(depth, 0);
              Eigen::Matrix3Xd& jb = scratch(depth, 1);
              const Value a = eval_jacobian(model, data, n.lhs, ja, cols, depth + 1);
              const Value b = eval_jacobian(model, data, n.rhs, jb, cols, depth + 1);
              switch (n.op) {
                case ir::Op::Add:
                  v.vec = a.vec + b.vec;
                  for (int k : cols) jac.col(k) = ja.col(k) + jb.col(k);
                  break;
                case ir::Op::Sub:
                  v.vec = a.vec - b.vec;
                  for (int k : cols) jac.col(k) = ja.col(k) - jb.col(k);
                  break;
                case ir::Op::Mul:
                  // Two varying operands are two vectors: not a valid product.
                  for (int k : cols) jac.col(k).setZero();
                  break;
                case ir::Op::Neg: break;
              }
            }
          } else if constexpr (std::is_same_v<T, ir::TargetOf>) {
            v = eval_jacobian(model, data, sign_.constraint(n.constraint).target, jac, cols, depth + 1);
          }
        },
        e.node);
    if (e.type == ir::Type::Direction && !v.number) {
      const double norm = v.vec.norm();
      if (norm > 0) {
        const Eigen::Vector3d u = v.vec / norm;
        const Eigen::Matrix3d project = (Eigen::Matrix3d::Identity() - u * u.transpose()) / norm;
        // In place, column by column: each column only reads itself.
        for (int k : cols) jac.col(k) = project * jac.col(k).eval();
        v.vec = u;
      }
    }
    return v;
  }

  // True when the expression moves rigidly with the bones it reads: built
  // from their sites and vectors and numbers only, no world constant (a
  // constant vector, or a vector of numbers). Such a target is invariant to
  // the DOFs above the lowest common ancestor of what it reads.
  bool covariant(ir::ExprId id, int depth = 0) const {
    if (!id.valid() || depth > kMaxDepth) return false;
    const ir::ExprNode& node = sign_.exprs[id.index].node;
    if (const auto* c = std::get_if<ir::ConstVector>(&node)) {
      return c->value[0] == 0 && c->value[1] == 0 && c->value[2] == 0;
    }
    if (std::holds_alternative<ir::VectorOf>(node)) return false;
    if (const auto* t = std::get_if<ir::TargetOf>(&node)) {
      return t->constraint.valid() && t->constraint.index < sign_.constraints.size() &&
             covariant(sign_.constraint(t->constraint).target, depth + 1);
    }
    bool all = true;
    for_children(id, [&](ir::ExprId c) { all = all && covariant(c, depth + 1); });
    return all;
  }

  const std::optional<skeleton::SiteId>& site_at(ir::ExprId id) const { return sites_[id.index]; }
  const std::optional<skeleton::BoneAxes>& vector_at(ir::ExprId id) const { return vectors_[id.index]; }

 private:
  template <class Fn>
  void for_children(ir::ExprId id, Fn fn) const {
    std::visit(
        [&](const auto& n) {
          using T = std::decay_t<decltype(n)>;
          if constexpr (std::is_same_v<T, ir::VectorOf>) {
            fn(n.x);
            fn(n.y);
            fn(n.z);
          } else if constexpr (std::is_same_v<T, ir::Scaled>) {
            fn(n.vector);
            fn(n.length);
          } else if constexpr (std::is_same_v<T, ir::Arith>) {
            fn(n.lhs);
            if (n.op != ir::Op::Neg) fn(n.rhs);
          } else if constexpr (std::is_same_v<T, ir::TargetOf>) {
            if (n.constraint.valid() && n.constraint.index < sign_.constraints.size()) {
              fn(sign_.constraint(n.constraint).target);
            }
          }
        },
        sign_.exprs[id.index].node);
  }

  // Two scratch Jacobians per recursion depth, per thread (the evaluator is
  // shared read-only by the solver's threads). Never resized after creation,
  // so references to its matrices stay valid through the recursion.
  static Eigen::Matrix3Xd& scratch(int depth, int which) {
    thread_local std::vector<Eigen::Matrix3Xd> pool(2 * (kMaxDepth + 1));
    return pool[static_cast<std::size_t>(2 * depth + which)];
  }

  bool varies(ir::ExprId id) const { return varies_[id.index] != 0; }

  void fold_constants(const Model& model, const kinematics::Data& unused, ir::ExprId id, int depth) {
    if (!id.valid() || depth > kMaxDepth || known_[id.index]) return;
    if (!varies_[id.index]) {
      try {
        constant_[id.index] = eval(model, unused, id, depth);
        known_[id.index] = 1;
      } catch (const std::runtime_error&) {
      }
      return;
    }
    for_children(id, [&](ir::ExprId c) { fold_constants(model, unused, c, depth + 1); });
  }

  const ir::Sign& sign_;
  std::vector<char> varies_;  // whether each expression reads the posture (bind_bones)
  std::vector<Value> constant_;  // the value of each constant expression...
  std::vector<char> known_;      // ...when computed once (bind_bones)
  std::vector<std::optional<skeleton::SiteId>> sites_;
  std::vector<std::optional<skeleton::BoneAxes>> vectors_;
  std::vector<skeleton::BoneId> model_site_bone_;
  std::vector<std::string> missing_;
};

}  // namespace

std::string skeleton_key(const ir::SiteRef& site) {
  return skeleton::language_key(site.name, site.side, site.phalanx);
}
std::string skeleton_key(const ir::BoneVectorRef& vector) {
  return skeleton::language_key(vector.bone, vector.side, vector.phalanx);
}

namespace {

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

// A target that reads the body and is no plain site or bone vector: the
// expression, evaluated (value and Jacobian) by the shared evaluator. A
// covariant expression is rigid in the lowest common ancestor of the bones
// it reads (a finger's target built from its palm, a thumb pad placed from
// the index pad and the palm): the solver can then split the hand from the
// arm.
Target expression_target(const Model& model, const std::shared_ptr<Evaluator>& evaluator, ir::ExprId target,
                         std::vector<skeleton::BoneId> reads) {
  evaluator->fold_constants(model, target);
  skeleton::BoneId rigid;
  if (evaluator->covariant(target)) {
    rigid = reads.front();
    for (skeleton::BoneId b : reads) {
      while (rigid.valid() && !skeleton::is_ancestor_or_self(model, rigid, b)) rigid = model.parent(rigid);
    }
  }
  Target t = Target::expression(
      [evaluator, target](const Model& m, const kinematics::Data& d) { return evaluator->eval(m, d, target).vec; },
      std::move(reads), rigid);
  t.jacobian = [evaluator, target](const Model& m, const kinematics::Data& d, const std::vector<int>& cols,
                                   Eigen::Matrix3Xd& jacobian) { evaluator->eval_jacobian(m, d, target, jacobian, cols); };
  return t;
}

// The target: a fixed point or direction when it reads nothing of the body,
// a site or bone vector itself, or an expression.
Target target_of(const Model& model, const ir::Sign& sign, const std::shared_ptr<Evaluator>& evaluator,
                 const kinematics::Data& rest, const ir::Constraint& ic, ConstraintKind kind) {
  std::vector<skeleton::BoneId> reads;
  evaluator->reads(ic.target, reads);
  const ir::ExprNode& node = sign.expr(ic.target).node;
  if (reads.empty()) return Target::fixed(evaluator->eval(model, rest, ic.target).vec);
  if (std::holds_alternative<ir::SiteValue>(node) && kind == ConstraintKind::Place)
    return Target::site_of(model, *evaluator->site_at(ic.target));
  if (const auto* bv = std::get_if<ir::BoneVectorValue>(&node); bv && kind != ConstraintKind::Place) {
    const skeleton::BoneAxes& ref = *evaluator->vector_at(ic.target);
    return bv->vector.kind == ir::VectorKind::Dir ? Target::direction(ref) : Target::normal(ref);
  }
  return expression_target(model, evaluator, ic.target, std::move(reads));
}

}  // namespace

IrProblem problem_from_key_posture(const Model& model, const ir::Sign& sign, const ir::KeyPosture& key) {
  IrProblem out;
  auto evaluator = std::make_shared<Evaluator>(model, sign);
  evaluator->bind_bones(model);
  kinematics::Data rest(model);
  kinematics::forward_kinematics(model, rest, skeleton::rest_posture(model));
  for (ir::ConstraintId id : key.constraints) {
    const ir::Constraint& ic = sign.constraint(id);
    Constraint c;
    c.label = fmt::format("constraint #{}", id.index);
    if (std::optional<std::string> why = set_subject(model, ic, c)) {
      out.errors.push_back({id, std::move(*why)});
      continue;
    }
    if (std::string unknown = evaluator->unknown_in(ic.target); !unknown.empty()) {
      out.errors.push_back({id, unknown});
      continue;
    }
    c.target = target_of(model, sign, evaluator, rest, ic, c.kind);
    out.problem.constraints.push_back(std::move(c));
    out.ids.push_back(id);
  }
  return out;
}

}  // namespace zebc::solver
