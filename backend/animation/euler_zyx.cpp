#include "backend/animation/euler_zyx.h"

#include <cmath>

namespace zebc::animation {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// Given x, the rest R * Rx(-x) is Rz(z) * Ry(y) = [[cz cy, -sz, cz sy], [sz cy, cz, sz sy], [-sy, 0, cy]].
Eigen::Vector3d with_x(const Eigen::Matrix3d& m, double x) {
  const Eigen::Matrix3d rest = m * Eigen::AngleAxisd(-x, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double z = std::atan2(-rest(0, 1), rest(1, 1));
  const double y = std::atan2(-rest(2, 0), rest(2, 2));
  return Eigen::Vector3d(x, y, z) / kDegree;
}
}  // namespace

std::array<Eigen::Vector3d, 2> zyx_solutions(const Eigen::Quaterniond& r, double x_hint_deg) {
  const Eigen::Matrix3d m = r.normalized().toRotationMatrix();
  // m(2,1) = cy sx, m(2,2) = cy cx: x is defined unless cos y vanishes.
  const double cy = std::hypot(m(2, 1), m(2, 2));
  const double x = cy > 1e-9 ? std::atan2(m(2, 1), m(2, 2)) : x_hint_deg * kDegree;
  return {with_x(m, x), with_x(m, x + kPi)};
}

double nearest_turn(double angle, double reference) {
  return angle + 360.0 * std::round((reference - angle) / 360.0);
}

}  // namespace zebc::animation
