#include "backend/emit/svg_view.h"

#include <algorithm>
#include <functional>
#include <optional>

#include <fmt/format.h>

#include "backend/kinematics/forward_kinematics.h"

namespace zebc::emit {
namespace {

// Colours a linguist can tell apart (also in grey print: different lightness).
constexpr const char* kRight = "#1f5fbf";    // the signer's right side: blue
constexpr const char* kLeft = "#d9730d";     // the left side: orange
constexpr const char* kMidline = "#5a5a5a";  // spine, neck, head
constexpr const char* kMet = "#2e7d32";      // a met constraint's target: green
constexpr const char* kUnmet = "#d62728";    // an unmet constraint: red

const char* side_colour(skeleton::Side s) {
  switch (s) {
    case skeleton::Side::Right: return kRight;
    case skeleton::Side::Left: return kLeft;
    case skeleton::Side::None: break;
  }
  return kMidline;
}

// Bones shorter than this (skeleton units) are phalanges and carpal bones:
// drawn thinner so that a handshape stays legible.
constexpr double kHandBoneLength = 0.6;

// The head circle: centred half-way along the head bone.
struct Head {
  Eigen::Vector3d centre;
  double radius = 0;
};
std::optional<Head> head_of(const skeleton::Model& model, const PostureGeometry& g) {
  const auto head = skeleton::find_bone(model, "head");
  if (!head) return std::nullopt;
  const Eigen::Vector3d a = g.data.joint_position[*head], b = g.bone_end[*head];
  const double length = (b - a).norm();
  return Head{(a + b) / 2, std::max(length * 0.45, 0.5)};
}

// The sites and targets of the Place constraints (orientations are
// directions, not points); with `keep`, only those whose site's bone it accepts.
void include_place_targets(View view, const skeleton::Model& model, const PostureGeometry& g,
                           const std::function<bool(skeleton::BoneId)>& keep, ViewWindow& window) {
  for (const ConstraintGeometry& c : g.constraints) {
    if (!c.place || (keep && !keep(model.site(c.site).bone))) continue;
    window.include(project(view, c.subject));
    window.include(project(view, c.target));
  }
}

// Depth towards the viewer, to draw far bones first.
double depth(View view, const Eigen::Vector3d& p) { return view == View::front ? p.z() : -p.x(); }

}  // namespace

const char* view_name(View v) { return v == View::front ? "front" : "side"; }

Eigen::Vector2d project(View view, const Eigen::Vector3d& world) {
  return view == View::front ? Eigen::Vector2d(world.x(), world.y()) : Eigen::Vector2d(world.z(), world.y());
}

void ViewWindow::include(const Eigen::Vector2d& p) {
  if (!any) {
    min = max = p;
    any = true;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void ViewWindow::pad(double fraction) {
  const Eigen::Vector2d margin = (max - min) * fraction;
  min -= margin;
  max += margin;
}

void include_posture(View view, const skeleton::Model& model, const PostureGeometry& g, ViewWindow& window) {
  for (skeleton::BoneId b : model.bones()) {
    window.include(project(view, g.data.joint_position[b]));
    window.include(project(view, g.bone_end[b]));
  }
  if (auto head = head_of(model, g)) {
    const Eigen::Vector2d c = project(view, head->centre);
    window.include(c + Eigen::Vector2d(head->radius, head->radius));
    window.include(c - Eigen::Vector2d(head->radius, head->radius));
  }
  include_place_targets(view, model, g, {}, window);
}

void include_hands(View view, const skeleton::Model& model, const PostureGeometry& g, ViewWindow& window) {
  std::vector<skeleton::BoneId> wrists;
  for (const char* name : {"wrist_l", "wrist_r"})
    if (auto w = skeleton::find_bone(model, name)) wrists.push_back(*w);
  auto in_hand = [&](skeleton::BoneId b) {
    return std::any_of(wrists.begin(), wrists.end(), [&](skeleton::BoneId w) { return skeleton::is_ancestor_or_self(model, w, b); });
  };
  for (skeleton::BoneId b : model.bones()) {
    if (!in_hand(b)) continue;
    window.include(project(view, g.data.joint_position[b]));
    window.include(project(view, g.bone_end[b]));
  }
  include_place_targets(view, model, g, in_hand, window);
}

namespace {

// World points to the rectangle's pixels: the window scaled to fit and
// centred.
struct Canvas {
  View view;
  Eigen::Vector2d origin, window_min, window_max;
  double scale = 1;

  Canvas(View v, const ViewWindow& window, double x, double y, double w, double h)
      : view(v), window_min(window.min), window_max(window.max) {
    const Eigen::Vector2d size = window.max - window.min;
    scale = std::min(w / std::max(size.x(), 1e-9), h / std::max(size.y(), 1e-9));
    origin = {x + (w - size.x() * scale) / 2, y + (h - size.y() * scale) / 2};
  }
  Eigen::Vector2d operator()(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d q = project(view, p);
    return {origin.x() + (q.x() - window_min.x()) * scale, origin.y() + (window_max.y() - q.y()) * scale};
  }
};

std::string line_svg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* colour, std::string_view rest) {
  return fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" {}/>\n", a.x(), a.y(),
                     b.x(), b.y(), colour, rest);
}

// The head as a circle, with the nose (side) or the eyes (front) saying
// which way the face looks.
std::string head_svg(const skeleton::Model& model, const PostureGeometry& g, const Canvas& px) {
  const std::optional<Head> head = head_of(model, g);
  if (!head) return "";
  const Eigen::Vector2d c = px(head->centre);
  std::string out = fmt::format(
      "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#f1ece4\" stroke=\"{}\" stroke-width=\"1.5\"/>\n", c.x(),
      c.y(), head->radius * px.scale, kMidline);
  if (px.view == View::side) {
    const Eigen::Vector2d n = px(head->centre + Eigen::Vector3d(0, 0, head->radius * 1.15));
    return out + fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"2\" fill=\"{}\"/>\n", n.x(), n.y(), kMidline);
  }
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector2d e = px(head->centre + Eigen::Vector3d(side * head->radius * 0.35, head->radius * 0.15, 0));
    out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"1.5\" fill=\"{}\"/>\n", e.x(), e.y(), kMidline);
  }
  return out;
}

