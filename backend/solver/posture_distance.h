// The thesis' distance between two postures (docs/anatomy.md 6.2): the Euclidean
// norm over bones of acos(t1 . t2), t = q_local (1,0,0) q_local* the bone's
// directing vector under its local rotation. In radians. A twist about the
// directing axis does not count (the thesis' definition).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "backend/skeleton/model.h"

namespace zebc::solver {

// The directing vector of each listed bone under `posture` (3 x bones).
Eigen::Matrix3Xd directing_vectors(const skeleton::Model& model, const skeleton::Posture& posture,
                                   const std::vector<skeleton::BoneId>& bones);

double posture_distance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b);

// Over every bone of the model.
double posture_distance(const skeleton::Model& model, const skeleton::Posture& a, const skeleton::Posture& b);

}  // namespace zebc::solver
