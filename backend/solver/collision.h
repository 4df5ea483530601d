// Body collisions (issue 6; the thesis had none: its [ARBRE] has a hand
// passing through the other forearm). The body is a set of capsules (a
// segment swept by a sphere) on the bones: the torso, the neck and head, each
// upper arm, forearm and hand. A posture in which a hand or an arm passes
// into the body or into the other arm has a penetration depth; the solver
// penalises it when ranking explored candidates and when selecting among the
// refined ones (solve.cpp), and reports it in the Solution.
//
// Contacts the description asks for are not collisions: a Place whose target
// lies on the body (within kContactTolerance of a capsule's surface, e.g.
// `Place @H_BACK(w) at @EL(s)`) lets the capsules around its site touch the
// capsules around its target.
//
// The capsules are derived from the model (bone names of the thesis signer,
// docs/solver.md "Collisions" gives the radii and their sources); a skeleton
// without those bones simply has fewer capsules (none for the KDL arm).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"
#include "backend/solver/problem.h"

namespace zebc::solver {

// A capsule: the segment from `a` to `b` (points in the bone's local frame)
// swept by a sphere of `radius` (thesis units); `part` indexes
// CapsuleSet::parts ("torso", "head", "hand(r)"...).
struct Capsule {
  int part = 0;
  skeleton::BoneId bone;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0;
};

struct CapsuleSet {
  std::vector<std::string> parts;
  std::vector<Capsule> capsules;
  // The pairs of parts that must not interpenetrate, part indices a < b.
  std::vector<std::pair<int, int>> checked;
  // Per bone: whether moving it moves a capsule (it is an ancestor or self
  // of a capsule's bone). A group that moves none of them cannot collide.
  skeleton::PerBone<char> moves_capsule;

  bool empty() const { return capsules.empty(); }
  int part(std::string_view name) const;  // -1 when unknown
};

// The thesis signer's capsules (docs/solver.md, "Collisions").
CapsuleSet capsules_from_model(const skeleton::Model& model);

// How far a Place's target may lie from a capsule's surface and still be a
// contact on that part (thesis units; 2.1 cm).
inline constexpr double kContactTolerance = 0.3;

// Soft tissue: two parts overlapping by less than this are touching, not
// colliding (the capsules are a crude skin, and flesh gives way: a forearm
// resting on the other arm presses a few millimetres into it).
inline constexpr double kSoftTissueCm = 0.5;

// The capsules' own error (cm, beyond kSoftTissueCm, summed over the part
// pairs): an overlap this shallow says nothing the crude skin can vouch for.
// It is not reported as a collision (Z0606), and it does not make the trunk
// bend: a posture of the arms alone that goes no deeper is clear of the body.
inline constexpr double kCapsuleErrorCm = 1.0;

struct PartPenetration {
  int a = 0, b = 0;    // part indices
  double depth = 0;    // thesis units: the deepest overlap of their capsules, less kSoftTissueCm
};

struct Penetration {
  double total = 0;  // sum over the part pairs of their depth (units)
  std::vector<PartPenetration> pairs;  // the pairs that overlap, in CapsuleSet::checked order
};

// The distance between segments [p0, p1] and [q0, q1].
double segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                        const Eigen::Vector3d& q1);

// The overlaps at the posture in `data` (after forward_kinematics), except
// the pairs the contacts of `constraints` ask for (their Place targets are
// evaluated on `data`).
Penetration penetration(const CapsuleSet& set, const skeleton::Model& model, const kinematics::Data& data,
                        const std::vector<const Constraint*>& constraints);

// True when moving `dofs` can change a penetration.
bool moves_capsules(const CapsuleSet& set, const skeleton::Model& model, const DofList& dofs);

}  // namespace zebc::solver
