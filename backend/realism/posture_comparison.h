// A solved posture against the person's (docs/evaluation.md, "Against
// people"): per arm whose hand was placed, where the elbow went and how the
// arm's plane swivelled; for the trunk, how far the thorax leans apart.
#pragma once

#include <array>
#include <optional>

#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"

namespace zebc::realism {

struct ArmComparison {
  double elbow_cm = 0;           // distance between the two elbow joints
  double person_swivel_deg = 0;  // outward_swivel_deg (positive: elbow away from the body)
  double solved_swivel_deg = 0;
  double swivel_error_deg = 0;   // solved - person, wrapped: positive, the solver's elbow further out
};

struct PostureComparison {
  std::array<std::optional<ArmComparison>, 2> arms;  // left, right: the placed hands
  double trunk_deg = 0;             // angle between the two DIR!thorax
  double person_trunk_tilt_deg = 0;  // DIR!thorax against the vertical
  double solved_trunk_tilt_deg = 0;
};

class PostureComparer {
 public:
  // Throws std::runtime_error naming a bone or vector the model lacks.
  explicit PostureComparer(const skeleton::Model& model);

  // `person` and `solved` hold the two postures' frames; `arms` says which to compare.
  PostureComparison compare(const kinematics::Data& person, const kinematics::Data& solved,
                            const std::array<bool, 2>& arms) const;

 private:
  ArmComparison compare_arm(const kinematics::Data& person, const kinematics::Data& solved, int side) const;

  double unit_cm_;
  std::array<skeleton::BoneId, 2> shoulder_, elbow_, wrist_;
  skeleton::BoneAxes thorax_;
};

}  // namespace zebc::realism
