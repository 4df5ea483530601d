// Forward kinematics (Eigen quaternions): from the posture in `data` to every
// joint's world frame, then sites and bone vectors read from those frames.
// Free functions over (model, data), Pinocchio style; the hot path of the
// solver, so they allocate nothing.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "backend/kinematics/data.h"
#include "backend/skeleton/model.h"

namespace zebc::kinematics {

using skeleton::BoneId;
using skeleton::Model;
using skeleton::SiteId;

// The local rotation of `bone` under `posture`: q_rest * qZ * qY * qX.
Eigen::Quaterniond local_rotation(const Model& model, const Posture& posture, BoneId bone);

// Fills data.joint_rotation / joint_position / dof_axis from data.posture.
void forward_kinematics(const Model& model, Data& data);
// Same, after copying `posture` into data.posture; throws std::invalid_argument
// if the posture's size or the data do not match the model. Incremental: only
// the bones whose DOFs differ from the posture of the previous call on `data`
// (data.computed), and the bones below them, are recomputed, with the same
// arithmetic, so the frames are bit for bit those of a full pass. (The
// solver's candidates move one group's DOFs: a hand's fingers are 4 bones
// of 70.)
void forward_kinematics(const Model& model, Data& data, const Posture& posture);
// Same, computing only the bones with `bones[b] != 0` (a set closed under
// parents: a bone's ancestors are in it): the frames a solver group reads.
// A bone left out that should have changed is marked stale (recomputed by
// the next call that asks for it) and its frame is poisoned with NaN, so
// that reading it cannot pass unnoticed. An empty `bones` means all.
// (An arm stage's candidates move the arm: its hands' 30 finger bones
// follow, and no constraint of the stage reads them.)
void forward_kinematics(const Model& model, Data& data, const Posture& posture, const skeleton::PerBone<char>& bones);

// These read the frames of the last forward_kinematics call.
Eigen::Vector3d joint_position(const Data& data, BoneId bone);
Eigen::Quaterniond joint_rotation(const Data& data, BoneId bone);
// World position of the bone's end (joint + length along local x).
Eigen::Vector3d bone_end(const Model& model, const Data& data, BoneId bone);
Eigen::Vector3d site_position(const Model& model, const Data& data, SiteId site);
// A vector fixed in the bone's local frame, in world coordinates.
Eigen::Vector3d bone_vector(const Data& data, BoneId bone, const Eigen::Vector3d& local);
// DIR: the bone's directing axis (local x). NRM: its normal (local y).
Eigen::Vector3d bone_direction(const Data& data, BoneId bone);
Eigen::Vector3d bone_normal(const Data& data, BoneId bone);
// The language's DIR!name / NRM!name (a vocabulary entry, see find_bone_vector).
Eigen::Vector3d bone_direction(const Data& data, const skeleton::BoneAxes& ref);
Eigen::Vector3d bone_normal(const Data& data, const skeleton::BoneAxes& ref);

}  // namespace zebc::kinematics
