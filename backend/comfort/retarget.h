// Retargeting the CC_Base takes to our skeleton's DOFs (docs/comfort.md has
// the mapping joint by joint).
//
// Only world orientations of the rig's main bones are read (hip, waist,
// spine01, spine02, upper arm, forearm, hand): the twist bones, which carry
// part of the axial rotation for skinning, are ignored, their twist being
// already in the main bones' orientations. The rest-pose difference (the
// rig's own bone frames and T-pose against our frames and arms-hanging rest)
// is removed by a calibration on a T-pose frame: there, each rig bone is
// taken to have the world orientation of our bone in our T-pose (rest pose
// with each arm turned 90 degrees about the forward axis, palms down), which
// fixes one constant rotation per bone.
//
// Per frame: each spine segment's three DOFs, then per side the shoulder
// complex (the CC clavicle is constant in the takes, so the humerus'
// orientation relative to the thorax holds the whole complex: the totals
// (antepulsion, elevation) whose Badler split into clavicle and
// gleno-humeral angles reproduces it are solved for, with the axial
// rotation), then elbow flexion and pronosupination with the wrist (the
// hand's twist about the forearm is pronosupination: our wrist cannot twist).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "backend/bvh/bvh.h"
#include "backend/bvh/kinematics.h"
#include "backend/comfort/cc_rig.h"
#include "backend/skeleton/model.h"

namespace zebc::comfort {

// The thesis' random variables (Tableau 6) as DOFs of our skeleton.
struct ComfortVariable {
  std::string dof;       // "belly.rotation"
  std::string variable;  // "CMF_x^belly"
};
const std::vector<ComfortVariable>& comfort_variables();  // the 23, in the thesis' order

// The skeleton's bones and DOFs the retargeting writes.
struct RetargetTargets {
  skeleton::BoneId belly, waist, thorax;
  std::array<skeleton::BoneId, 2> clavicle, shoulder, elbow, wrist;
  std::array<skeleton::DofId, 2> clavicle_elevation, clavicle_antepulsion;
  std::array<skeleton::DofId, 2> shoulder_elevation, shoulder_antepulsion, shoulder_rotation;
  std::array<skeleton::DofId, 2> elbow_flexion, elbow_pronosupination, wrist_flexion, wrist_deviation;
};

// Throws std::runtime_error naming a bone or DOF the model lacks.
RetargetTargets find_targets(const skeleton::Model& model);

// Our T-pose: rest, with each arm turned rigidly 90 degrees about the
// forward axis (the shoulder complex solved for it, elbows and wrists at 0).
skeleton::Posture t_pose(const skeleton::Model& model, const RetargetTargets& targets);

struct RetargetStats {
  std::size_t frames = 0;
  std::size_t unconverged = 0;      // frames where some fit left a residual above 1e-7 rad
  double elbow_residual_sum = 0;    // degrees: how far the rig's forearm leaves our elbow's hinge plane
  double max_elbow_residual = 0;
};
// Accumulates `part` (another take's frames) into `total`.
void add_stats(RetargetStats& total, const RetargetStats& part);

class Retargeter {
 public:
  // `t_pose_frame` of `doc` must be a T-pose of the rig (see is_t_pose).
  Retargeter(const skeleton::Model& model, const bvh::Bvh& doc, const CcRig& rig, std::size_t t_pose_frame);

  // Our posture for one frame of a take with the same rig. `posture` is both
  // the seed (pass the previous frame's result: motion is continuous) and the
  // result; DOFs outside the comfort domain are left as they are.
  void retarget(const CcRig& rig, const bvh::Pose& pose, skeleton::Posture& posture, RetargetStats& stats) const;

  // The rig's elbow is a hinge whose axis the T-pose alone does not show
  // (the takes' T-pose has the forearm pronated by some 30 degrees): given
  // that axis in our humerus frame as calibrated (see HingeEstimate), turns
  // the humerus calibration about the humerus so that the axis becomes our
  // elbow flexion axis. Returns the correction applied, in degrees.
  double align_elbow_hinge(int side, const Eigen::Vector3d& hinge_in_humerus);

  // Our forearm's directing axis in our humerus frame, as the rig's bones
  // carry them under the current calibration.
  Eigen::Vector3d forearm_in_humerus(const CcRig& rig, const bvh::Pose& pose, int side) const;

  const RetargetTargets& targets() const { return targets_; }

 private:
  Eigen::Quaterniond world(const bvh::Pose& pose, bvh::JointId j, const Eigen::Quaterniond& calibration) const;
  Eigen::Quaterniond retarget_spine(const CcRig& rig, const bvh::Pose& pose, skeleton::Posture& posture,
                                    skeleton::Posture& scratch, bool& converged) const;
  void retarget_shoulder(int side, const Eigen::Quaterniond& thorax, const Eigen::Quaterniond& humerus,
                         skeleton::Posture& posture, skeleton::Posture& scratch, bool& converged) const;
  void retarget_elbow_wrist(int side, const Eigen::Quaterniond& humerus, const Eigen::Quaterniond& forearm,
                            const Eigen::Quaterniond& hand, skeleton::Posture& posture, skeleton::Posture& scratch,
                            RetargetStats& stats, bool& converged) const;

  const skeleton::Model& model_;
  RetargetTargets targets_;
  // Per rig bone: our bone's world orientation = rig bone's * this.
  Eigen::Quaterniond hip_, belly_, waist_, thorax_;
  std::array<Eigen::Quaterniond, 2> shoulder_, elbow_, wrist_;
};

// Estimates the rig's elbow hinge axis (per side, in our humerus frame as
// calibrated) from the forearm directions: the sum over frames of
// d_T x d_f, d_T being the direction at the straight-armed T-pose and d_f a
// frame's. The forearm's own twist does not enter.
class HingeEstimate {
 public:
  HingeEstimate(const Retargeter& retargeter, const CcRig& rig, const bvh::Pose& t_pose);
  void add(const CcRig& rig, const bvh::Pose& pose);
  Eigen::Vector3d axis(int side) const { return sum_[side].normalized(); }
  double weight(int side) const { return sum_[side].norm(); }

 private:
  const Retargeter& retargeter_;
  std::array<Eigen::Vector3d, 2> straight_;
  std::array<Eigen::Vector3d, 2> sum_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

// Our bone's orientation relative to `ancestor` (the product of local
// rotations below it down to `bone`).
Eigen::Quaterniond chain_rotation(const skeleton::Model& model, const skeleton::Posture& posture,
                                  skeleton::BoneId ancestor, skeleton::BoneId bone);

}  // namespace zebc::comfort
