// When each key posture of a sign starts and how long it holds, on the
// sign's timeline (docs/language.md section 4: KEY_POSTURE(n) TRANSITION(n) ... in abstract
// time units), and in seconds at a given time unit.
#pragma once

#include <vector>

#include "ir/ir.h"

namespace zebc::emit {

// The default length of one abstract time unit (issue 7: --time-unit 0.04 s).
inline constexpr double kDefaultTimeUnitSeconds = 0.04;

struct KeyPostureTime {
  double start = 0;     // units from the start of the sign
  double duration = 0;  // units the key posture holds
};

// One per key posture, in timeline order: key posture i starts when key
// posture i-1 and transition i-1 are over.
std::vector<KeyPostureTime> key_posture_times(const ir::Sign& sign);

// The whole sign, in units: every key posture and every transition.
double sign_duration(const ir::Sign& sign);

}  // namespace zebc::emit
