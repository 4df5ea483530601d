// Analytic Jacobians with respect to the posture, after forward_kinematics.
// Column k is the derivative per DEGREE of DOF k (the posture's unit); a DOF
// that is not an ancestor of the point's bone has a zero column. `jacobian`
// is resized to 3 x dof_count if needed (no allocation when it already is).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"

namespace zebc::kinematics {

// d(world position of a point rigidly attached to `bone`) / d(posture).
void point_jacobian(const skeleton::Model& model, const Data& data, skeleton::BoneId bone,
                    const Eigen::Vector3d& world_point, Eigen::Matrix3Xd& jacobian);

// d(site position) / d(posture).
void site_jacobian(const skeleton::Model& model, const Data& data, skeleton::SiteId site,
                   Eigen::Matrix3Xd& jacobian);

// d(bone_vector(bone, local)) / d(posture): the derivative of a direction
// fixed in the bone (DIR is local x, NRM local y).
void bone_vector_jacobian(const skeleton::Model& model, const Data& data, skeleton::BoneId bone,
                          const Eigen::Vector3d& local, Eigen::Matrix3Xd& jacobian);

// The same two Jacobians in some columns only: column c of `jacobian`
// (3 x columns, already sized) is DOF k's for column_of[k] == c, the DOFs
// with column_of[k] < 0 are left out. The same values, bit for bit, as the
// full Jacobians' columns (a solver group reads 4 to 50 of the 75 DOFs).
void site_jacobian(const skeleton::Model& model, const Data& data, skeleton::SiteId site,
                   const skeleton::PerDof<int>& column_of, Eigen::Matrix3Xd& jacobian);
void bone_vector_jacobian(const skeleton::Model& model, const Data& data, skeleton::BoneId bone,
                          const Eigen::Vector3d& local, const skeleton::PerDof<int>& column_of, Eigen::Matrix3Xd& jacobian);

}  // namespace zebc::kinematics
