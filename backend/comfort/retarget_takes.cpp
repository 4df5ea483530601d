#include "backend/comfort/retarget_takes.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "backend/bvh/kinematics.h"
#include "backend/bvh/reader.h"

namespace zebc::comfort {
namespace {

namespace fs = std::filesystem;

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct Take {
  std::string file;
  bvh::Bvh doc;
  CcRig rig;
  std::vector<bool> mask;  // the joints the fit reads, with their ancestors
  bool starts_with_t_pose = false;
  std::size_t first_frame() const { return starts_with_t_pose ? 1 : 0; }
};

// The takes must share the calibration take's rig: same bone offsets along
// every mapped joint's chain (the rig's bone frames are implied by them).
bool same_rig(const Take& a, const Take& b) {
  auto chain_offsets = [](const Take& t, bvh::JointId j) {
    std::vector<Eigen::Vector3d> offsets;
    for (bvh::JointId cur = j; cur.valid(); cur = t.doc.joint(cur).parent) {
      if (t.doc.joint(cur).name == cc_name("Hip")) break;
      offsets.push_back(t.doc.joint(cur).offset);
    }
    return offsets;
  };
  std::vector<bvh::JointId> ja = {a.rig.waist, a.rig.spine01, a.rig.spine02};
  std::vector<bvh::JointId> jb = {b.rig.waist, b.rig.spine01, b.rig.spine02};
  for (int s = 0; s < 2; ++s) {
    ja.insert(ja.end(), {a.rig.upperarm[s], a.rig.forearm[s], a.rig.hand[s]});
    jb.insert(jb.end(), {b.rig.upperarm[s], b.rig.forearm[s], b.rig.hand[s]});
  }
  for (std::size_t i = 0; i < ja.size(); ++i) {
    auto oa = chain_offsets(a, ja[i]), ob = chain_offsets(b, jb[i]);
    if (oa.size() != ob.size()) return false;
    for (std::size_t k = 0; k < oa.size(); ++k)
      if ((oa[k] - ob[k]).cwiseAbs().maxCoeff() > 1e-4) return false;
  }
  return true;
}

// Every `*.bvh` of the folder, in file name order, with its rig and whether
// its first frame is the conversion's T-pose.
std::vector<Take> load_takes(const fs::path& data_dir) {
  std::error_code ec;
  if (!fs::is_directory(data_dir, ec)) throw DataError("", fmt::format("{}: error: not a folder", data_dir.string()));
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(data_dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".bvh") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename().string() < b.filename().string(); });
  if (paths.empty()) throw DataError("", fmt::format("{}: error: no .bvh take in the folder", data_dir.string()));
  std::vector<Take> takes;
  takes.reserve(paths.size());
  bvh::Pose pose;
  for (const auto& p : paths) {
    std::optional<bvh::Bvh> doc;
    try {
      doc = bvh::read_bvh_file(p);
    } catch (const DataError& e) {
      throw DataError("", bvh::format_error(p.string(), e), e.line());
    }
    std::string missing;
    auto rig = find_cc_rig(*doc, missing);
    if (!rig) throw DataError("", fmt::format("{}: error: not a CC_Base take: no joint `{}`", p.string(), missing));
    std::vector<bool> mask = rig_mask(*doc, *rig);
    Take t{p.filename().string(), std::move(*doc), *rig, std::move(mask), false};
    if (t.doc.frame_count > 0) {
      bvh::forward_kinematics(t.doc, 0, pose);
      t.starts_with_t_pose = is_t_pose(t.rig, pose);
    }
    takes.push_back(std::move(t));
  }
  return takes;
}

// The first take that starts with the added T-pose, after checking that
// every take has its rig.
const Take& calibration_take(const std::vector<Take>& takes, const fs::path& data_dir) {
  const Take* calibration = nullptr;
  for (const auto& t : takes)
    if (t.starts_with_t_pose) {
      calibration = &t;
      break;
    }
  if (!calibration)
    throw DataError("", fmt::format("{}: error: no take starts with a T-pose frame to calibrate the retargeting on",
                                    data_dir.string()));
  for (const auto& t : takes)
    if (!same_rig(*calibration, t))
      throw DataError("", fmt::format("{}: error: its CC_Base rig differs from the calibration take `{}` (bone offsets)",
                                      (data_dir / t.file).string(), calibration->file));
  return *calibration;
}

// The elbow hinge of the rig, from every frame of every take; false when an
// elbow never bends.
bool align_hinges(const std::vector<Take>& takes, const Take& calibration, Retargeter& retargeter,
                  std::array<double, 2>& correction_deg) {
  bvh::Pose pose, t_pose_cc;
  bvh::forward_kinematics(calibration.doc, 0, t_pose_cc);
  HingeEstimate hinge(retargeter, calibration.rig, t_pose_cc);
  for (const Take& t : takes)
    for (std::size_t f = t.first_frame(); f < t.doc.frame_count; ++f) {
      bvh::forward_kinematics(t.doc, f, pose, t.mask);
      hinge.add(t.rig, pose);
    }
  for (int s = 0; s < 2; ++s) {
    if (hinge.weight(s) <= 0) return false;
    correction_deg[s] = retargeter.align_elbow_hinge(s, hinge.axis(s));
  }
  return true;
}

double trunk_tilt_deg(const CcRig& rig, const bvh::Pose& pose) {
  const Eigen::Vector3d spine = pose.world_position[rig.neck] - pose.world_position[rig.hip];
  const double n = spine.norm();
  if (n <= 0) return 0;
  return std::acos(std::clamp(spine.y() / n, -1.0, 1.0)) / kDegree;
}

// Every frame of one take, each seeded with the previous one's posture.
RetargetedTake retarget_take(const skeleton::Model& skeleton, const Retargeter& retargeter, const Take& t) {
  RetargetedTake out{t.file, t.doc.frame_count, t.starts_with_t_pose, t.first_frame(), {}, {}, {}};
  out.postures.reserve(t.doc.frame_count);
  out.trunk_tilt_deg.reserve(t.doc.frame_count);
  bvh::Pose pose;
  skeleton::Posture posture = skeleton::rest_posture(skeleton);  // seed of the first frame
  for (std::size_t f = t.first_frame(); f < t.doc.frame_count; ++f) {
    bvh::forward_kinematics(t.doc, f, pose, t.mask);
    retargeter.retarget(t.rig, pose, posture, out.stats);
    out.postures.push_back(posture);
    out.trunk_tilt_deg.push_back(trunk_tilt_deg(t.rig, pose));
  }
  return out;
}

}  // namespace

RetargetedTakes retarget_takes(const skeleton::Model& skeleton, const fs::path& data_dir) {
  RetargetedTakes out;
  out.data = data_dir.filename().empty() ? data_dir.parent_path().filename().string() : data_dir.filename().string();
  std::vector<Take> takes = load_takes(data_dir);
  const Take& calibration = calibration_take(takes, data_dir);
  std::optional<Retargeter> retargeter;
  try {
    retargeter.emplace(skeleton, calibration.doc, calibration.rig, 0);
  } catch (const std::runtime_error& e) {
    throw DataError("", fmt::format("error: {}", e.what()));
  }
  if (!align_hinges(takes, calibration, *retargeter, out.hinge_correction_deg))
    throw DataError("", "error: the takes never bend the elbow: cannot find the rig's elbow hinge");
  out.calibration = fmt::format("{} frame 1 (T-pose)", calibration.file);
  for (const Take& t : takes) {
    out.takes.push_back(retarget_take(skeleton, *retargeter, t));
    add_stats(out.stats, out.takes.back().stats);
  }
  return out;
}

}  // namespace zebc::comfort
