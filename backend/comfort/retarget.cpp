#include "backend/comfort/retarget.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "backend/comfort/least_squares.h"
#include "backend/dependencies/shoulder_complex.h"
#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::comfort {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using skeleton::BoneId;
using skeleton::DofId;
using skeleton::Model;
using skeleton::Posture;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
const char* kSide[2] = {"l", "r"};

// The rotation taking `model` to `target`, as an angle-axis vector (radians).
Vector3d rotation_error(const Quaterniond& model, const Quaterniond& target) {
  Quaterniond d = model.conjugate() * target;
  if (d.w() < 0) d.coeffs() = -d.coeffs();
  const double s = d.vec().norm();
  if (s < 1e-15) return 2.0 * d.vec();
  return (2.0 * std::atan2(s, d.w()) / s) * d.vec();
}

double wrap_degrees(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

// How far a value lies outside its DOF's simple range, in degrees.
double range_excess(const Model& m, DofId dof, double value) {
  const skeleton::Dof& d = m.dof(dof);
  return std::max({0.0, d.min_deg - value, value - d.max_deg});
}

BoneId bone(const Model& m, const std::string& name) {
  auto b = skeleton::find_bone(m, name);
  if (!b) throw std::runtime_error(fmt::format("the skeleton has no bone `{}` (needed by the comfort retargeting)", name));
  return *b;
}
DofId dof(const Model& m, const std::string& name) {
  auto d = skeleton::find_dof(m, name);
  if (!d) throw std::runtime_error(fmt::format("the skeleton has no DOF `{}` (needed by the comfort retargeting)", name));
  return *d;
}

// Picks, among candidate fits, the converged one with the least range
// excess, then the smaller residual; ties keep the earlier candidate (the
// seed from the previous frame: motion is continuous).
template <class Fit>
const Fit& best(const std::vector<Fit>& fits) {
  const Fit* pick = &fits.front();
  for (const auto& f : fits) {
    if (f.converged != pick->converged) {
      if (f.converged) pick = &f;
    } else if (std::abs(f.excess - pick->excess) > 1e-6) {
      if (f.excess < pick->excess) pick = &f;
    } else if (f.residual + 1e-9 < pick->residual) {
      pick = &f;
    }
  }
  return *pick;
}

// For fits that rarely reach zero (the elbow): the smallest residual, then
// the least range excess.
template <class Fit>
const Fit& closest(const std::vector<Fit>& fits) {
  const Fit* pick = &fits.front();
  for (const auto& f : fits) {
    if (f.residual + 1e-7 < pick->residual) pick = &f;
    else if (std::abs(f.residual - pick->residual) <= 1e-7 && f.excess + 1e-6 < pick->excess) pick = &f;
  }
  return *pick;
}

struct Fit3 {
  Eigen::Vector3d x;
  double residual = 0, excess = 0;
  bool converged = false;
};

// The three DOFs of a spine segment whose local rotation is `target`.
Fit3 fit_segment(const Model& m, Posture& scratch, BoneId b, const Quaterniond& target,
                 const Eigen::Vector3d& previous) {
  const skeleton::DofRange dofs = m.bone_dofs[b];
  auto f = [&](const Eigen::Vector3d& x, Eigen::Vector3d& r) {
    for (int i = 0; i < 3; ++i) scratch[dofs[i].index] = x[i];
    r = rotation_error(kinematics::local_rotation(m, scratch, b), target);
  };
  std::vector<Fit3> fits;
  for (const Eigen::Vector3d& seed : {previous, Eigen::Vector3d::Zero().eval()}) {
    auto r = least_squares<3, 3>(f, seed);
    Fit3 fit{r.x, r.residual, 0, r.converged};
    for (int i = 0; i < 3; ++i) {
      fit.x[i] = wrap_degrees(fit.x[i]);
      fit.excess += range_excess(m, dofs[i], fit.x[i]);
    }
    fits.push_back(fit);
    if (fit.converged && fit.excess == 0) break;
  }
  return best(fits);
}

// Writes the Badler split of the totals and the axial rotation into `p`.
void set_shoulder_complex(const RetargetTargets& t, int s, double antepulsion, double elevation, double rotation,
                          Posture& p) {
  auto split = dependencies::distribute_shoulder_complex({antepulsion, elevation});
  p[t.clavicle_elevation[s].index] = split.clavicle_elevation;
  p[t.clavicle_antepulsion[s].index] = split.clavicle_antepulsion;
  p[t.shoulder_elevation[s].index] = split.shoulder_elevation;
  p[t.shoulder_antepulsion[s].index] = split.shoulder_antepulsion;
  p[t.shoulder_rotation[s].index] = rotation;
}

// The shoulder complex of side `s` whose humerus orientation relative to the
// thorax is `target`: the totals (antepulsion, elevation) and the axial
// rotation, i.e. the inverse of the Badler distribution composed with the
// clavicle and gleno-humeral rotations.
Fit3 fit_shoulder_complex(const Model& m, const RetargetTargets& t, int s, Posture& scratch,
                          const Quaterniond& target, const std::vector<Eigen::Vector3d>& seeds) {
  auto f = [&](const Eigen::Vector3d& x, Eigen::Vector3d& r) {
    set_shoulder_complex(t, s, x[0], x[1], x[2], scratch);
    r = rotation_error(chain_rotation(m, scratch, t.thorax, t.shoulder[s]), target);
  };
  std::vector<Fit3> fits;
  for (const auto& seed : seeds) {
    auto r = least_squares<3, 3>(f, seed);
    Fit3 fit{r.x, r.residual, 0, r.converged};
    fit.x[2] = wrap_degrees(fit.x[2]);
    set_shoulder_complex(t, s, fit.x[0], fit.x[1], fit.x[2], scratch);
    for (DofId d : {t.clavicle_elevation[s], t.clavicle_antepulsion[s], t.shoulder_elevation[s],
                    t.shoulder_antepulsion[s], t.shoulder_rotation[s]})
      fit.excess += range_excess(m, d, scratch[d.index]);
    fits.push_back(fit);
    if (fit.converged && fit.excess == 0) break;
  }
  return best(fits);
}

struct Fit4 {
  Eigen::Vector4d x;
  double residual = 0, excess = 0;
  bool converged = false;
};

}  // namespace

