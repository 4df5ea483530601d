#include "backend/solver/dependency_jacobian.h"

#include <algorithm>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/dependencies/shoulder_complex.h"

namespace zebc::solver {
namespace {
using skeleton::Distribution;

// True when redistributing would put `value` outside the DOF's range: the
// range wins (the DOF stays on its bound), so it does not follow the total.
bool clamped(const skeleton::Model& model, const skeleton::Posture& posture, skeleton::DofId dof, double value) {
  const dependencies::DofBounds b = dependencies::dof_bounds(model, posture, dof);
  return value <= b.min || value >= b.max;
}

bool is_dependent(const skeleton::Model& model, int dof) {
  for (int d : model.distributions_of[static_cast<std::size_t>(dof)]) {
    const Distribution& dist = model.distributions[static_cast<std::size_t>(d)];
    switch (dist.kind) {
      case Distribution::Kind::ratio:
        if (dist.dofs[1] == skeleton::DofId(dof)) return true;
        break;
      case Distribution::Kind::weights:
        if (dist.dofs[0] != skeleton::DofId(dof)) return true;
        break;
      case Distribution::Kind::badler_shoulder:
        if (dist.dofs[0] == skeleton::DofId(dof) || dist.dofs[1] == skeleton::DofId(dof)) return true;
        break;
    }
  }
  return false;
}
}  // namespace

std::vector<int> stepped_dofs(const skeleton::Model& model, const std::vector<int>& movable) {
  std::vector<int> out;
  for (int k : movable) {
    if (!is_dependent(model, k)) out.push_back(k);
  }
  return out;
}

std::vector<int> distributions_moving(const skeleton::Model& model, const std::vector<int>& dofs) {
  std::vector<int> out;
  for (int k : dofs) {
    for (int d : model.distributions_of[static_cast<std::size_t>(k)]) out.push_back(d);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void apply_distribution_chain_rule(const skeleton::Model& model, const skeleton::Posture& posture,
                                   Eigen::MatrixXd& matrix, const std::vector<int>* only,
                                   const std::vector<int>* column_of) {
  // The columns by DOF.
  struct Columns {
    Eigen::MatrixXd& m;
    const std::vector<int>* map;
    auto col(int dof) { return m.col(map ? (*map)[static_cast<std::size_t>(dof)] : dof); }
    Eigen::Index rows() const { return m.rows(); }
  } j{matrix, column_of};
  const std::size_t count = only ? only->size() : model.distributions.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Distribution& d = model.distributions[only ? static_cast<std::size_t>((*only)[i]) : i];
    switch (d.kind) {
      case Distribution::Kind::ratio: {
        const int s = d.dofs[0].index, t = d.dofs[1].index;
        if (!clamped(model, posture, d.dofs[1], d.weights[0] * posture[s])) j.col(s) += d.weights[0] * j.col(t);
        j.col(t).setZero();
        break;
      }
      case Distribution::Kind::weights: {
        double sum = 0;
        for (skeleton::DofId k : d.dofs) sum += posture[k.index];
        Eigen::VectorXd total = Eigen::VectorXd::Zero(j.rows());
        for (std::size_t w = 0; w < d.dofs.size(); ++w) {
          if (!clamped(model, posture, d.dofs[w], d.weights[w] * sum)) total += d.weights[w] * j.col(d.dofs[w].index);
        }
        for (skeleton::DofId k : d.dofs) j.col(k.index).setZero();
        j.col(d.dofs[0].index) = total;
        break;
      }
      case Distribution::Kind::badler_shoulder: {
        const int ce = d.dofs[0].index, ca = d.dofs[1].index, se = d.dofs[2].index, sa = d.dofs[3].index;
        const dependencies::ShoulderComplexTotal total = dependencies::shoulder_complex_total(
            {posture[ce], posture[ca], posture[se], posture[sa]});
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
        break;
      }
    }
  }
}

}  // namespace zebc::solver
