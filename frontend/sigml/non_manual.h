// A sign's non-manual features as SiGML gives them: what an imported sign
// carries to its outputs (the JSON's `imported` object) without animating it.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace zebc::sigml {

// One feature element of a `sign_nonmanual` tier (mouthing, facial
// expression, eye gaze, head, body, shoulders).
struct NonManualFeature {
  std::string tier;     // the tier element: `mouthing_tier`, `head_tier`, ...
  std::string feature;  // the feature element: `mouth_picture`, `head_movement`, ...
  std::vector<std::pair<std::string, std::string>> attributes;  // in the file's order
  friend bool operator==(const NonManualFeature&, const NonManualFeature&) = default;
};

}  // namespace zebc::sigml