const std::vector<ComfortVariable>& comfort_variables() {
  static const std::vector<ComfortVariable> all = [] {
    std::vector<ComfortVariable> v;
    for (const char* seg : {"belly", "waist", "thorax"}) {
      v.push_back({fmt::format("{}.rotation", seg), fmt::format("CMF_x^{}", seg)});
      v.push_back({fmt::format("{}.bend", seg), fmt::format("CMF_y^{}", seg)});
      v.push_back({fmt::format("{}.flexion", seg), fmt::format("CMF_z^{}", seg)});
    }
    for (int s = 0; s < 2; ++s) {
      const char* side = s == 0 ? "left" : "right";
      v.push_back({fmt::format("clavicle_{}.elevation", kSide[s]), fmt::format("CMF_y^{}_clavicle", side)});
      v.push_back({fmt::format("clavicle_{}.antepulsion", kSide[s]), fmt::format("CMF_z^{}_clavicle", side)});
      v.push_back({fmt::format("shoulder_{}.rotation", kSide[s]), fmt::format("CMF_x^{}_shoulder", side)});
      v.push_back({fmt::format("shoulder_{}.elevation", kSide[s]), fmt::format("CMF_y^{}_shoulder", side)});
      v.push_back({fmt::format("shoulder_{}.antepulsion", kSide[s]), fmt::format("CMF_z^{}_shoulder", side)});
      v.push_back({fmt::format("elbow_{}.pronosupination", kSide[s]), fmt::format("CMF_x^{}_elbow", side)});
      v.push_back({fmt::format("elbow_{}.flexion", kSide[s]), fmt::format("CMF_z^{}_elbow", side)});
    }
    return v;
  }();
  return all;
}

