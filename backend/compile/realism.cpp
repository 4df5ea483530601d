#include "backend/compile/realism.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "backend/kinematics/forward_kinematics.h"
#include "ir/passes/names.h"

namespace zebc::compile {
namespace {

constexpr std::array<std::string_view, 3> kTrunkBones = {"waist", "belly", "thorax"};
constexpr std::array<std::string_view, 2> kHeadBones = {"neck", "head"};
constexpr std::array<std::string_view, 4> kArmBones = {"clavicle", "shoulder", "elbow", "wrist"};
// Sites on the head and on the trunk: a constraint on one of them moves
// that part on purpose.
constexpr std::array<std::string_view, 16> kHeadSites = {"BEB", "CB", "CH",  "CHIN", "CK", "EAR", "EB",  "EBi",
                                                         "EBe", "EYE", "FH", "HEAD", "NO", "NK",  "MO", "LIP"};
constexpr std::array<std::string_view, 4> kTrunkSites = {"AB", "ABST", "ST", "ARMpit"};

template <std::size_t N>
bool among(std::string_view x, const std::array<std::string_view, N>& set) {
  return std::find(set.begin(), set.end(), x) != set.end();
}

// "belly" of "belly.flexion"; "shoulder" and "l" of "shoulder_l.elevation".
std::string_view bone_of(std::string_view dof) { return dof.substr(0, dof.find('.')); }
bool arm_bone(std::string_view bone, char side) {
  const std::size_t u = bone.rfind('_');
  return u != std::string_view::npos && among(bone.substr(0, u), kArmBones) &&
         (side == 0 || (bone.size() == u + 2 && bone[u + 1] == side));
}

// The site name of a described subject ("@PA(r)" -> "PA"), or "".
std::string_view site_name(std::string_view subject) {
  if (subject.empty() || subject[0] != '@') return {};
  subject.remove_prefix(1);
  return subject.substr(0, subject.find('('));
}

// The constraints the solver was given (those of the output's JSON).
void read_subjects(const ir::Sign& sign, const SolvedKeyPosture& key, char weak, KeyPostureRealism& row) {
  for (ir::ConstraintId id : key.problem.ids) {
    const std::string text = ir::describe(sign.constraint(id).subject);
    const std::string_view site = site_name(text);
    const bool vector_on = [&](std::initializer_list<std::string_view> bones) {
      return std::any_of(bones.begin(), bones.end(), [&](std::string_view b) {
        return text.find("!" + std::string(b)) != std::string::npos;
      });
    }({"head", "neck"});
    row.head_constrained = row.head_constrained || among(site, kHeadSites) || vector_on;
    row.trunk_constrained = row.trunk_constrained || among(site, kTrunkSites) ||
                            text.find("!thorax") != std::string::npos || text.find("!belly") != std::string::npos ||
                            text.find("!waist") != std::string::npos;
    row.weak_constrained = row.weak_constrained || text.find(std::string("(") + weak) != std::string::npos;
  }
}

void read_posture(const skeleton::Model& model, const solver::Solution& s, char weak, KeyPostureRealism& row) {
  for (skeleton::DofId k : model.dofs.ids()) {
    const std::string_view bone = bone_of(model.dofs[k].name);
    const double a = std::abs(s.posture[k.index]);
    if (among(bone, kTrunkBones)) row.trunk_deg += a;
    if (among(bone, kHeadBones)) row.head_deg += a;
    if (arm_bone(bone, weak)) row.weak_arm_deg += a;
  }
  for (skeleton::DofId d : s.at_limit) {
    const std::string_view bone = bone_of(model.dof(d).name);
    if (arm_bone(bone, 0) || among(bone, kTrunkBones) || among(bone, kHeadBones)) ++row.at_limit;
  }
  kinematics::Data data(model);
  kinematics::forward_kinematics(model, data, s.posture);
  row.elbow_rise_cm = -1e9;
  for (const char* side : {"l", "r"}) {
    const auto elbow = model.bone_index.find(std::string("elbow_") + side);
    const auto shoulder = model.bone_index.find(std::string("shoulder_") + side);
    if (elbow == model.bone_index.end() || shoulder == model.bone_index.end()) continue;
    const double rise = data.joint_position[elbow->second].y() - data.joint_position[shoulder->second].y();
    row.elbow_up = row.elbow_up || rise > 0;
    row.elbow_rise_cm = std::max(row.elbow_rise_cm, rise * model.unit_cm);
  }
  row.comfort = s.comfort;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

std::vector<KeyPostureRealism> realism_rows(const skeleton::Model& model, const ir::Module& module,
                                            const SolvedModule& solved, const std::string& file) {
  std::vector<KeyPostureRealism> rows;
  for (const SolvedSign& ss : solved.signs) {
    const ir::Sign& sign = module.signs[ss.sign];
    const char weak = sign.handedness == ir::Handedness::Right ? 'l' : 'r';
    for (const SolvedKeyPosture& k : ss.key_postures) {
      KeyPostureRealism row;
      row.file = file;
      row.sign = sign.name;
      row.sign_index = ss.sign;
      row.key_posture = k.key_posture;
      read_subjects(sign, k, weak, row);
      read_posture(model, k.solution, weak, row);
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

RealismRates realism_rates(const std::vector<KeyPostureRealism>& rows) {
  RealismRates r;
  r.key_postures = rows.size();
  std::vector<double> comfort;
  double limits = 0;
  for (const KeyPostureRealism& row : rows) {
    if (!row.trunk_constrained) {
      ++r.trunk_free;
      r.trunk_moved += row.trunk_deg > kTrunkMovedDeg;
      r.trunk_bent += row.trunk_deg > kTrunkBentDeg;
    }
    if (!row.head_constrained) {
      ++r.head_free;
      r.head_moved += row.head_deg > kHeadMovedDeg;
    }
    if (!row.weak_constrained) {
      ++r.weak_free;
      r.weak_moved += row.weak_arm_deg > kWeakArmMovedDeg;
    }
    r.elbow_up += row.elbow_up;
    limits += row.at_limit;
    comfort.push_back(row.comfort);
  }
  r.limits_per_key_posture = rows.empty() ? 0 : limits / static_cast<double>(rows.size());
  r.median_comfort = median(std::move(comfort));
  return r;
}

bool realism_goals_met(const RealismRates& r) {
  auto share = [](std::size_t k, std::size_t n) { return n ? static_cast<double>(k) / static_cast<double>(n) : 0.0; };
  return share(r.trunk_moved, r.trunk_free) <= 0.05 && r.head_moved == 0 && r.weak_moved == 0 &&
         share(r.elbow_up, r.key_postures) <= 0.05 && r.limits_per_key_posture <= 0.25;
}

}  // namespace zebc::compile
