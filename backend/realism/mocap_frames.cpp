#include "backend/realism/mocap_frames.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "backend/kinematics/forward_kinematics.h"
#include "backend/realism/arm_swivel.h"

namespace zebc::realism {

int subject_of(const std::string& file) {
  const std::size_t underscore = file.find('_');
  if (underscore == 0 || underscore == std::string::npos) return -1;
  int subject = 0;
  for (std::size_t i = 0; i < underscore; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(file[i]))) return -1;
    subject = subject * 10 + (file[i] - '0');
  }
  return subject;
}

double thorax_tilt_deg(const kinematics::Data& data, const skeleton::BoneAxes& thorax) {
  return angle_between_deg(kinematics::bone_direction(data, thorax), Eigen::Vector3d::UnitY());
}

SelectedFrames select_frames(const skeleton::Model& model, const SigningSpace& space,
                             const comfort::RetargetedTakes& takes, const FrameSelection& selection) {
  auto thorax = skeleton::find_bone_vector(model, "thorax");
  if (!thorax) throw std::runtime_error("the skeleton has no bone vector `thorax` (needed by the frame selection)");
  const std::size_t stride = std::max<std::size_t>(selection.stride, 1);
  SelectedFrames out;
  kinematics::Data data(model);
  for (std::size_t ti = 0; ti < takes.takes.size(); ++ti) {
    const comfort::RetargetedTake& take = takes.takes[ti];
    const int subject = subject_of(take.file);
    if (!selection.subjects.empty() &&
        std::find(selection.subjects.begin(), selection.subjects.end(), subject) == selection.subjects.end())
      continue;
    SubjectCounts& counts = out.per_subject[subject];
    std::size_t qualifying = 0;  // this take's, for the stride
    for (std::size_t k = 0; k < take.postures.size(); ++k) {
      ++counts.frames;
      if (take.trunk_tilt_deg[k] > selection.max_trunk_tilt_deg) continue;
      kinematics::forward_kinematics(model, data, take.postures[k]);
      if (thorax_tilt_deg(data, *thorax) > selection.max_trunk_tilt_deg) continue;
      ++counts.upright;
      const std::array<bool, 2> hands = {space.contains(data, 0), space.contains(data, 1)};
      if (!hands[0] && !hands[1]) continue;
      ++counts.qualifying;
      if (qualifying++ % stride != 0) continue;
      ++counts.selected;
      if (hands[0] && hands[1]) ++counts.both_hands;
      out.frames.push_back({ti, k, subject, hands});
    }
  }
  return out;
}

}  // namespace zebc::realism
