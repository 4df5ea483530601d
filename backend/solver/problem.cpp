#include "backend/solver/problem.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "backend/kinematics/forward_kinematics.h"

namespace zebc::solver {
namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// DOFs of `bone` and its ancestors, stopping above `stop` (exclusive) if valid.
void add_chain(const Model& model, skeleton::BoneId bone, skeleton::BoneId stop, DofList& out) {
  for (skeleton::BoneId b = bone; b.valid() && b != stop; b = model.parent(b)) {
    for (skeleton::DofId k : model.bone_dofs[b]) out.push_back(k);
  }
}

// The DOFs of a target's chain, less those no subject owns (a reference
// is held: it moves only with what the constraints move).
void add_read_chain(const Model& model, skeleton::BoneId bone, skeleton::BoneId stop, const DofMask* owned,
                    DofList& out) {
  const std::size_t begin = out.size();
  add_chain(model, bone, stop, out);
  if (!owned) return;
  out.erase(std::remove_if(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end(),
                           [&](skeleton::DofId k) { return !(*owned)[k]; }),
            out.end());
}

void close_under_distributions(const Model& model, DofList& dofs) {
  DofMask in(model.dofs.size(), 0);
  for (skeleton::DofId k : dofs) in[k] = 1;
  for (skeleton::DofId k : DofList(dofs)) {
    for (skeleton::DistributionId d : model.distributions_of[k]) {
      for (skeleton::DofId o : model.distributions[d].dofs) {
        if (!in[o]) {
          in[o] = 1;
          dofs.push_back(o);
        }
      }
    }
  }
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
}
}  // namespace

Subject Subject::of_site(const Model& model, skeleton::SiteId site) {
  Subject s;
  s.site = site;
  s.bone = model.site(site).bone;
  s.local = model.site(site).offset;
  return s;
}
Subject Subject::direction(const skeleton::BoneAxes& v) {
  Subject s;
  s.bone = v.bone;
  s.local = v.dir.normalized();
  return s;
}
Subject Subject::normal(const skeleton::BoneAxes& v) {
  Subject s;
  s.bone = v.bone;
  s.local = v.nrm.normalized();
  return s;
}

Target Target::fixed(const Eigen::Vector3d& v) {
  Target t;
  t.value = v;
  return t;
}
Target Target::site_of(const Model& model, skeleton::SiteId s) {
  Target t;
  t.source = Source::site;
  t.site = s;
  t.rigid_in = model.site(s).bone;
  t.reads = {t.rigid_in};
  return t;
}
Target Target::direction(const skeleton::BoneAxes& v) {
  Target t;
  t.source = Source::bone_vector;
  t.bone = t.rigid_in = v.bone;
  t.local = v.dir.normalized();
  t.reads = {v.bone};
  return t;
}
Target Target::normal(const skeleton::BoneAxes& v) {
  Target t = direction(v);
  t.local = v.nrm.normalized();
  return t;
}
Target Target::expression(Live f, std::vector<skeleton::BoneId> reads, skeleton::BoneId rigid_in) {
  Target t;
  t.source = Source::expression;
  t.live = std::move(f);
  t.reads = std::move(reads);
  t.rigid_in = rigid_in;
  return t;
}

Eigen::Vector3d Target::evaluate(const Model& model, const kinematics::Data& data) const {
  switch (source) {
    case Source::fixed: return value;
    case Source::site: return kinematics::site_position(model, data, site);
    case Source::bone_vector: return kinematics::bone_vector(data, bone, local);
    case Source::expression: return live(model, data);
  }
  return value;
}

Constraint place(const Model& model, skeleton::SiteId site, Target target, std::string label) {
  return {ConstraintKind::Place, Subject::of_site(model, site), std::move(target), std::move(label)};
}
Constraint orient_along(Subject vector, Target direction, std::string label) {
  return {ConstraintKind::OrientAlong, std::move(vector), std::move(direction), std::move(label)};
}
Constraint orient_perp(Subject vector, Target direction, std::string label) {
  return {ConstraintKind::OrientPerp, std::move(vector), std::move(direction), std::move(label)};
}

ConstraintValue evaluate(const Model& model, const kinematics::Data& data, const Constraint& c,
                         const Eigen::Vector3d& target) {
  ConstraintValue v;
  if (c.kind == ConstraintKind::Place) {
    const double d = (kinematics::site_position(model, data, c.subject.site) - target).norm();
    v.score = std::exp(-d);
    v.residual = d;
    return v;
  }
  const Eigen::Vector3d dir = kinematics::bone_vector(data, c.subject.bone, c.subject.local);
  const double n = target.norm();
  const double cosine = n > 0 ? std::clamp(dir.dot(target) / n, -1.0, 1.0) : 0.0;
  if (c.kind == ConstraintKind::OrientAlong) {
    v.score = 0.5 * (1 + cosine);
    // atan2 of |cross| and dot is exact near 0, where acos loses digits.
    v.residual = std::atan2(dir.cross(target).norm(), dir.dot(target)) * kDegPerRad;
  } else {
    v.score = 1 - std::abs(cosine);
    v.residual = std::abs(90.0 - std::atan2(dir.cross(target).norm(), dir.dot(target)) * kDegPerRad);
  }
  return v;
}

DofList constraint_dofs(const Model& model, const Constraint& c, const DofMask* owned) {
  DofList dofs;
  skeleton::BoneId stop;
  if (c.target.is_live() && c.target.rigid_in.valid()) {
    // The subject and a target rigid in B both move rigidly with their
    // lowest common ancestor A (B itself when B carries the subject; the
    // palm for a thumb pad placed on the index pad): the constraint is
    // invariant to A's own and its ancestors' DOFs.
    stop = c.target.rigid_in;
    while (stop.valid() && !skeleton::is_ancestor_or_self(model, stop, c.subject.bone)) stop = model.parent(stop);
  }
  add_chain(model, c.subject.bone, stop, dofs);
  if (c.target.is_live()) {
    for (skeleton::BoneId b : c.target.reads) add_read_chain(model, b, stop, owned, dofs);
  }
  close_under_distributions(model, dofs);
  return dofs;
}

DofMask subject_dofs(const Model& model, const Problem& problem) {
  DofList dofs;
  for (const Constraint& c : problem.constraints) add_chain(model, c.subject.bone, skeleton::BoneId(), dofs);
  close_under_distributions(model, dofs);
  DofMask owned(model.dofs.size(), 0);
  for (skeleton::DofId k : dofs) owned[k] = 1;
  return owned;
}

DofList movable_dofs(const Model& model, const Problem& problem, const DofMask* owned) {
  DofList dofs;
  for (const Constraint& c : problem.constraints) {
    add_chain(model, c.subject.bone, skeleton::BoneId(), dofs);
    if (c.target.is_live()) {
      for (skeleton::BoneId b : c.target.reads) add_read_chain(model, b, skeleton::BoneId(), owned, dofs);
    }
  }
  close_under_distributions(model, dofs);
  return dofs;
}

}  // namespace zebc::solver
