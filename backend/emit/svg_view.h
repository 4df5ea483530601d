// One view of one solved key posture, as an SVG fragment: the skeleton seen
// from the front or from the side, bones as lines and joints as dots (the
// right side, the left side and the midline in three colours), a head
// circle, each Place target as a cross joined to its site by a thin line,
// unmet constraints in red with their score.
#pragma once

#include <string>

#include <Eigen/Core>

#include "backend/compile/solve_module.h"
#include "backend/emit/posture_geometry.h"
#include "backend/skeleton/model.h"
#include "frontend/source/xml_text.h"

namespace zebc::emit {

enum class View : std::uint8_t {
  front,  // facing the signer: the signer's left (+X) on the right, up (+Y) up
  side,   // from the signer's right: forward (+Z) to the right, up up
};

const char* view_name(View v);  // "front", "side"

// The drawing coordinates of a world point (skeleton units): x to the right,
// y up (the view flips y into SVG's downward axis).
Eigen::Vector2d project(View view, const Eigen::Vector3d& world);

// The part of the view's plane a panel shows, in projected skeleton units.
struct ViewWindow {
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();
  bool any = false;  // false until the first point
  void include(const Eigen::Vector2d& p);
  // Grows the window by `fraction` of its size on every side.
  void pad(double fraction);
};

// Everything a view draws (the bones, the head, the Place sites and targets).
void include_posture(View view, const skeleton::Model& model, const PostureGeometry& geometry, ViewWindow& window);
// Only the hands: the bones from each wrist down, and the Place sites and
// targets on them (a close-up where a handshape can be read).
void include_hands(View view, const skeleton::Model& model, const PostureGeometry& geometry, ViewWindow& window);

struct ViewStyle {
  std::string caption;         // written in the view's top left corner
  bool label_targets = false;  // name each unmet Place target and its score
};

// The SVG elements (a <g>) drawing the view into the rectangle at (x, y) of
// size w x h (pixels), `window` scaled to fit with the same scale on both
// axes; what falls outside the rectangle is clipped.
std::string svg_view(View view, const skeleton::Model& model, const compile::SolvedKeyPosture& solved,
                     const PostureGeometry& geometry, const ViewWindow& window, double x, double y, double w,
                     double h, const ViewStyle& style);

}  // namespace zebc::emit
