// The speed profile of a transition (docs/language.md section 4, `Accel k`): the
// fraction of the movement done after a fraction t of the transition's time.
//   k >= 0: p(t) = t^(1+k)          (k = 0 constant speed; k > 0 starts slow, accelerates)
//   k <  0: p(t) = 1 - (1-t)^(1-k)  (starts fast, decelerates)
// Both are monotonic from p(0) = 0 to p(1) = 1, and the speed p'(t) never
// exceeds 1 + |k| (reached at t = 1 for k > 0, at t = 0 for k < 0), which
// bounds how far a joint moves between two frames (animation.h).
#pragma once

namespace zebc::animation {

// t is clamped to [0, 1].
double eased_progress(double t, double accel);

// The largest speed of eased_progress over [0, 1]: 1 + |accel|.
double max_easing_speed(double accel);

}  // namespace zebc::animation
