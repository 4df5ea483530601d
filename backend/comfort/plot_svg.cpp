#include "backend/comfort/plot_svg.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "frontend/source/xml_text.h"

namespace zebc::comfort {
namespace {

std::string group_of(const std::string& dof) {
  std::string bone = dof.substr(0, dof.find('.'));
  if (bone.size() > 2 && (bone.ends_with("_l") || bone.ends_with("_r"))) bone.resize(bone.size() - 2);
  return bone;
}

std::string title_of(const std::string& group) {
  if (group == "belly") return "Belly: lower spine segment (thesis figure 30)";
  if (group == "waist") return "Waist: middle spine segment (thesis figure 31)";
  if (group == "thorax") return "Thorax: upper spine segment (thesis figure 32)";
  if (group == "elbow") return "Elbow (thesis figure 33)";
  if (group == "clavicle") return "Clavicle (thesis figure 34)";
  if (group == "shoulder") return "Shoulder, gleno-humeral (thesis figure 35)";
  return group;
}

// A "nice" tick spacing giving about 4-8 ticks over `span` degrees.
double tick_step(double span) {
  for (double s : {5.0, 10.0, 15.0, 30.0, 45.0, 60.0, 90.0})
    if (span / s <= 8) return s;
  return 180.0;
}

constexpr double kPanelW = 420, kPanelH = 240;
constexpr double kLeft = 52, kRight = 14, kTop = 30, kBottom = 40;
constexpr double kYMax = 1.15;  // comfort scale; taller histogram bars are clipped

// A panel's coordinates: angles a0..a1 across, comfort 0..kYMax up.
struct PanelScale {
  double x0, y0, a0, a1;
  double pw = kPanelW - kLeft - kRight, ph = kPanelH - kTop - kBottom;
  double x(double deg) const { return x0 + kLeft + (deg - a0) / (a1 - a0) * pw; }
  double y(double c) const { return y0 + kTop + ph - std::min(c, kYMax) / kYMax * ph; }
};

// The histogram at 1 degree, on the density scale: count / (n * width) /
// peak, its bars starting on whole degrees.
std::string histogram_bars(const DofDensity& d, const PanelScale& at) {
  const double per_bar = 1.0;
  const double n = static_cast<double>(std::max<std::size_t>(d.summary.count, 1));
  std::size_t bins_per_bar = static_cast<std::size_t>(std::lround(per_bar / d.grid.step));
  if (bins_per_bar == 0) bins_per_bar = 1;
  long long first_bar = static_cast<long long>(std::floor(d.grid.start() / per_bar));
  long long last_bar = static_cast<long long>(std::floor(d.grid.end() / per_bar));
  std::string bars;
  for (long long b = first_bar; b <= last_bar; ++b) {
    double left = static_cast<double>(b) * per_bar, right = left + per_bar;
    if (right <= at.a0 || left >= at.a1) continue;
    std::size_t count = 0;
    for (std::size_t k = 0; k < bins_per_bar; ++k) {
      long long i = static_cast<long long>(std::llround(left / d.grid.step)) + static_cast<long long>(k) - d.grid.first;
      if (i >= 0 && i < static_cast<long long>(d.histogram.size())) count += d.histogram[static_cast<std::size_t>(i)];
    }
    if (count == 0) continue;
    double c = static_cast<double>(count) / (n * per_bar) / d.peak_density;
    bars += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/>\n", at.x(left), at.y(c),
                        at.x(right) - at.x(left), at.y(0) - at.y(c));
  }
  return "<g class=\"h\">\n" + bars + "</g>\n";
}

// The axes, their ticks and labels.
std::string axes(const PanelScale& at) {
  std::string s = fmt::format("<path class=\"a\" d=\"M{:.2f},{:.2f} L{:.2f},{:.2f} L{:.2f},{:.2f}\"/>\n", at.x(at.a0),
                              at.y(kYMax), at.x(at.a0), at.y(0), at.x(at.a1), at.y(0));
  const double step = tick_step(at.a1 - at.a0);
  for (double t = std::ceil(at.a0 / step) * step; t <= at.a1 + 1e-9; t += step) {
    s += fmt::format("<path class=\"a\" d=\"M{:.2f},{:.2f} L{:.2f},{:.2f}\"/>\n", at.x(t), at.y(0), at.x(t), at.y(0) + 4);
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" class=\"x\">{:.0f}</text>\n", at.x(t), at.y(0) + 16,
                     t == 0 ? 0.0 : t);
  }
  for (double c : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    s += fmt::format("<path class=\"a\" d=\"M{:.2f},{:.2f} L{:.2f},{:.2f}\"/>\n", at.x(at.a0) - 4, at.y(c), at.x(at.a0),
                     at.y(c));
    s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" class=\"y\">{:.2f}</text>\n", at.x(at.a0) - 6, at.y(c) + 4, c);
  }
  s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" class=\"x\">angle (degrees)</text>\n", at.x((at.a0 + at.a1) / 2),
                   at.y(0) + 32);
  return s;
}

