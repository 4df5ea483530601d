#include "backend/animation/posture_interpolation.h"

#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "backend/dependencies/joint_dependencies.h"

namespace zebc::animation {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

using skeleton::Model;
using skeleton::Posture;

// The rotation a bone's DOFs make (its local rotation without q_rest), as
// local_rotation builds it: one turn of sign * angle per DOF, in slice order z, y, x.
Eigen::Quaterniond dof_rotation(const Model& model, const Posture& q, int bone) {
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (int d = model.bone_dof_begin[bone]; d < model.bone_dof_end[bone]; ++d) {
    const skeleton::Dof& dof = model.dofs[static_cast<std::size_t>(d)];
    r = r * Eigen::Quaterniond(Eigen::AngleAxisd(dof.sign * q[d] * kDegree,
                                                 Eigen::Vector3d::Unit(static_cast<int>(dof.axis))));
  }
  return r;
}

// `angle` plus the multiple of 360 that brings it nearest `reference`.
double nearest_turn(double angle, double reference) {
  return angle + 360.0 * std::round((reference - angle) / 360.0);
}

// Writes into q the bone's DOF angles for the rotation r = Rz(g) Ry(b) Rx(a),
// choosing of its two Euler solutions (and their 360-degree turns) the one
// nearest `reference` (the linearly interpolated angles).
void split_dof_rotation(const Model& model, int bone, const Eigen::Quaterniond& r, const Posture& reference,
                        Posture& q) {
  const Eigen::Matrix3d m = r.normalized().toRotationMatrix();
  const double b = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
  const double a = std::atan2(m(2, 1), m(2, 2));
  const double g = std::atan2(m(1, 0), m(0, 0));
  // Axis angles (degrees) about x, y, z for each solution.
  const std::array<std::array<double, 3>, 2> solutions{{
      {a / kDegree, b / kDegree, g / kDegree},
      {(a + kPi) / kDegree, (kPi - b) / kDegree, (g + kPi) / kDegree},
  }};
  const int begin = model.bone_dof_begin[bone], end = model.bone_dof_end[bone];
  int best = 0;
  double best_cost = 0;
  std::array<std::array<double, 3>, 2> angles{};  // per solution, per DOF slot (at most 3 DOFs a bone)
  for (int s = 0; s < 2; ++s) {
    double cost = 0;
    std::array<bool, 3> has_axis{false, false, false};
    for (int d = begin; d < end; ++d) {
      const skeleton::Dof& dof = model.dofs[static_cast<std::size_t>(d)];
      const int axis = static_cast<int>(dof.axis);
      has_axis[static_cast<std::size_t>(axis)] = true;
      const double value = nearest_turn(dof.sign * solutions[s][static_cast<std::size_t>(axis)], reference[d]);
      angles[static_cast<std::size_t>(s)][static_cast<std::size_t>(d - begin)] = value;
      cost += (value - reference[d]) * (value - reference[d]);
    }
    // A turn about an axis the bone cannot turn about: should be about 0.
    for (int axis = 0; axis < 3; ++axis) {
      if (has_axis[static_cast<std::size_t>(axis)]) continue;
      const double missing = nearest_turn(solutions[s][static_cast<std::size_t>(axis)], 0.0);
      cost += missing * missing;
    }
    if (s == 0 || cost < best_cost) {
      best = s;
      best_cost = cost;
    }
  }
  for (int d = begin; d < end; ++d) q[d] = angles[static_cast<std::size_t>(best)][static_cast<std::size_t>(d - begin)];
}

}  // namespace

Posture interpolate_posture(const Model& model, const Posture& from, const Posture& to, double s) {
  s = std::clamp(s, 0.0, 1.0);
  Posture linear = from + s * (to - from);
  if (s == 0.0) return from;
  if (s == 1.0) return to;
  Posture q = linear;
  for (int bone = 0; bone < model.bone_count(); ++bone) {
    const int begin = model.bone_dof_begin[bone], end = model.bone_dof_end[bone];
    if (begin == end) continue;
    bool shorter_is_wrong = false;
    for (int d = begin; d < end; ++d) shorter_is_wrong |= std::abs(to[d] - from[d]) >= 180.0;
    if (shorter_is_wrong) continue;  // keeps the linear angles
    const Eigen::Quaterniond r = dof_rotation(model, from, bone).slerp(s, dof_rotation(model, to, bone));
    split_dof_rotation(model, bone, r, linear, q);
  }
  dependencies::apply_all_dependencies(model, q);
  return q;
}

}  // namespace zebc::animation
