// A sign's timeline as frames (issue 7; docs/language.md section 4): key postures
// hold their solved posture for their duration; transitions interpolate every
// joint (posture_interpolation.h) with the transition's `Accel` easing
// (easing.h); a transition with `Arc`s or KEEP constraints in force solves
// each of its frames: the arc sites placed on their arcs (arc_path.h) and the
// kept constraints active, by a few small descent steps only (no random
// exploration), from the interpolated posture plus the previous frame's
// correction faded towards the transition's end, the correction capped at
// frame_iterations x frame_step_deg per DOF: deterministic and continuous.
//
// Time: a frame every 1/fps seconds from 0, an abstract duration unit lasting
// `time_unit_s` seconds; the last frame is the first at or after the end of
// the timeline (it shows the last key posture), so a timeline of total length
// T seconds has ceil(T * fps) + 1 frames.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "backend/compile/solve_module.h"
#include "backend/skeleton/model.h"
#include "ir/ir.h"

namespace zebc::animation {

inline constexpr double kMaxFps = 1000.0;
inline constexpr std::size_t kMaxFrames = 1000000;  // a sign of 11 hours at 25 fps

struct AnimationOptions {
  double fps = 25.0;          // frames per second
  double time_unit_s = 0.04;  // seconds per abstract duration unit (docs/language.md section 4: 0.04 by default)
  // Descent iterations per solved frame and the largest change of a DOF in
  // one of them (degrees): together they bound a frame's correction.
  int frame_iterations = 30;
  double frame_step_deg = 3.0;
};

// The name and reason of the first invalid option, or nullopt: fps and
// time_unit_s must be finite and > 0 (fps at most kMaxFps), frame_iterations >= 1.
std::optional<std::string> validate(const AnimationOptions& options);

// Where a frame falls on the timeline.
struct Frame {
  double time_s = 0;
  skeleton::Posture posture;  // degrees, model.dofs layout
  int key_posture = -1;       // the key posture held, or -1 in a transition
  int transition = -1;        // the transition under way, or -1 on a key posture
};

struct Animation {
  double fps = 25.0;
  double frame_time_s = 0.04;  // 1 / fps
  std::vector<Frame> frames;   // at least one
};

// The largest change of one DOF between two frames that the interpolation
// alone can make in `transition` (the flip bound): for every DOF, its change
// between the two key postures times the easing's top speed (1 + |accel|),
// over the transition's frame count (duration * time unit * fps), plus one
// degree of slack for the projection of slerp onto the DOFs. Solved frames
// (arcs, KEEP) may move further: the solver's steps are bounded separately.
double interpolation_step_bound(const ir::Transition& transition, const skeleton::Posture& from,
                                const skeleton::Posture& to, const AnimationOptions& options);

// Throws std::invalid_argument when the options are invalid, the timeline
// would need more than kMaxFrames frames, or `solved` does not match `sign`
// (one solved key posture per key posture, model-sized postures).
Animation animate(const skeleton::Model& model, const ir::Sign& sign, const compile::SolvedSign& solved,
                  const AnimationOptions& options = {});

}  // namespace zebc::animation
