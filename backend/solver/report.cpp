#include "backend/solver/report.h"

#include <algorithm>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::solver {
namespace {
constexpr double kLimitTolerance = 1e-7;  // degrees: "on the bound"

// The sum of the bone lengths from the first moving joint of the subject's
// chain to the site, and that joint; false if nothing moves it.
bool reach_of(const Model& model, const kinematics::Data& data, const Constraint& c, const DofMask& moves,
              double& reach, Eigen::Vector3d& root) {
  reach = model.site(c.subject.site).offset.norm();
  skeleton::BoneId top;
  for (skeleton::BoneId b = c.subject.bone; b.valid(); b = model.parent(b)) {
    for (skeleton::DofId k : model.bone_dofs[b]) {
      if (moves[k]) top = b;
    }
  }
  if (!top.valid()) return false;
  for (skeleton::BoneId b = c.subject.bone; b != top; b = model.parent(b)) reach += model.bone_offset[b].norm();
  root = data.joint_position[top];
  return true;
}

}  // namespace

Solution report(const Model& model, const Problem& problem, const DofMask& moves, Posture posture,
                const SolverParams& p, const Comfort& comfort, const Collisions& collisions) {
  Solution s;
  kinematics::Data data(model);
  kinematics::forward_kinematics(model, data, posture);
  for (const PartPenetration& pp : penetration(*collisions.capsules, model, data, collisions.constraints).pairs) {
    const CapsuleSet& set = *collisions.capsules;
    s.collisions.push_back({set.parts[static_cast<std::size_t>(pp.a)], set.parts[static_cast<std::size_t>(pp.b)],
                            pp.depth * model.unit_cm});
    s.penetration_cm = std::max(s.penetration_cm, pp.depth * model.unit_cm);
  }
  s.ik_score = 1;
  for (const Constraint& c : problem.constraints) {
    const Eigen::Vector3d target = c.target.evaluate(model, data);
    const ConstraintValue v = evaluate(model, data, c, target);
    ConstraintResult r;
    r.label = c.label;
    r.kind = c.kind;
    r.score = v.score;
    r.residual = c.kind == ConstraintKind::Place ? v.residual * model.unit_cm : v.residual;
    r.met = within_tolerance(p, c.kind, r.residual);
    double reach = 0;
    Eigen::Vector3d root;
    if (c.kind == ConstraintKind::Place && !r.met && reach_of(model, data, c, moves, reach, root) &&
        (target - root).norm() > reach) {
      r.out_of_reach = true;
      r.out_of_reach_cm = r.residual;
    }
    s.ik_score *= v.score;
    s.constraints.push_back(std::move(r));
  }
  for (skeleton::DofId k : model.dofs.ids()) {
    if (!moves[k]) continue;
    const dependencies::DofBounds b = dependencies::dof_bounds(model, posture, k);
    if (b.max - b.min > kLimitTolerance &&
        (posture[k.index] <= b.min + kLimitTolerance || posture[k.index] >= b.max - kLimitTolerance)) {
      s.at_limit.push_back(k);
    }
  }
  s.accepted = s.ik_score >= p.acceptance ||
               std::all_of(s.constraints.begin(), s.constraints.end(), [](const ConstraintResult& c) { return c.met; });
  s.comfort = comfort(posture);
  s.posture = std::move(posture);
  return s;
}

TrunkNeed worst_unmet(const Model& model, const Problem& problem, const std::vector<const Constraint*>& members,
                      const Posture& posture, const SolverParams& p) {
  kinematics::Data data(model);
  kinematics::forward_kinematics(model, data, posture);
  TrunkNeed need;
  double worst = 1;
  for (const Constraint* c : members) {
    const ConstraintValue v = evaluate(model, data, *c, c->target.evaluate(model, data));
    const double residual = c->kind == ConstraintKind::Place ? v.residual * model.unit_cm : v.residual;
    const double tolerance = c->kind == ConstraintKind::Place       ? p.place_tolerance_cm
                             : c->kind == ConstraintKind::OrientAlong ? p.along_tolerance_deg
                                                                       : p.perp_tolerance_deg;
    if (residual / tolerance > worst) {
      worst = residual / tolerance;
      need.constraint = static_cast<int>(c - problem.constraints.data());
      need.upright_residual = residual;
    }
  }
  return need;
}

}  // namespace zebc::solver
