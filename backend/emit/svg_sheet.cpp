#include "backend/emit/svg_sheet.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "backend/emit/key_posture_times.h"
#include "backend/emit/posture_geometry.h"
#include "backend/emit/svg_view.h"
#include "ir/passes/names.h"

namespace zebc::emit {
namespace {

// Layout, in pixels.
constexpr double kMargin = 16;
constexpr double kViewW = 250, kViewH = 300, kHandsH = 220, kViewGap = 8;
constexpr double kPanelPad = 8, kPanelHeader = 36;
constexpr int kUnmetLines = 6;
constexpr double kLine = 12;
constexpr double kPanelW = 2 * kViewW + kViewGap + 2 * kPanelPad;
constexpr double kPanelH =
    kPanelHeader + kViewH + kViewGap + kHandsH + kPanelPad + (kUnmetLines + 1) * kLine + kPanelPad;
constexpr double kSignHeader = 58;

std::string shorten(const std::string& s, std::size_t n) {
  if (s.size() <= n) return s;
  std::size_t cut = n;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 sequence
  return s.substr(0, cut) + "\u2026";
}

// How a constraint reads in the list of unmet ones: `Place @T_TIP(r)`, and
// the macro it comes from (`in #wrench`).
std::string constraint_text(const ir::Sign& sign, const compile::SolvedKeyPosture& k, std::size_t i) {
  if (i >= k.problem.ids.size()) return k.solution.constraints[i].label;
  const ir::Constraint& c = sign.constraint(k.problem.ids[i]);
  std::string text = ir::describe(c);
  for (const ir::ExpansionFrame& f : c.expansion)
    if (!f.macro.empty()) {
      text += " (in #" + f.macro + ")";
      break;
    }
  return text;
}

std::string legend(double x, double y) {
  std::string out;
  const struct {
    const char* colour;
    const char* text;
    bool cross;
  } items[] = {{"#1f5fbf", "right side", false}, {"#d9730d", "left side", false}, {"#5a5a5a", "spine, head", false},
               {"#2e7d32", "target met", true},   {"#d62728", "target unmet (score)", true}};
  for (const auto& it : items) {
    if (it.cross)
      out += fmt::format("<path d=\"M{:.1f} {:.1f}l8 8m0 -8l-8 8\" stroke=\"{}\" stroke-width=\"1.5\"/>\n", x, y - 8, it.colour);
    else
      out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"3\"/>\n", x,
                         y - 4, x + 14, y - 4, it.colour);
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#333\">{}</text>\n", x + 19, y, it.text);
    x += 130;
  }
  return out;
}

// The panel's heading: its number, its time, its scores.
std::string panel_heading(const compile::SolvedKeyPosture& k, const KeyPostureTime& t, const SvgOptions& o, double px,
                          double py) {
  std::size_t met = 0;
  for (const auto& r : k.solution.constraints) met += r.met;
  std::string out = fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"14\" font-weight=\"bold\" fill=\"#111\">key posture {}</text>\n",
      px + kPanelPad, py + 18, k.key_posture + 1);
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#444\">t = {:.2f} s, holds {:.2f} s ({} + {} units)</text>\n",
                     px + kPanelPad + 125, py + 18, t.start * o.time_unit_s, t.duration * o.time_unit_s,
                     fmt::format("{:g}", t.start), fmt::format("{:g}", t.duration));
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"{}\">IK score {:.3f}, comfort {:.3f}, {}/{} constraints met</text>\n",
                     px + kPanelPad, py + 31, k.solution.accepted ? "#2e7d32" : "#d62728", k.solution.ik_score,
                     k.solution.comfort, met, k.solution.constraints.size());
  return out;
}

// The four views: the body front and side on the sign's frames, the hands
// close up, framed on this key posture's hands.
std::string panel_views(const Compilation& c, const compile::SolvedKeyPosture& k, const PostureGeometry& g,
                        const ViewWindow& front, const ViewWindow& side, double px, double vy) {
  const double right = px + kPanelPad + kViewW + kViewGap;
  std::string out = svg_view(View::front, c.model, k, g, front, px + kPanelPad, vy, kViewW, kViewH, {"front", false});
  out += svg_view(View::side, c.model, k, g, side, right, vy, kViewW, kViewH,
                  {"side (from the signer's right, forward \u2192)", false});
  ViewWindow hands_front, hands_side;
  include_hands(View::front, c.model, g, hands_front);
  include_hands(View::side, c.model, g, hands_side);
  hands_front.pad(0.08);
  hands_side.pad(0.08);
  const double hy = vy + kViewH + kViewGap;
  out += svg_view(View::front, c.model, k, g, hands_front, px + kPanelPad, hy, kViewW, kHandsH, {"hands, front", true});
  out += svg_view(View::side, c.model, k, g, hands_side, right, hy, kViewW, kHandsH, {"hands, side", true});
  return out;
}

