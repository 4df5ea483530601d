#include "backend/compile/solve_figures.h"

#include <algorithm>
#include <cmath>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/solver/subproblems.h"

namespace zebc::compile {
namespace {

// How far past a bound the pull test turns a DOF (degrees): small enough to
// read the local slope, large enough to rise above rounding.
constexpr double kProbeDeg = 0.5;
// A score must grow by more than this (relative) to count as a pull.
constexpr double kPullGain = 1e-9;
// Two bounds closer than this (degrees) are the same bound.
constexpr double kSameBound = 1e-9;

double score_at(const skeleton::Model& model, kinematics::Data& data, const skeleton::Posture& posture,
                const solver::Constraint& c) {
  kinematics::forward_kinematics(model, data, posture);
  return solver::evaluate(model, data, c, c.target.evaluate(model, data)).score;
}

}  // namespace

std::vector<HeldJoint> held_joints(const skeleton::Model& model, const solver::Problem& problem,
                                   const solver::Solution& solution) {
  std::vector<HeldJoint> out;
  if (solution.at_limit.empty() || solution.posture.size() != model.dof_count()) return out;
  const std::size_t n = std::min(problem.constraints.size(), solution.constraints.size());
  std::vector<solver::DofList> dofs_of(n);
  std::vector<double> base(n, 0);
  kinematics::Data data(model);
  for (std::size_t i = 0; i < n; ++i) {
    if (solution.constraints[i].met) continue;
    dofs_of[i] = solver::constraint_dofs(model, problem.constraints[i]);
    base[i] = score_at(model, data, solution.posture, problem.constraints[i]);
  }
  for (const skeleton::DofId dof : solution.at_limit) {
    const dependencies::DofBounds b = dependencies::dof_bounds(model, solution.posture, dof);
    const double value = solution.posture[dof.index];
    HeldJoint held;
    held.dof = dof;
    held.value_deg = value;
    held.bound = std::abs(value - b.min) <= std::abs(value - b.max) ? Bound::min : Bound::max;
    const skeleton::Dof& d = model.dof(dof);
    held.dynamic = held.bound == Bound::min ? std::abs(b.min - d.min_deg) > kSameBound
                                            : std::abs(b.max - d.max_deg) > kSameBound;
    skeleton::Posture past = solution.posture;
    past[dof.index] += held.bound == Bound::max ? kProbeDeg : -kProbeDeg;
    for (std::size_t i = 0; i < n; ++i) {
      if (solution.constraints[i].met) continue;
      if (!std::binary_search(dofs_of[i].begin(), dofs_of[i].end(), dof)) continue;
      const double beyond = score_at(model, data, past, problem.constraints[i]);
      if (beyond > base[i] * (1 + kPullGain)) {
        held.pulled_by.push_back(i);
        held.gain = std::max(held.gain, beyond - base[i]);
      }
    }
    if (!held.pulled_by.empty()) out.push_back(std::move(held));
  }
  return out;
}

Reach reach_of(const skeleton::Model& model, const solver::Problem& problem, const solver::Solution& solution,
               const solver::SolverParams& params, std::size_t constraint) {
  Reach r;
  if (constraint >= problem.constraints.size() || solution.posture.size() != model.dof_count()) return r;
  const solver::Constraint& c = problem.constraints[constraint];
  if (c.kind != solver::ConstraintKind::Place) return r;
  // The DOFs the solve moved: every group's, as the solver's own reach test counts them.
  solver::DofMask moves(model.dofs.size(), 0);
  for (const solver::ConstraintGroup& g : solver::split_problem(model, problem, params.split_subproblems, params.hold_references))
    for (skeleton::DofId k : g.dofs) moves[k] = 1;
  skeleton::BoneId top;
  for (skeleton::BoneId b = c.subject.bone; b.valid(); b = model.parent(b))
    for (skeleton::DofId k : model.bone_dofs[b])
      if (moves[k]) top = b;
  if (!top.valid()) return r;
  double length = model.site(c.subject.site).offset.norm();
  for (skeleton::BoneId b = c.subject.bone; b != top; b = model.parent(b)) length += model.bone_offset[b].norm();
  kinematics::Data data(model);
  kinematics::forward_kinematics(model, data, solution.posture);
  const Eigen::Vector3d target = c.target.evaluate(model, data);
  r.valid = true;
  r.root = top;
  r.tip = c.subject.bone;
  r.length_cm = length * model.unit_cm;
  r.root_to_target_cm = (target - data.joint_position[top]).norm() * model.unit_cm;
  return r;
}

}  // namespace zebc::compile
