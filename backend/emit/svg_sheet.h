// The SVG output of `zebc compile`: one contact sheet per sign, stacked in
// one document. A sheet has the sign's name, its timing and a legend, then a
// grid of panels, one per key posture in timeline order, each with its front
// and side views (svg_view.h), its start time and hold in seconds, its IK
// score and the list of its unmet constraints (in red, with their score).
// All views of a sign share one scale, so a rise or a spread between key
// postures shows as it is.
#pragma once

#include <string>

#include "backend/emit/compilation.h"

namespace zebc::emit {

struct SvgOptions {
  double time_unit_s = 0.04;  // seconds per abstract time unit
  int columns = 3;            // key-posture panels per row
};

// The whole document (UTF-8, ends with a newline). Deterministic: fixed
// number formatting, no dates or paths.
std::string contact_sheet_svg(const Compilation& compilation, const SvgOptions& options = {});

}  // namespace zebc::emit