RetargetTargets find_targets(const Model& m) {
  RetargetTargets t;
  t.belly = bone(m, "belly");
  t.waist = bone(m, "waist");
  t.thorax = bone(m, "thorax");
  for (int s = 0; s < 2; ++s) {
    const std::string side = kSide[s];
    t.clavicle[s] = bone(m, "clavicle_" + side);
    t.shoulder[s] = bone(m, "shoulder_" + side);
    t.elbow[s] = bone(m, "elbow_" + side);
    t.wrist[s] = bone(m, "wrist_" + side);
    t.clavicle_elevation[s] = dof(m, "clavicle_" + side + ".elevation");
    t.clavicle_antepulsion[s] = dof(m, "clavicle_" + side + ".antepulsion");
    t.shoulder_elevation[s] = dof(m, "shoulder_" + side + ".elevation");
    t.shoulder_antepulsion[s] = dof(m, "shoulder_" + side + ".antepulsion");
    t.shoulder_rotation[s] = dof(m, "shoulder_" + side + ".rotation");
    t.elbow_flexion[s] = dof(m, "elbow_" + side + ".flexion");
    t.elbow_pronosupination[s] = dof(m, "elbow_" + side + ".pronosupination");
    t.wrist_flexion[s] = dof(m, "wrist_" + side + ".flexion");
    t.wrist_deviation[s] = dof(m, "wrist_" + side + ".deviation");
  }
  // The fits below assume these chains; a skeleton file that breaks them is refused.
  auto check_parent = [&](BoneId child, BoneId parent) {
    if (m.parent(child) != parent)
      throw std::runtime_error(fmt::format("the comfort retargeting expects `{}` to hang from `{}`",
                                           m.bone_name[child], m.bone_name[parent]));
  };
  check_parent(t.waist, t.belly);
  check_parent(t.thorax, t.waist);
  for (int s = 0; s < 2; ++s) {
    check_parent(t.elbow[s], t.shoulder[s]);
    check_parent(t.wrist[s], t.elbow[s]);
    if (!skeleton::is_ancestor_or_self(m, t.thorax, t.clavicle[s]) ||
        !skeleton::is_ancestor_or_self(m, t.clavicle[s], t.shoulder[s]))
      throw std::runtime_error("the comfort retargeting expects thorax -> clavicle -> shoulder");
  }
  for (BoneId b : {t.belly, t.waist, t.thorax})
    if (m.bone_dofs[b].size() != 3)
      throw std::runtime_error(fmt::format("spine segment `{}` must have 3 DOFs", m.bone_name[b]));
  return t;
}

void add_stats(RetargetStats& total, const RetargetStats& part) {
  total.frames += part.frames;
  total.unconverged += part.unconverged;
  total.elbow_residual_sum += part.elbow_residual_sum;
  total.max_elbow_residual = std::max(total.max_elbow_residual, part.max_elbow_residual);
}

Quaterniond chain_rotation(const Model& model, const Posture& posture, BoneId ancestor, BoneId b) {
  Quaterniond q = Quaterniond::Identity();
  for (BoneId cur = b; cur.valid() && cur != ancestor; cur = model.parent(cur))
    q = kinematics::local_rotation(model, posture, cur) * q;
  return q;
}

Posture t_pose(const Model& m, const RetargetTargets& t) {
  Posture rest = skeleton::rest_posture(m);
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, rest);
  Posture p = rest;
  for (int s = 0; s < 2; ++s) {
    // The whole arm turned about the forward axis: left arm towards +X, right towards -X.
    const Quaterniond turn(Eigen::AngleAxisd((s == 0 ? 90.0 : -90.0) * kDegree, Vector3d::UnitZ()));
    const Quaterniond humerus = turn * kinematics::joint_rotation(data, t.shoulder[s]);
    const Quaterniond target = kinematics::joint_rotation(data, t.thorax).conjugate() * humerus;
    Posture scratch = rest;
    Fit3 fit = fit_shoulder_complex(m, t, s, scratch, target,
                                    {Vector3d(0, 90, 0), Vector3d::Zero().eval(), Vector3d(0, 60, 0)});
    if (!fit.converged) throw std::runtime_error("cannot solve the shoulder complex for the T-pose");
    set_shoulder_complex(t, s, fit.x[0], fit.x[1], fit.x[2], p);
  }
  return p;
}

Retargeter::Retargeter(const Model& model, const bvh::Bvh& doc, const CcRig& rig, std::size_t t_pose_frame)
    : model_(model), targets_(find_targets(model)) {
  bvh::Pose cc;
  bvh::forward_kinematics(doc, t_pose_frame, cc);
  if (!is_t_pose(rig, cc))
    throw std::runtime_error(fmt::format("frame {} is not a T-pose: cannot calibrate on it", t_pose_frame + 1));
  const Posture ours = t_pose(model, targets_);
  kinematics::Data data(model);
  kinematics::forward_kinematics(model, data, ours);
  auto calib = [&](bvh::JointId cc_joint, BoneId our_bone) {
    return Quaterniond(cc.world_rotation[cc_joint].conjugate() * kinematics::joint_rotation(data, our_bone));
  };
  // The pelvis: our skeleton's world frame (the spine's root hangs from it).
  const BoneId belly_parent = model.parent(targets_.belly);
  hip_ = belly_parent.valid() ? calib(rig.hip, belly_parent) : Quaterniond(cc.world_rotation[rig.hip].conjugate());
  belly_ = calib(rig.waist, targets_.belly);
  waist_ = calib(rig.spine01, targets_.waist);
  thorax_ = calib(rig.spine02, targets_.thorax);
  for (int s = 0; s < 2; ++s) {
    shoulder_[s] = calib(rig.upperarm[s], targets_.shoulder[s]);
    elbow_[s] = calib(rig.forearm[s], targets_.elbow[s]);
    wrist_[s] = calib(rig.hand[s], targets_.wrist[s]);
  }
}

