#include "backend/solver/posture_distance.h"

#include <algorithm>
#include <cmath>

#include "backend/kinematics/forward_kinematics.h"

namespace zebc::solver {

Eigen::Matrix3Xd directing_vectors(const skeleton::Model& model, const skeleton::Posture& posture,
                                   const std::vector<skeleton::BoneId>& bones) {
  Eigen::Matrix3Xd t(3, static_cast<Eigen::Index>(bones.size()));
  for (std::size_t i = 0; i < bones.size(); ++i) {
    t.col(static_cast<Eigen::Index>(i)) =
        kinematics::local_rotation(model, posture, bones[i]) * Eigen::Vector3d::UnitX();
  }
  return t;
}

double posture_distance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  double sum = 0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const double angle = std::acos(std::clamp(a.col(i).dot(b.col(i)), -1.0, 1.0));
    sum += angle * angle;
  }
  return std::sqrt(sum);
}

double posture_distance(const skeleton::Model& model, const skeleton::Posture& a, const skeleton::Posture& b) {
  const auto all = model.bones();
  const std::vector<skeleton::BoneId> bones(all.begin(), all.end());
  return posture_distance(directing_vectors(model, a, bones), directing_vectors(model, b, bones));
}

}  // namespace zebc::solver
