// The path of an `Arc S : B` (docs/language.md section 4): the circular arc from
// `from` (S in the previous key posture) to `to` (S in the next one) through
// the point `(from + to) / 2 + bulge`. A bulge of zero, or one along the
// chord, makes the three points collinear: the path is then the straight
// segment. Progress s in [0, 1] is proportional to the angle swept about the
// circle's centre, so the site moves at constant speed along the arc (before
// easing).
#pragma once

#include <Eigen/Core>

namespace zebc::animation {

class ArcPath {
 public:
  ArcPath(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& bulge);

  Eigen::Vector3d point(double s) const;  // s clamped to [0, 1]
  bool straight() const { return straight_; }

 private:
  Eigen::Vector3d from_, to_;
  bool straight_ = true;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d radial_ = Eigen::Vector3d::Zero();  // from - centre
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();   // unit normal: from -> mid -> to turns positively about it
  double sweep_ = 0;                                  // radians, in (0, 2 pi)
};

}  // namespace zebc::animation