double Retargeter::align_elbow_hinge(int s, const Vector3d& hinge) {
  const Model& m = model_;
  const skeleton::Dof& flex = m.dof(targets_.elbow_flexion[s]);
  const Vector3d ours =
      m.bone_rest[targets_.elbow[s]] * (flex.sign * Vector3d::Unit(static_cast<int>(flex.axis)));
  const Vector3d x = Vector3d::UnitX();  // the humerus' directing axis
  const Vector3d p1 = hinge - hinge.dot(x) * x, p2 = ours - ours.dot(x) * x;
  const double delta = std::atan2(x.dot(p1.cross(p2)), p1.dot(p2));
  // Turning our humerus frame by -delta about x turns the axis, seen in it, by +delta.
  shoulder_[s] = shoulder_[s] * Quaterniond(Eigen::AngleAxisd(-delta, x));
  return delta / kDegree;
}

Vector3d Retargeter::forearm_in_humerus(const CcRig& rig, const bvh::Pose& pose, int s) const {
  const Quaterniond humerus = pose.world_rotation[rig.upperarm[s]] * shoulder_[s];
  const Quaterniond forearm = pose.world_rotation[rig.forearm[s]] * elbow_[s];
  return (humerus.conjugate() * forearm) * Vector3d::UnitX();
}

HingeEstimate::HingeEstimate(const Retargeter& retargeter, const CcRig& rig, const bvh::Pose& t_pose)
    : retargeter_(retargeter) {
  for (int s = 0; s < 2; ++s) straight_[s] = retargeter_.forearm_in_humerus(rig, t_pose, s);
}

void HingeEstimate::add(const CcRig& rig, const bvh::Pose& pose) {
  for (int s = 0; s < 2; ++s) sum_[s] += straight_[s].cross(retargeter_.forearm_in_humerus(rig, pose, s));
}

Quaterniond Retargeter::world(const bvh::Pose& pose, bvh::JointId j, const Quaterniond& calibration) const {
  return Quaterniond(pose.world_rotation[j] * calibration);
}

// The spine's three segments, each from the rig's bones above and below it;
// the thorax's world orientation (the shoulders' reference).
Quaterniond Retargeter::retarget_spine(const CcRig& rig, const bvh::Pose& pose, Posture& posture, Posture& scratch,
                                       bool& converged) const {
  const RetargetTargets& t = targets_;
  const Quaterniond pelvis = world(pose, rig.hip, hip_);
  const Quaterniond belly = world(pose, rig.waist, belly_), waist = world(pose, rig.spine01, waist_),
                    thorax = world(pose, rig.spine02, thorax_);
  const std::array<std::pair<BoneId, Quaterniond>, 3> segments = {
      std::pair{t.belly, Quaterniond(pelvis.conjugate() * belly)},
      std::pair{t.waist, Quaterniond(belly.conjugate() * waist)},
      std::pair{t.thorax, Quaterniond(waist.conjugate() * thorax)}};
  for (const auto& [b, target] : segments) {
    const skeleton::DofRange dofs = model_.bone_dofs[b];
    Fit3 fit = fit_segment(model_, scratch, b, target,
                           Vector3d(posture[dofs[0].index], posture[dofs[1].index], posture[dofs[2].index]));
    for (int i = 0; i < 3; ++i) posture[dofs[i].index] = scratch[dofs[i].index] = fit.x[i];
    converged = converged && fit.converged;
  }
  return thorax;
}

