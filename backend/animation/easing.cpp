#include "backend/animation/easing.h"

#include <algorithm>
#include <cmath>

namespace zebc::animation {

double eased_progress(double t, double accel) {
  t = std::clamp(t, 0.0, 1.0);
  if (accel >= 0) return std::pow(t, 1.0 + accel);
  return 1.0 - std::pow(1.0 - t, 1.0 - accel);
}

double max_easing_speed(double accel) { return 1.0 + std::abs(accel); }

}  // namespace zebc::animation
