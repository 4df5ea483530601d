// The posture problem a motion-capture frame poses, as a sign would pose it:
// for each hand in the signing space, its palm site PA(side) placed at the
// person's palm and the palm's directing vector and normal (DIR!palm,
// NRM!palm) along the person's, all fixed targets. The rest of the posture
// (which arm swivel, how much trunk) is the solver's choice, which is what
// the realism benchmark compares with the person's.
#pragma once

#include <array>

#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"
#include "backend/solver/problem.h"

namespace zebc::realism {

class PalmProblem {
 public:
  // Throws std::runtime_error naming a site or bone vector the model lacks.
  explicit PalmProblem(const skeleton::Model& model);

  // `person` holds the frames of the person's posture; the start is the rest
  // posture (an empty Problem::start) and `stream` the problem's random stream.
  solver::Problem build(const kinematics::Data& person, const std::array<bool, 2>& hands, int stream) const;

 private:
  const skeleton::Model& model_;
  std::array<skeleton::SiteId, 2> palm_site_;
  std::array<skeleton::BoneAxes, 2> palm_;
};

}  // namespace zebc::realism