std::string panel(const DofDensity& d, double x0, double y0) {
  // Show the central part of the grid: where the density exceeds 1e-4.
  std::size_t lo = 0, hi = d.comfort.size() - 1;
  while (lo < hi && d.comfort[lo] < 1e-4) ++lo;
  while (hi > lo && d.comfort[hi] < 1e-4) --hi;
  const PanelScale at{x0, y0, std::floor(d.grid.centre(lo) / 5.0) * 5.0 - 5.0,
                      std::ceil(d.grid.centre(hi) / 5.0) * 5.0 + 5.0};
  std::string s;
  s += fmt::format("<g>\n<text x=\"{:.1f}\" y=\"{:.1f}\" class=\"t\">{} ({})</text>\n", x0 + kLeft,
                   y0 + kTop - 10, xml_escape(d.dof), xml_escape(d.variable));
  s += histogram_bars(d, at);
  std::string path;  // the density
  for (std::size_t i = lo; i <= hi; ++i) {
    double a = d.grid.centre(i);
    path += fmt::format("{}{:.2f},{:.2f}", i == lo ? "M" : " L", at.x(a), at.y(d.comfort[i]));
  }
  s += fmt::format("<path class=\"d\" d=\"{}\"/>\n", path);
  s += axes(at);
  s += fmt::format(
      "<text x=\"{:.2f}\" y=\"{:.2f}\" class=\"s\">mode {:.1f} deg, h = {:.2f} deg, 5-95%: {:.1f} .. {:.1f}</text>\n",
      x0 + kPanelW - kRight, y0 + kTop + 4, d.peak_angle, d.bandwidth, d.summary.q05, d.summary.q95);
  s += "</g>\n";
  return s;
}

}  // namespace

std::vector<PlotGroup> plot_groups(const ComfortModel& model) {
  std::vector<PlotGroup> groups;
  for (const auto& d : model.dofs) {
    std::string g = group_of(d.dof);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const PlotGroup& p) { return p.name == g; });
    if (it == groups.end()) {
      groups.push_back({g, title_of(g), {}});
      it = groups.end() - 1;
    }
    it->dofs.push_back(&d);
  }
  return groups;
}

std::string group_svg(const PlotGroup& group, const Provenance& provenance) {
  // Left and right side of a DOF side by side: two columns when the group is sided.
  bool sided = std::any_of(group.dofs.begin(), group.dofs.end(), [](const DofDensity* d) {
    std::string bone = d->dof.substr(0, d->dof.find('.'));
    return bone.ends_with("_l") || bone.ends_with("_r");
  });
  const std::size_t cols = sided ? 2 : 1;
  const std::size_t rows = (group.dofs.size() + cols - 1) / cols;
  const double header = 46, footer = 22;
  const double width = kPanelW * static_cast<double>(cols), height = header + kPanelH * static_cast<double>(rows) + footer;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">\n",
      width, height, width, height);
  s += "<style>text{font-family:sans-serif;font-size:11px;fill:#222}.t{font-size:12px;font-weight:bold}"
       ".x{text-anchor:middle}.y{text-anchor:end}.s{text-anchor:end;fill:#555;font-size:10px}"
       ".T{font-size:15px;font-weight:bold}.h rect{fill:#c8c8c8;stroke:none}"
       ".d{fill:none;stroke:#1f4e9a;stroke-width:1.6}.a{fill:none;stroke:#222;stroke-width:1}</style>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += fmt::format("<text x=\"12\" y=\"22\" class=\"T\">{}</text>\n", xml_escape(group.title));
  s += fmt::format(
      "<text x=\"12\" y=\"38\">grey: histogram of the angles (1 degree bars); blue: Gaussian kernel density "
      "(Silverman bandwidth h), both divided by the density's maximum</text>\n");
  // Order: a row per movement, left side in the first column.
  std::vector<const DofDensity*> order = group.dofs;
  if (sided) {
    std::stable_sort(order.begin(), order.end(), [](const DofDensity* a, const DofDensity* b) {
      auto movement = [](const DofDensity* d) { return d->dof.substr(d->dof.find('.')); };
      return movement(a) < movement(b);
    });
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    double x0 = kPanelW * static_cast<double>(i % cols), y0 = header + kPanelH * static_cast<double>(i / cols);
    s += panel(*order[i], x0, y0);
  }
  s += fmt::format("<text x=\"12\" y=\"{:.0f}\" class=\"s\" style=\"text-anchor:start\">{} frames from {} takes "
                   "({}), {}</text>\n",
                   height - 8, provenance.frames, provenance.takes.size(), xml_escape(provenance.data),
                   xml_escape(provenance.tool));
  s += "</svg>\n";
  return s;
}

}  // namespace zebc::comfort
