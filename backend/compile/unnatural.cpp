#include "backend/compile/unnatural.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"

namespace zebc::compile {
namespace {

// The probe's turn (degrees): enough to read a slope above rounding, small
// enough to stay local.
constexpr double kProbeDeg = 2.0;
// A constraint forces a feature when the probe costs it at least this score.
constexpr double kForcingDrop = 1e-6;

bool on_bone(const skeleton::Model& model, skeleton::DofId d, std::initializer_list<const char*> stems) {
  const std::string& bone = model.bone_name[model.dof(d).bone];
  for (const char* stem : stems) {
    const std::string s(stem);
    if (bone == s || bone.rfind(s + "_", 0) == 0) return true;
  }
  return false;
}

// The constraint whose score falls most when `dof` turns by `delta`, or -1.
int forcing(const skeleton::Model& model, const solver::Problem& problem, const skeleton::Posture& posture,
            skeleton::DofId dof, double delta) {
  kinematics::Data here(model), there(model);
  kinematics::forward_kinematics(model, here, posture);
  skeleton::Posture turned = posture;
  turned[dof.index] += delta;
  dependencies::apply_all_dependencies(model, turned);
  kinematics::forward_kinematics(model, there, turned);
  int best = -1;
  double largest = kForcingDrop;
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    const solver::Constraint& c = problem.constraints[i];
    const double before = solver::evaluate(model, here, c, c.target.evaluate(model, here)).score;
    const double after = solver::evaluate(model, there, c, c.target.evaluate(model, there)).score;
    if (before - after > largest) {
      largest = before - after;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void trunk(const skeleton::Model& model, const solver::Solution& s, std::vector<Unnatural>& out) {
  double degrees = 0;
  for (skeleton::DofId k : model.dofs.ids()) {
    if (on_bone(model, k, {"belly", "waist", "thorax"})) degrees += std::abs(s.posture[k.index]);
  }
  if (degrees < kUnnaturalTrunkDeg || s.trunk_needs.empty()) return;
  const solver::TrunkNeed& need = s.trunk_needs.front();
  out.push_back({UnnaturalKind::trunk, need.constraint, degrees, need.upright_residual, {}, false});
}

void elbows(const skeleton::Model& model, const solver::Problem& problem, const solver::Solution& s,
            std::vector<Unnatural>& out) {
  kinematics::Data data(model);
  kinematics::forward_kinematics(model, data, s.posture);
  const auto head = model.bone_index.find("head");
  for (const char* side : {"l", "r"}) {
    const auto at = [&](const char* stem) { return model.bone_index.find(std::string(stem) + side); };
    const auto elbow = at("elbow_"), shoulder = at("shoulder_"), wrist = at("wrist_");
    const auto elevation = model.dof_index.find(std::string("shoulder_") + side + ".elevation");
    if (elbow == model.bone_index.end() || shoulder == model.bone_index.end() || wrist == model.bone_index.end() ||
        head == model.bone_index.end() || elevation == model.dof_index.end())
      continue;
    const auto y = [&](skeleton::BoneId bone) { return data.joint_position[bone].y(); };
    const double rise = y(elbow->second) - y(shoulder->second);
    if (rise <= 0 || y(wrist->second) >= y(head->second)) continue;
    const skeleton::DofId dof = elevation->second;
    const int c = forcing(model, problem, s.posture, dof, -kProbeDeg);
    if (c >= 0) out.push_back({UnnaturalKind::elbow_up, c, rise * model.unit_cm, 0, dof, false});
  }
}

void limits(const skeleton::Model& model, const solver::Problem& problem, const solver::Solution& s,
            std::vector<Unnatural>& out) {
  if (!std::all_of(s.constraints.begin(), s.constraints.end(), [](const solver::ConstraintResult& r) { return r.met; }))
    return;  // JointAtLimit speaks for the joints an unmet constraint holds there
  for (skeleton::DofId d : s.at_limit) {
    if (!on_bone(model, d, {"clavicle", "shoulder", "elbow", "wrist", "belly", "waist", "thorax", "neck", "head"}))
      continue;
    const dependencies::DofBounds b = dependencies::dof_bounds(model, s.posture, d);
    const bool at_max = std::abs(s.posture[d.index] - b.max) < std::abs(s.posture[d.index] - b.min);
    const int c = forcing(model, problem, s.posture, d, at_max ? -kProbeDeg : kProbeDeg);
    if (c >= 0) out.push_back({UnnaturalKind::at_limit, c, s.posture[d.index], 0, d, at_max});
  }
}
}  // namespace

std::vector<Unnatural> unnatural_features(const skeleton::Model& model, const solver::Problem& problem,
                                          const solver::Solution& solution) {
  std::vector<Unnatural> out;
  if (solution.posture.size() != model.dof_count()) return out;
  trunk(model, solution, out);
  elbows(model, problem, solution, out);
  limits(model, problem, solution, out);
  return out;
}

}  // namespace zebc::compile
