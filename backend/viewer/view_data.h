// What the HTML viewer draws (docs/viewer.md, "The page's data"): per input,
// the skeleton as a bone hierarchy with the body's parts, and per sign its
// motion as bone rotation tracks, its key postures with their scores and
// each constraint's target, and the diagnostics with their source lines.
// Built from the JSON output of `zebc compile` (docs/output.md) and the
// signs' animations, so that the page shows what the JSON says. Metres,
// glTF's axes (+Y up, +Z forward, +X the signer's left).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/animation/animation.h"
#include "backend/skeleton/model.h"
#include "backend/viewer/source_lines.h"

namespace zebc::viewer {

inline constexpr int kViewFormatVersion = 1;
// A constraint not met whose score reaches this is drawn as approximate
// (amber) rather than unmet (red).
inline constexpr double kApproximateScore = 0.9;

// An input the viewer cannot show (a JSON output without the frames, or
// for another skeleton).
struct ViewError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One signer of the page: `output` is a `zebc compile` JSON document,
// `animations` one per sign of it. `label` names the input.
nlohmann::json view(const skeleton::Model& model, const nlohmann::json& output,
                    const std::vector<animation::Animation>& animations, const std::string& label, SourceLines& sources);

// The animations a JSON output written with --frames carries, one per sign.
// Throws ViewError when a sign has no frames or its DOFs are not the
// model's.
std::vector<animation::Animation> animations_of_output(const skeleton::Model& model, const nlohmann::json& output);

// Diagnostics as `zebc check --format json` renders them, as the page
// lists them (code, severity, message, location, source line, notes).
nlohmann::json diagnostic_views(const nlohmann::json& diagnostics, SourceLines& sources);

// The whole page's data: its views (one, two to compare) and settings.
// `watch` is null, or the watch server's {generation, poll_ms}.
nlohmann::json page_data(std::vector<nlohmann::json> views, double acceptance, const nlohmann::json& watch);

}  // namespace zebc::viewer
