#include "backend/solver/dependency_jacobian.h"

#include <algorithm>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/dependencies/shoulder_complex.h"
#include "backend/solver/problem.h"

namespace zebc::solver {
namespace {
using skeleton::Distribution;

// True when redistributing would put `value` outside the DOF's range: the
// range wins (the DOF stays on its bound), so it does not follow the total.
bool clamped(const skeleton::Model& model, const skeleton::Posture& posture, skeleton::DofId dof, double value) {
  const dependencies::DofBounds b = dependencies::dof_bounds(model, posture, dof);
  return value <= b.min || value >= b.max;
}

bool is_dependent(const skeleton::Model& model, skeleton::DofId dof) {
  for (skeleton::DistributionId d : model.distributions_of[dof]) {
    const Distribution& dist = model.distributions[d];
    switch (dist.kind) {
      case Distribution::Kind::ratio:
        if (dist.dofs[1] == dof) return true;
        break;
      case Distribution::Kind::weights:
        if (dist.dofs[0] != dof) return true;
        break;
      case Distribution::Kind::badler_shoulder:
        if (dist.dofs[0] == dof || dist.dofs[1] == dof) return true;
        break;
    }
  }
  return false;
}
}  // namespace

std::vector<skeleton::DofId> stepped_dofs(const skeleton::Model& model, const std::vector<skeleton::DofId>& movable) {
  std::vector<skeleton::DofId> out;
  for (skeleton::DofId k : movable) {
    if (!is_dependent(model, k)) out.push_back(k);
  }
  return out;
}

std::vector<skeleton::DistributionId> distributions_moving(const skeleton::Model& model, const std::vector<skeleton::DofId>& dofs) {
  std::vector<skeleton::DistributionId> out;
  for (skeleton::DofId k : dofs) {
    for (skeleton::DistributionId d : model.distributions_of[k]) out.push_back(d);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// A Jacobian's columns by DOF: through the group's map of columns, or the
// model's DOF order.
struct Columns {
  Eigen::MatrixXd& m;
  const skeleton::PerDof<int>* map;
  auto col(skeleton::DofId dof) { return m.col(map ? (*map)[dof] : static_cast<int>(dof.index)); }
  Eigen::Index rows() const { return m.rows(); }
};

// target = weight x source: the target's column folds into the source's.
void chain_ratio(const skeleton::Model& model, const skeleton::Posture& posture, const Distribution& d, Columns& j) {
  const skeleton::DofId s = d.dofs[0], t = d.dofs[1];
  if (!clamped(model, posture, t, d.weights[0] * posture[s.index])) j.col(s) += d.weights[0] * j.col(t);
  j.col(t).setZero();
}

// Each DOF = its weight x the sum: the first DOF's column carries them all.
void chain_weights(const skeleton::Model& model, const skeleton::Posture& posture, const Distribution& d, Columns& j) {
  double sum = 0;
  for (skeleton::DofId k : d.dofs) sum += posture[k.index];
  Eigen::VectorXd total = Eigen::VectorXd::Zero(j.rows());
  for (std::size_t w = 0; w < d.dofs.size(); ++w) {
    if (!clamped(model, posture, d.dofs[w], d.weights[w] * sum)) total += d.weights[w] * j.col(d.dofs[w]);
  }
  for (skeleton::DofId k : d.dofs) j.col(k).setZero();
  j.col(d.dofs[0]) = total;
}

// The shoulder complex (Badler): the clavicle's columns fold into the
// shoulder's, which stand for the total elevation and antepulsion.
void chain_badler_shoulder(const skeleton::Model& model, const skeleton::Posture& posture, const Distribution& d,
                           Columns& j) {
  const skeleton::DofId ce = d.dofs[0], ca = d.dofs[1], se = d.dofs[2], sa = d.dofs[3];
  const dependencies::ShoulderComplexTotal total = dependencies::shoulder_complex_total(
      {posture[ce.index], posture[ca.index], posture[se.index], posture[sa.index]});
  // d(clavicle elevation)/d(total elevation, total antepulsion), per
  // degree, by central differences of the (piecewise smooth) Badler law.
  constexpr double h = 1e-4;
  auto phi_c = [](double theta, double phi) {
    return dependencies::distribute_shoulder_complex({theta, phi}).clavicle_elevation;
  };
  const dependencies::ShoulderComplexSplit split = dependencies::distribute_shoulder_complex(total);
  const bool ce_held = clamped(model, posture, d.dofs[0], split.clavicle_elevation);
  const bool ca_held = clamped(model, posture, d.dofs[1], split.clavicle_antepulsion);
  const double dphi = ce_held ? 0.0
                              : (phi_c(total.antepulsion, total.elevation + h) -
                                 phi_c(total.antepulsion, total.elevation - h)) / (2 * h);
  const double dtheta = ce_held ? 0.0
                                : (phi_c(total.antepulsion + h, total.elevation) -
                                   phi_c(total.antepulsion - h, total.elevation)) / (2 * h);
  const double share = ca_held ? 0.0 : 0.2;  // theta_c = 0.2 theta
  const Eigen::VectorXd cce = j.col(ce), cca = j.col(ca), cse = j.col(se), csa = j.col(sa);
  j.col(se) = (1 - dphi) * cse + dphi * cce;
  j.col(sa) = (1 - share) * csa + share * cca + dtheta * (cce - cse);
  j.col(ce).setZero();
  j.col(ca).setZero();
}

}  // namespace

void apply_distribution_chain_rule(const skeleton::Model& model, const skeleton::Posture& posture,
                                   Eigen::MatrixXd& matrix, const std::vector<skeleton::DistributionId>* only,
                                   const skeleton::PerDof<int>* column_of) {
  Columns j{matrix, column_of};
  const std::size_t count = only ? only->size() : model.distributions.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Distribution& d =
        model.distributions[only ? (*only)[i] : skeleton::DistributionId{static_cast<std::uint32_t>(i)}];
    switch (d.kind) {
      case Distribution::Kind::ratio: chain_ratio(model, posture, d, j); break;
      case Distribution::Kind::weights: chain_weights(model, posture, d, j); break;
      case Distribution::Kind::badler_shoulder: chain_badler_shoulder(model, posture, d, j); break;
    }
  }
}

}  // namespace zebc::solver