// The shoulder complex of side `s` against the humerus in the thorax:
// seeded by the previous frame's totals, then neutral.
void Retargeter::retarget_shoulder(int s, const Quaterniond& thorax, const Quaterniond& humerus, Posture& posture,
                                   Posture& scratch, bool& converged) const {
  const RetargetTargets& t = targets_;
  auto prev_total = dependencies::shoulder_complex_total(
      {posture[t.clavicle_elevation[s].index], posture[t.clavicle_antepulsion[s].index],
       posture[t.shoulder_elevation[s].index], posture[t.shoulder_antepulsion[s].index]});
  const Vector3d previous(prev_total.antepulsion, prev_total.elevation, posture[t.shoulder_rotation[s].index]);
  Fit3 arm = fit_shoulder_complex(model_, t, s, scratch, Quaterniond(thorax.conjugate() * humerus),
                                  {previous, Vector3d::Zero().eval(), Vector3d(0, 90, 0)});
  set_shoulder_complex(t, s, arm.x[0], arm.x[1], arm.x[2], scratch);
  set_shoulder_complex(t, s, arm.x[0], arm.x[1], arm.x[2], posture);
  converged = converged && arm.converged;
}

// Elbow and wrist of side `s` against the measured humerus: the forearm's
// direction and the hand's orientation, from three seeds (the previous
// frame's, straight, bent).
void Retargeter::retarget_elbow_wrist(int s, const Quaterniond& humerus, const Quaterniond& forearm,
                                      const Quaterniond& hand, Posture& posture, Posture& scratch,
                                      RetargetStats& stats, bool& converged) const {
  const Model& m = model_;
  const RetargetTargets& t = targets_;
  const Quaterniond hand_target = humerus.conjugate() * hand;
  const Vector3d fore_dir = (humerus.conjugate() * forearm) * Vector3d::UnitX();
  const std::array<DofId, 4> dofs = {t.elbow_flexion[s], t.elbow_pronosupination[s], t.wrist_flexion[s],
                                     t.wrist_deviation[s]};
  auto f = [&](const Eigen::Vector4d& x, Eigen::Matrix<double, 6, 1>& r) {
    for (int i = 0; i < 4; ++i) scratch[dofs[i].index] = x[i];
    const Quaterniond e = kinematics::local_rotation(m, scratch, t.elbow[s]);
    const Quaterniond h = e * kinematics::local_rotation(m, scratch, t.wrist[s]);
    r.head<3>() = e * Vector3d::UnitX() - fore_dir;  // (a cross product would also vanish at 180 degrees)
    r.tail<3>() = rotation_error(h, hand_target);
  };
  std::vector<Fit4> fits;
  for (const Eigen::Vector4d& seed :
       {Eigen::Vector4d(posture[dofs[0].index], posture[dofs[1].index], posture[dofs[2].index], posture[dofs[3].index]),
        Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector4d(90, 0, 0, 0)}) {
    auto r = least_squares<4, 6>(f, seed);
    Fit4 fit{r.x, r.residual, 0, r.converged};
    for (int i = 0; i < 4; ++i) {
      fit.x[i] = wrap_degrees(fit.x[i]);
      fit.excess += range_excess(m, dofs[i], fit.x[i]);
    }
    fits.push_back(fit);
    // Good enough: within a degree of the rig's elbow and inside the ranges.
    if (fit.residual < 0.02 && fit.excess == 0) break;
  }
  const Fit4& elbow = closest(fits);
  for (int i = 0; i < 4; ++i) posture[dofs[i].index] = scratch[dofs[i].index] = elbow.x[i];
  // The part of the rig's elbow our hinge cannot follow (carrying angle, calibration).
  const Vector3d fitted = kinematics::local_rotation(m, scratch, t.elbow[s]) * Vector3d::UnitX();
  const double off = std::atan2(fitted.cross(fore_dir).norm(), fitted.dot(fore_dir)) / kDegree;
  stats.elbow_residual_sum += off;
  stats.max_elbow_residual = std::max(stats.max_elbow_residual, off);
  // Converged for the elbow means: the hand exactly, the forearm direction up to that residual.
  converged = converged && (elbow.converged || off < 15.0);
}

void Retargeter::retarget(const CcRig& rig, const bvh::Pose& pose, Posture& posture, RetargetStats& stats) const {
  Posture scratch = posture;
  bool converged = true;
  const Quaterniond thorax = retarget_spine(rig, pose, posture, scratch, converged);
  for (int s = 0; s < 2; ++s) {
    const Quaterniond humerus = world(pose, rig.upperarm[s], shoulder_[s]);
    const Quaterniond forearm = world(pose, rig.forearm[s], elbow_[s]);
    const Quaterniond hand = world(pose, rig.hand[s], wrist_[s]);
    retarget_shoulder(s, thorax, humerus, posture, scratch, converged);
    retarget_elbow_wrist(s, humerus, forearm, hand, posture, scratch, stats, converged);
  }
  ++stats.frames;
  if (!converged) ++stats.unconverged;
}

}  // namespace zebc::comfort
