// A posture problem, independent of the IR: constraints on sites and bone
// vectors of the model, with fixed or live targets, and the posture solving
// starts from (the previous key posture: continuity).
//
// Scores (docs/anatomy.md section 6): Place exp(-|pos - target|) in thesis units;
// OrientAlong (1 + dir . target) / 2; OrientPerp 1 - |dir . target|. The IK
// score of a posture is their product.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"
#include "backend/solver/params.h"

namespace zebc::solver {

using skeleton::Model;
using skeleton::Posture;

// A set of the model's DOFs (a group's movable and stepped ones), sorted
// ascending; the posture and the Jacobians read DOF k at k.index.
using DofList = std::vector<skeleton::DofId>;
// Per model DOF, 1 if it is in a set (the DOFs the subjects own, the trunk's).
using DofMask = skeleton::PerDof<char>;

// What a constraint moves: a site (Place) or a vector fixed in a bone (Orient).
struct Subject {
  skeleton::SiteId site;  // valid for Place
  skeleton::BoneId bone;  // the bone carrying the site or the vector
  Eigen::Vector3d local = Eigen::Vector3d::UnitX();  // the vector, in the bone's frame

  static Subject of_site(const Model& model, skeleton::SiteId site);
  static Subject direction(const skeleton::BoneAxes& v);  // DIR!name
  static Subject normal(const skeleton::BoneAxes& v);     // NRM!name
};

// A point (Place) or a direction (Orient): fixed, a site's position or a
// bone vector (live: read on the current posture, and differentiated, so
// both ends of a contact move), or any expression of the posture (live,
// re-evaluated at every descent iteration and held fixed within one).
struct Target {
  enum class Source : std::uint8_t { fixed, site, bone_vector, expression };
  using Live = std::function<Eigen::Vector3d(const Model&, const kinematics::Data&)>;
  // d(target)/d(posture) of an expression, 3 x dof_count, per degree (as
  // kinematics::site_jacobian), into `out` (already sized): exact in the
  // columns `cols` (the DOFs being solved), the others left unspecified.
  using LiveJacobian = std::function<void(const Model&, const kinematics::Data&, const std::vector<int>& cols,
                                          Eigen::Matrix3Xd& out)>;
  Source source = Source::fixed;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();   // fixed
  skeleton::SiteId site;                             // site
  skeleton::BoneId bone;                             // bone_vector: the bone...
  Eigen::Vector3d local = Eigen::Vector3d::UnitX();  // ...and the unit vector in its frame
  Live live;                                         // expression
  // Optional, for an expression: its Jacobian. With it the descent
  // differentiates the target like a site's (both ends move, and a step that
  // moves the target is judged on a consistent residual); without it the
  // target is held fixed within an iteration.
  LiveJacobian jacobian;
  // The bone the target is rigidly attached to, if any (a site or vector of
  // that bone; declared for an expression). The constraint then only depends
  // on the DOFs below the lowest common ancestor of B and the subject, which
  // lets the solver split a hand's fingers from the arm (subproblems.h). The
  // bones the target reads must all lie at or below B (a thumb pad placed
  // relative to the index tip and the palm: B = the palm).
  skeleton::BoneId rigid_in;
  // Every bone the target reads: their chains are movable and couple groups.
  std::vector<skeleton::BoneId> reads;

  static Target fixed(const Eigen::Vector3d& v);
  static Target site_of(const Model& model, skeleton::SiteId s);    // a site's position
  static Target direction(const skeleton::BoneAxes& v);       // DIR!name
  static Target normal(const skeleton::BoneAxes& v);          // NRM!name
  static Target expression(Live f, std::vector<skeleton::BoneId> reads, skeleton::BoneId rigid_in = {});
  bool is_live() const { return source != Source::fixed; }
  Eigen::Vector3d evaluate(const Model& model, const kinematics::Data& data) const;
};

struct Constraint {
  ConstraintKind kind = ConstraintKind::Place;
  Subject subject;
  Target target;
  std::string label;  // for diagnostics: the source text or a name
};

Constraint place(const Model& model, skeleton::SiteId site, Target target, std::string label = {});
Constraint orient_along(Subject vector, Target direction, std::string label = {});
Constraint orient_perp(Subject vector, Target direction, std::string label = {});

struct Problem {
  std::vector<Constraint> constraints;  // in dependency order (targets first)
  Posture start;   // the previous key posture; empty means the rest posture
  int stream = 0;  // index of this problem in its sequence: its random streams derive from (seed, stream)
};

// The value of one constraint on a posture whose kinematics are in `data`.
struct ConstraintValue {
  double score = 0;
  double residual = 0;  // thesis units for Place, degrees for Orient
};
ConstraintValue evaluate(const Model& model, const kinematics::Data& data, const Constraint& c,
                         const Eigen::Vector3d& target);

// The DOFs the subjects of a problem own: every DOF of an ancestor (or
// self) of a subject's bone, closed under the distributions (per model DOF,
// 1 or 0). A body part that is only read by a target (a reference: `@CHIN`,
// `@SH(w) - @SH(s)`) owns none, so it is held where the posture has it
// (docs/solver.md, "References are held").
DofMask subject_dofs(const Model& model, const Problem& problem);

// The DOFs a problem may move: every DOF of an ancestor (or self) of a
// subject's bone or of a bone a live target reads, closed under the
// distributions (their DOFs move together). Sorted ascending. With `owned`
// (subject_dofs), a target's chains add only the DOFs the subjects own.
DofList movable_dofs(const Model& model, const Problem& problem, const DofMask* owned = nullptr);
// The DOFs one constraint depends on: the same, except that for a target
// rigid in a bone B that is an ancestor of the subject, only the DOFs below
// B count (the constraint is invariant to the rest).
DofList constraint_dofs(const Model& model, const Constraint& c, const DofMask* owned = nullptr);

}  // namespace zebc::solver