// Every bone but the head, far ones first.
std::string bones_svg(const skeleton::Model& model, const PostureGeometry& g, const Canvas& px) {
  const auto bones = model.bones();
  std::vector<skeleton::BoneId> order(bones.begin(), bones.end());
  std::stable_sort(order.begin(), order.end(), [&](skeleton::BoneId a, skeleton::BoneId b) {
    return depth(px.view, g.data.joint_position[a] + g.bone_end[a]) <
           depth(px.view, g.data.joint_position[b] + g.bone_end[b]);
  });
  const auto head = skeleton::find_bone(model, "head");
  std::string out;
  for (skeleton::BoneId b : order) {
    if (head && b == *head) continue;  // drawn as the circle
    const Eigen::Vector2d a = px(g.data.joint_position[b]), e = px(g.bone_end[b]);
    const bool hand = model.bone_length[b] < kHandBoneLength;
    const char* colour = side_colour(model.bone_side[b]);
    // A joint away from its parent's end (a finger's base on the palm, a
    // clavicle on the thorax): join it to the parent's joint, thinly.
    const skeleton::BoneId parent = model.bone_parent[b];
    if (parent.valid() && (g.data.joint_position[b] - g.bone_end[parent]).norm() > 0.05)
      out += line_svg(px(g.data.joint_position[parent]), a, colour, "stroke-width=\"0.8\" stroke-opacity=\"0.6\"");
    out += line_svg(a, e, colour, fmt::format("stroke-width=\"{}\" stroke-linecap=\"round\"", hand ? "1.3" : "3"));
    out += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{}\" fill=\"{}\"/>\n", a.x(), a.y(), hand ? "1.1" : "2.4", colour);
  }
  return out;
}

