// The JSON output of `zebc compile` (docs/architecture.md "Output formats"): what
// a user loads elsewhere. Documented in docs/output.md, with its JSON Schema
// docs/output.schema.json.
//
// Stable: the same input, options and seed give the same bytes, whatever the
// number of solving threads (jobs is not written). Object keys are sorted,
// arrays keep the timeline's and the constraints' order, every real number is
// rounded to kDecimals decimals (-0 printed as 0).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/emit/compilation.h"
#include "backend/solver/params.h"
#include "frontend/diagnostics/diagnostic.h"

namespace zebc::emit {

inline constexpr int kOutputSchemaVersion = 1;
inline constexpr int kDecimals = 6;

// A sign's animation, when frames are asked for (--frames): the frames of
// backend/animation (animation::Animation), copied so that this header does
// not depend on the animation stage.
struct FrameRecord {
  double time_s = 0;
  int key_posture = -1;  // the key posture held, or -1 in a transition
  int transition = -1;   // the transition under way, or -1
  skeleton::Posture posture;  // degrees, model.dofs order
};
struct SignFrames {
  double fps = 25;
  double frame_time_s = 0.04;
  std::vector<FrameRecord> frames;
};

// What the output records about how it was made.
struct JsonOutputOptions {
  std::string input;                       // FILE as given on the command line
  std::string stdlib_dir;                  // files under it are named `<stdlib>/NAME`
  solver::SolverParams params;             // every parameter but jobs is written
  bool neutral_comfort = false;            // --no-comfort
  std::vector<std::string> dep_overrides;  // --dep NAME=EXPR, in command-line order
  std::string deps_file;                   // --deps FILE ("" when absent)
  bool left_handed = false;
  double time_unit_s = 0.04;               // seconds per abstract time unit
  std::string skeleton_hash;               // content_hash of stdlib/skeleton.json
  // Empty: no frames written. Else one per solved sign (solved.signs order),
  // written as the sign's `animation`.
  std::vector<SignFrames> frames;
};

// The whole document; `diagnostics` are the run's (rendered as
// frontend/diagnostics render_json objects).
nlohmann::json output_json(const Compilation& compilation, const std::vector<diag::Diagnostic>& diagnostics,
                           const JsonOutputOptions& options);
// output_json, indented by two spaces, ending with a newline.
std::string output_json_text(const Compilation& compilation, const std::vector<diag::Diagnostic>& diagnostics,
                             const JsonOutputOptions& options);

// A real number as the output writes it: rounded to kDecimals decimals, 0
// for -0, null for NaN or infinities.
nlohmann::json fixed_number(double value);

}  // namespace zebc::emit