// The unmet constraints under the views (at most kUnmetLines, then a
// count), or "every constraint met".
std::string panel_unmet(const ir::Sign& sign, const compile::SolvedKeyPosture& k, double x, double ly) {
  std::size_t unmet = 0;
  for (const auto& r : k.solution.constraints) unmet += !r.met;
  if (unmet == 0)
    return fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#2e7d32\">every constraint met</text>\n", x, ly);
  std::string out;
  int lines = 0;
  for (std::size_t ci = 0; ci < k.solution.constraints.size(); ++ci) {
    const solver::ConstraintResult& r = k.solution.constraints[ci];
    if (r.met) continue;
    if (lines == kUnmetLines) {
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#d62728\">\u2026 and {} more unmet</text>\n", x,
                         ly, unmet - static_cast<std::size_t>(lines));
      break;
    }
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#d62728\">unmet: {} \u2014 score {:.3f}, off by {:.2f} {}{}</text>\n",
                       x, ly, xml_escape(shorten(constraint_text(sign, k, ci), 64)), r.score, r.residual,
                       r.kind == solver::ConstraintKind::Place ? "cm" : "deg", r.out_of_reach ? " (out of reach)" : "");
    ly += kLine;
    ++lines;
  }
  return out;
}

std::string sign_sheet(const Compilation& c, const compile::SolvedSign& solved, const SvgOptions& o, double top,
                       int columns) {
  const ir::Sign& sign = c.module.signs[solved.sign];
  std::vector<PostureGeometry> geometry;
  ViewWindow front, side;
  for (const compile::SolvedKeyPosture& k : solved.key_postures) {
    geometry.push_back(posture_geometry(c.model, k));
    include_posture(View::front, c.model, geometry.back(), front);
    include_posture(View::side, c.model, geometry.back(), side);
  }
  front.pad(0.05);
  side.pad(0.05);

  const double total = sign_duration(sign);
  std::string out = fmt::format("<g class=\"sign\">\n");
  // The line after the name flows from it (a tspan): no estimate of the
  // bold name's width can hold for every font and gloss.
  out += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\"><tspan font-size=\"20\" font-weight=\"bold\" fill=\"#111\">[{}]</tspan>"
      "<tspan dx=\"12\" font-size=\"12\" fill=\"#444\">{} key posture{}, {:.2f} s; {}-handed signer</tspan></text>\n",
      kMargin, top + 22, xml_escape(sign.name), solved.key_postures.size(), solved.key_postures.size() == 1 ? "" : "s",
      total * o.time_unit_s, sign.handedness == ir::Handedness::Right ? "right" : "left");
  out += legend(kMargin, top + 46);

  const std::vector<KeyPostureTime> times = key_posture_times(sign);
  for (std::size_t i = 0; i < solved.key_postures.size(); ++i) {
    const compile::SolvedKeyPosture& k = solved.key_postures[i];
    const double px = kMargin + static_cast<double>(i % static_cast<std::size_t>(columns)) * (kPanelW + kMargin);
    const double py = top + kSignHeader + static_cast<double>(i / static_cast<std::size_t>(columns)) * (kPanelH + kMargin);
    out += fmt::format("<g class=\"key-posture\">\n<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" rx=\"6\" fill=\"#fff\" stroke=\"#bbb\"/>\n",
                       px, py, kPanelW, kPanelH);
    out += panel_heading(k, times[k.key_posture], o, px, py);
    out += panel_views(c, k, geometry[i], front, side, px, py + kPanelHeader);
    out += panel_unmet(sign, k, px + kPanelPad, py + kPanelHeader + kViewH + kViewGap + kHandsH + kPanelPad + kLine);
    out += "</g>\n";
  }
  out += "</g>\n";
  return out;
}

}  // namespace

std::string contact_sheet_svg(const Compilation& c, const SvgOptions& o) {
  const int columns = std::max(1, o.columns);
  double width = 2 * kMargin + kPanelW, height = kMargin;
  std::string body;
  for (const compile::SolvedSign& s : c.solved.signs) {
    const std::size_t n = s.key_postures.size();
    const std::size_t cols = std::min<std::size_t>(std::max<std::size_t>(n, 1), static_cast<std::size_t>(columns));
    const std::size_t rows = (n + cols - 1) / cols;
    width = std::max(width, kMargin + static_cast<double>(cols) * (kPanelW + kMargin));
    width = std::max(width, 2 * kMargin + 5 * 130.0);  // the legend
    body += sign_sheet(c, s, o, height, columns);
    height += kSignHeader + static_cast<double>(rows) * (kPanelH + kMargin) + kMargin;
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\">\n",
      width, height);
  out += fmt::format("<rect width=\"{:.0f}\" height=\"{:.0f}\" fill=\"#f4f4f0\"/>\n", width, height);
  out += body;
  out += "</svg>\n";
  return out;
}

}  // namespace zebc::emit