// A Place: the line from the site to its target, a cross at the target,
// labelled when unmet (and asked).
std::string place_svg(const skeleton::Model& model, const solver::Constraint& c, const solver::ConstraintResult& r,
                      const ConstraintGeometry& cg, const Canvas& px, const ViewStyle& style) {
  const bool unmet = !r.met;
  const char* colour = unmet ? kUnmet : kMet;
  const Eigen::Vector2d s = px(cg.subject), t = px(cg.target);
  const double arm = unmet ? 4 : 2.5;
  std::string out = line_svg(s, t, colour, "stroke-width=\"0.6\"");
  out += fmt::format("<path d=\"M{:.2f} {:.2f}L{:.2f} {:.2f}M{:.2f} {:.2f}L{:.2f} {:.2f}\" stroke=\"{}\" stroke-width=\"{}\"/>\n",
                     t.x() - arm, t.y() - arm, t.x() + arm, t.y() + arm, t.x() - arm, t.y() + arm, t.x() + arm,
                     t.y() - arm, colour, unmet ? "1.6" : "0.9");
  if (unmet && style.label_targets)
    out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"9\" fill=\"{}\">{} {:.2f}</text>\n", t.x() + 5,
                       t.y() - 4, colour, xml_escape(model.site(c.subject.site).name), r.score);
  return out;
}

// An unmet orientation: the subject vector (solid) from its bone's joint,
// half a skeleton unit long, and for `along` the target direction (dashed);
// a `_|_` target is a plane, not drawn.
std::string orientation_svg(const solver::Constraint& c, const ConstraintGeometry& cg, const Canvas& px) {
  const Eigen::Vector2d a = px(cg.anchor), s = px(cg.anchor + 0.5 * cg.subject), t = px(cg.anchor + 0.5 * cg.target);
  std::string out = line_svg(a, s, kUnmet, "stroke-width=\"1.2\"");
  if (c.kind == solver::ConstraintKind::OrientAlong)
    out += line_svg(a, t, kUnmet, "stroke-width=\"1.2\" stroke-dasharray=\"3 2\"");
  return out;
}

// Met targets first, so that the red ones are drawn on top.
std::string constraints_svg(const skeleton::Model& model, const compile::SolvedKeyPosture& solved,
                            const PostureGeometry& g, const Canvas& px, const ViewStyle& style) {
  const auto& results = solved.solution.constraints;
  const auto& constraints = solved.problem.problem.constraints;
  std::string out;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < results.size() && i < constraints.size() && i < g.constraints.size(); ++i) {
      const bool unmet = !results[i].met;
      if (unmet != (pass == 1)) continue;
      if (constraints[i].kind == solver::ConstraintKind::Place)
        out += place_svg(model, constraints[i], results[i], g.constraints[i], px, style);
      else if (unmet)
        out += orientation_svg(constraints[i], g.constraints[i], px);
    }
  }
  return out;
}

}  // namespace

std::string svg_view(View view, const skeleton::Model& model, const compile::SolvedKeyPosture& solved,
                     const PostureGeometry& g, const ViewWindow& window, double x, double y, double w, double h,
                     const ViewStyle& style) {
  const Canvas px(view, window, x, y, w, h);
  // Clip paths need a document-unique id: the rectangle's corner is one.
  const std::string clip = fmt::format("clip-{:.0f}-{:.0f}", x, y);
  std::string out = fmt::format("<g class=\"view {}\">\n", view_name(view));
  out += fmt::format("<clipPath id=\"{}\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/></clipPath>\n",
                     clip, x, y, w, h);
  out += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#fbfbf8\" stroke=\"#ddd\"/>\n",
                     x, y, w, h);
  out += fmt::format("<g clip-path=\"url(#{})\">\n", clip);
  out += head_svg(model, g, px);
  out += bones_svg(model, g, px);
  out += constraints_svg(model, solved, g, px, style);
  out += "</g>\n";
  out += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\" fill=\"#777\">{}</text>\n", x + 4, y + 12,
                     xml_escape(style.caption));
  out += "</g>\n";
  return out;
}

}  // namespace zebc::emit
