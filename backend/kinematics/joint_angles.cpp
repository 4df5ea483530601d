#include "backend/kinematics/joint_angles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace zebc::kinematics {
namespace {
constexpr double kPi = std::numbers::pi;
double wrap(double a) { return std::remainder(a, 2 * kPi); }  // to [-pi, pi]
}  // namespace

void dofs_from_local_rotation(const skeleton::Model& model, skeleton::BoneId bone,
                              const Eigen::Quaterniond& local, skeleton::Posture& posture) {
  const Eigen::Matrix3d r = (model.bone_rest[bone].conjugate() * local).normalized().toRotationMatrix();
  // R = Rz(a) Ry(b) Rx(c) has two solutions, (a, b, c) and
  // (a + pi, pi - b, c + pi); keep the one the bone can take: no angle about
  // an axis it has no DOF for, then the least range violation.
  const double b = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double a = std::atan2(r(1, 0), r(0, 0));
  const double c = std::atan2(r(2, 1), r(2, 2));
  const double solutions[2][3] = {{c, b, a}, {wrap(c + kPi), wrap(kPi - b), wrap(a + kPi)}};  // x, y, z
  const skeleton::DofRange dofs = model.bone_dofs[bone];
  auto cost = [&](const double* angles) {
    double dropped = 0, violation = 0;
    for (int axis = 0; axis < 3; ++axis) {
      bool has = false;
      for (skeleton::DofId k : dofs) {
        const skeleton::Dof& dof = model.dofs[k];
        if (static_cast<int>(dof.axis) != axis) continue;
        has = true;
        const double deg = dof.sign * angles[axis] * 180.0 / kPi;
        violation += std::max({0.0, dof.min_deg - deg, deg - dof.max_deg});
      }
      if (!has) dropped += std::abs(angles[axis]) * 180.0 / kPi;
    }
    return 1e3 * dropped + violation;
  };
  const double* best = cost(solutions[1]) < cost(solutions[0]) ? solutions[1] : solutions[0];
  for (skeleton::DofId k : dofs) {
    const skeleton::Dof& dof = model.dofs[k];
    posture[k.index] = dof.sign * best[static_cast<int>(dof.axis)] * 180.0 / kPi;
  }
}

}  // namespace zebc::kinematics
