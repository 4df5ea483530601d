// The signing space, on our skeleton (docs/evaluation.md, "Against people"):
// where a hand must be for a motion-capture frame to count as signing-like.
// Everything is read from the skeleton's sites and joints at the posture, in
// our world frame (the pelvis' frame: +Y up, +Z forward, +X the signer's
// left). The palm site PA(side) is in the space when it is
//  - in front of the torso: ahead of the plane through the upper-chest site
//    ST normal to the chest's outward normal NRM!thorax;
//  - between the waist and the top of the head: its height is at least the
//    spine root's (the belly bone's joint at the pelvis, the waist line) and
//    at most the crown site CH's;
//  - within reach, short of full stretch: its distance from the shoulder
//    joint (gleno-humeral) at most `reach_fraction` of that distance at the
//    rest posture (arm straight). A stretched arm is at the edge of the
//    space, and there the swivel angle is undefined (shoulder, elbow and
//    wrist aligned).
#pragma once

#include <array>

#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"

namespace zebc::realism {

struct HandPlacement {
  bool in_front = false;     // ahead of the chest's plane
  bool above_waist = false;  // at or above the spine root
  bool below_crown = false;  // at or below the crown site
  bool within_reach = false;
  double reach_fraction = 0;  // distance from the shoulder / the straight arm's
  bool inside() const { return in_front && above_waist && below_crown && within_reach; }
};

class SigningSpace {
 public:
  // Throws std::runtime_error naming a site, bone or vector the model lacks.
  explicit SigningSpace(const skeleton::Model& model, double reach_fraction = 0.95);

  // Side 0 is the left hand, 1 the right; `data` holds the posture's frames.
  HandPlacement place(const kinematics::Data& data, int side) const;
  bool contains(const kinematics::Data& data, int side) const { return place(data, side).inside(); }

  skeleton::SiteId palm_site(int side) const { return palm_[side]; }
  double reach_fraction() const { return reach_fraction_; }

 private:
  const skeleton::Model& model_;
  double reach_fraction_;
  std::array<skeleton::SiteId, 2> palm_;
  std::array<skeleton::BoneId, 2> shoulder_;
  std::array<double, 2> straight_reach_;  // shoulder joint to PA at rest
  skeleton::SiteId chest_, crown_;
  skeleton::BoneId root_;
  skeleton::BoneAxes thorax_;
};

}  // namespace zebc::realism
