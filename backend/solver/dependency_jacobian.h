// The chain rule through the distributive dependencies (docs/anatomy.md 2.3): a
// descent step moves only the "conscious" DOF of each distribution (the PIP
// of a finger, the gleno-humeral angles of the shoulder complex, the lower
// spine segment), and the others follow when the dependencies are re-applied.
// So the columns the step uses are the total derivatives along that
// redistribution, and the dependent DOFs get no column of their own.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "backend/skeleton/model.h"

namespace zebc::solver {

// The DOFs a step moves directly: `movable` minus the dependent DOFs of the
// distributions (ratio targets, the clavicle of the shoulder complex, the
// upper segments of a weighted distribution).
std::vector<skeleton::DofId> stepped_dofs(const skeleton::Model& model, const std::vector<skeleton::DofId>& movable);

// Rewrites the columns of `jacobian` (rows x dof_count, any units) into the
// total derivatives along the distributions, at `posture`: every
// distribution, or only those listed (the others' columns are then left as
// they are). With `column_of`, the matrix
// holds only some DOFs' columns: DOF k's is column column_of[k] (every DOF of
// the distributions applied must have one).
void apply_distribution_chain_rule(const skeleton::Model& model, const skeleton::Posture& posture,
                                   Eigen::MatrixXd& jacobian,
                                   const std::vector<skeleton::DistributionId>* only = nullptr,
                                   const skeleton::PerDof<int>* column_of = nullptr);

// The distributions that hold one of `dofs`.
std::vector<skeleton::DistributionId> distributions_moving(const skeleton::Model& model, const std::vector<skeleton::DofId>& dofs);

}  // namespace zebc::solver
