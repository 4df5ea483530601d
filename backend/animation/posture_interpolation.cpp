#include "backend/animation/posture_interpolation.h"

#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "backend/animation/euler_zyx.h"
#include "backend/dependencies/joint_dependencies.h"

namespace zebc::animation {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

using skeleton::Model;
using skeleton::Posture;

// The rotation a bone's DOFs make (its local rotation without q_rest), as
// local_rotation builds it: one turn of sign * angle per DOF, in slice order z, y, x.
Eigen::Quaterniond dof_rotation(const Model& model, const Posture& q, skeleton::BoneId bone) {
  Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
  for (skeleton::DofId d : model.bone_dofs[bone]) {
    const skeleton::Dof& dof = model.dofs[d];
    r = r * Eigen::Quaterniond(Eigen::AngleAxisd(dof.sign * q[d.index] * kDegree,
                                                 Eigen::Vector3d::Unit(static_cast<int>(dof.axis))));
  }
  return r;
}

// Writes into q the bone's DOF angles for the rotation r = Rz(g) Ry(b) Rx(a),
// choosing of its two Euler solutions (and their 360-degree turns) the one
// nearest `reference` (the linearly interpolated angles).
void split_dof_rotation(const Model& model, skeleton::BoneId bone, const Eigen::Quaterniond& r,
                        const Posture& reference, Posture& q) {
  const skeleton::DofRange dofs = model.bone_dofs[bone];
  // The twist hint for gimbal lock: the reference's turn about x, if the bone has one.
  double x_hint = 0;
  for (skeleton::DofId d : dofs) {
    const skeleton::Dof& dof = model.dofs[d];
    if (dof.axis == skeleton::Axis::x) x_hint = dof.sign * reference[d.index];
  }
  const std::array<Eigen::Vector3d, 2> solutions = zyx_solutions(r, x_hint);  // about x, y, z
  int best = 0;
  double best_cost = 0;
  std::array<std::array<double, 3>, 2> angles{};  // per solution, per DOF slot (at most 3 DOFs a bone)
  for (int s = 0; s < 2; ++s) {
    double cost = 0;
    std::array<bool, 3> has_axis{false, false, false};
    for (std::uint32_t slot = 0; slot < dofs.size(); ++slot) {
      const skeleton::DofId d = dofs[slot];
      const skeleton::Dof& dof = model.dofs[d];
      const int axis = static_cast<int>(dof.axis);
      has_axis[static_cast<std::size_t>(axis)] = true;
      const double value = nearest_turn(dof.sign * solutions[static_cast<std::size_t>(s)][axis], reference[d.index]);
      angles[static_cast<std::size_t>(s)][slot] = value;
      cost += (value - reference[d.index]) * (value - reference[d.index]);
    }
    // A turn about an axis the bone cannot turn about: should be about 0.
    for (int axis = 0; axis < 3; ++axis) {
      if (has_axis[static_cast<std::size_t>(axis)]) continue;
      const double missing = nearest_turn(solutions[static_cast<std::size_t>(s)][axis], 0.0);
      cost += missing * missing;
    }
    if (s == 0 || cost < best_cost) {
      best = s;
      best_cost = cost;
    }
  }
  for (std::uint32_t slot = 0; slot < dofs.size(); ++slot) q[dofs[slot].index] = angles[static_cast<std::size_t>(best)][slot];
}

// Slerp's DOF angles for `bone` at progress s, written into q (nearest `linear`).
void slerp_bone(const Model& model, skeleton::BoneId bone, const Posture& from, const Posture& to, double s, const Posture& linear,
                Posture& q) {
  const Eigen::Quaterniond r = dof_rotation(model, from, bone).slerp(s, dof_rotation(model, to, bone));
  split_dof_rotation(model, bone, r, linear, q);
}

// Whether slerp describes this bone's movement: no DOF moves by 180 degrees
// or more, and half way slerp's angles stay within kSlerpAgreementDeg of the
// linear ones (near gimbal lock, Euler angles of a slerp swing fast; the
// decision is per transition, so a bone never switches mid-way).
constexpr double kSlerpAgreementDeg = 15.0;
bool slerp_suits(const Model& model, skeleton::BoneId bone, const Posture& from, const Posture& to) {
  const skeleton::DofRange dofs = model.bone_dofs[bone];
  for (skeleton::DofId d : dofs) {
    if (std::abs(to[d.index] - from[d.index]) >= 180.0) return false;
  }
  for (double s : {0.25, 0.5, 0.75}) {
    const Posture linear = from + s * (to - from);
    Posture q = linear;
    slerp_bone(model, bone, from, to, s, linear, q);
    for (skeleton::DofId d : dofs) {
      if (std::abs(q[d.index] - linear[d.index]) > kSlerpAgreementDeg) return false;
    }
  }
  return true;
}

}  // namespace

Posture interpolate_posture(const Model& model, const Posture& from, const Posture& to, double s) {
  s = std::clamp(s, 0.0, 1.0);
  if (s == 0.0) return from;
  if (s == 1.0) return to;
  const Posture linear = from + s * (to - from);
  Posture q = linear;
  for (skeleton::BoneId bone : model.bones()) {
    if (model.bone_dofs[bone].empty()) continue;
    if (slerp_suits(model, bone, from, to)) slerp_bone(model, bone, from, to, s, linear, q);
  }
  dependencies::apply_all_dependencies(model, q);
  return q;
}

}  // namespace zebc::animation
