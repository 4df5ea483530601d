// The animation options of `zebc compile` (backend/animation/animation.h):
// --fps and --time-unit.
#pragma once

#include <optional>
#include <string>

#include "backend/animation/animation.h"
#include "tools/zebc/args.h"

namespace zebc::driver {

struct AnimationArgs {
  std::string fps, time_unit;
};

// Declares --fps N (frames per second, default 25) and --time-unit S
// (seconds per abstract duration unit, default 0.04).
void add_animation_options(ArgParser& parser, AnimationArgs& args);

// The options (defaults where an option is absent), or nullopt after
// reporting the bad option on stderr as `zebc COMMAND: error: ...` (exit 2).
std::optional<animation::AnimationOptions> animation_options(const std::string& command, const AnimationArgs& args);

}  // namespace zebc::driver
