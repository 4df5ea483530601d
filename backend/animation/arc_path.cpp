#include "backend/animation/arc_path.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace zebc::animation {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

ArcPath::ArcPath(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& bulge)
    : from_(from), to_(to) {
  const Eigen::Vector3d mid = 0.5 * (from + to) + bulge;
  const Eigen::Vector3d a = from - mid;
  const Eigen::Vector3d b = to - mid;
  const Eigen::Vector3d n = a.cross(b);
  const double scale = std::max({a.norm(), b.norm(), 1e-12});
  // Collinear (relative to the triangle's size): a straight segment.
  if (n.norm() <= 1e-9 * scale * scale) return;
  straight_ = false;
  // Circumcentre of (from, mid, to), relative to mid.
  centre_ = mid + (a.squaredNorm() * b - b.squaredNorm() * a).cross(n) / (2.0 * n.squaredNorm());
  radial_ = from - centre_;
  // Points in order along a circle form a positively oriented triangle about
  // the axis of travel.
  axis_ = (mid - from).cross(to - from).normalized();
  const Eigen::Vector3d end = to - centre_;
  double sweep = std::atan2(radial_.cross(end).dot(axis_), radial_.dot(end));
  if (sweep <= 0) sweep += 2 * kPi;
  sweep_ = sweep;
}

Eigen::Vector3d ArcPath::point(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  if (straight_) return from_ + s * (to_ - from_);
  if (s == 1.0) return to_;
  return centre_ + Eigen::AngleAxisd(s * sweep_, axis_) * radial_;
}

}  // namespace zebc::animation
