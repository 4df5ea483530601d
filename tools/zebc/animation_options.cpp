#include "tools/zebc/animation_options.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>

namespace zebc::driver {
namespace {

// A finite number > 0 spelled as the whole text.
bool parse_positive(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v) || v <= 0) return false;
  out = v;
  return true;
}

}  // namespace

void add_animation_options(ArgParser& p, AnimationArgs& a) {
  p.option("--fps", &a.fps, "N", "animation frames per second (default 25)");
  p.option("--time-unit", &a.time_unit, "S", "seconds per duration unit of the timeline (default 0.04)");
}

std::optional<animation::AnimationOptions> animation_options(const std::string& command, const AnimationArgs& a) {
  animation::AnimationOptions o;
  bool ok = true;
  auto positive = [&](const std::string& v, double& out, const char* option) {
    if (v.empty() || parse_positive(v, out)) return;
    std::cerr << fmt::format("zebc {}: error: invalid {} `{}`: expected a number > 0\n", command, option, v);
    ok = false;
  };
  positive(a.fps, o.fps, "--fps");
  positive(a.time_unit, o.time_unit_s, "--time-unit");
  if (!ok) return std::nullopt;
  if (auto bad = animation::validate(o)) {
    std::cerr << fmt::format("zebc {}: error: {}\n", command, *bad);
    return std::nullopt;
  }
  return o;
}

}  // namespace zebc::driver
