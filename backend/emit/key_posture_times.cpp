#include "backend/emit/key_posture_times.h"

namespace zebc::emit {

std::vector<KeyPostureTime> key_posture_times(const ir::Sign& sign) {
  std::vector<KeyPostureTime> times;
  double t = 0;
  for (std::size_t k = 0; k < sign.key_postures.size(); ++k) {
    times.push_back({t, sign.key_postures[k].duration});
    t += sign.key_postures[k].duration;
    if (k < sign.transitions.size()) t += sign.transitions[k].duration;
  }
  return times;
}

double sign_duration(const ir::Sign& sign) {
  double t = 0;
  for (const ir::KeyPosture& k : sign.key_postures) t += k.duration;
  for (const ir::Transition& tr : sign.transitions) t += tr.duration;
  return t;
}

}  // namespace zebc::emit
