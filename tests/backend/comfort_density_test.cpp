// Density machinery: histogram bins, Silverman's bandwidth, the KDE
// integrating to 1, normalisation to a mode of 1, and the JSON round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "backend/comfort/comfort_json.h"
#include "backend/comfort/comfort_model.h"
#include "backend/comfort/density.h"

namespace zebc::comfort {
namespace {

std::vector<double> normal_sample(double mean, double sd, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> dist(mean, sd);
  std::vector<double> v(n);
  for (auto& x : v) x = dist(rng);
  return v;
}

TEST(ComfortDensity, HistogramBinsAreWholeMultiplesOfTheStep) {
  std::vector<double> s = {0.05, 0.15, 0.15, -0.05, 1.0};
  Histogram h = make_histogram(s, 0.1, 0.0);
  EXPECT_EQ(h.grid.first, -1);
  EXPECT_NEAR(h.grid.start(), -0.1, 1e-12);
  EXPECT_EQ(h.grid.count, 12u);  // bins -1 .. 10
  EXPECT_EQ(h.counts[0], 1u);    // -0.05
  EXPECT_EQ(h.counts[1], 1u);    // 0.05
  EXPECT_EQ(h.counts[2], 2u);    // 0.15 twice
  EXPECT_EQ(h.counts[11], 1u);   // 1.0 is in [1.0, 1.1)
  EXPECT_EQ(h.total, 5u);
  EXPECT_NEAR(h.grid.centre(1), 0.05, 1e-12);
}

TEST(ComfortDensity, SilvermanBandwidthMatchesTheRule) {
  auto s = normal_sample(10, 5, 20000, 1);
  SampleSummary sum = summarize(s);
  double expected = 0.9 * std::min(sum.stddev, (sum.q75 - sum.q25) / 1.34) * std::pow(20000.0, -0.2);
  EXPECT_DOUBLE_EQ(silverman_bandwidth(sum, 0.1), expected);
  EXPECT_NEAR(expected, 0.9 * 5 * std::pow(20000.0, -0.2), 0.05);
  // Degenerate samples still get a usable kernel.
  std::vector<double> same(100, 3.0);
  EXPECT_DOUBLE_EQ(silverman_bandwidth(summarize(same), 0.1), 0.1);
}

TEST(ComfortDensity, KdeIntegratesToOneAndFollowsTheNormal) {
  auto s = normal_sample(-20, 8, 30000, 2);
  SampleSummary sum = summarize(s);
  double h = silverman_bandwidth(sum, 0.1);
  Histogram hist = make_histogram(s, 0.1, 6 * h);
  std::vector<double> p = gaussian_kde(hist, h);
  double integral = 0;
  for (double v : p) integral += v * hist.grid.step;
  EXPECT_NEAR(integral, 1.0, 1e-6);
  // Near the true density of N(-20, 8) (smoothed by h).
  double sd = std::sqrt(64 + h * h);
  for (double x : {-36.0, -28.0, -20.0, -12.0, -4.0}) {
    auto i = static_cast<std::size_t>(std::floor(x / 0.1) - static_cast<double>(hist.grid.first));
    double truth = std::exp(-0.5 * std::pow((hist.grid.centre(i) + 20) / sd, 2)) / (sd * std::sqrt(2 * M_PI));
    EXPECT_NEAR(p[i], truth, 0.08 * truth + 1e-4) << x;
  }
}

TEST(ComfortDensity, FitNormalisesTheModeToOneAndIntegratesToOne) {
  auto s = normal_sample(15, 6, 20000, 3);
  auto more = normal_sample(-40, 3, 5000, 4);  // a second, smaller mode
  s.insert(s.end(), more.begin(), more.end());
  DofDensity d = fit_dof("elbow_l.flexion", "CMF_z^left_elbow", s);
  ASSERT_EQ(d.comfort.size(), d.grid.count);
  ASSERT_EQ(d.histogram.size(), d.grid.count);
  double peak = 0, integral = 0;
  std::size_t counted = 0;
  for (std::size_t i = 0; i < d.grid.count; ++i) {
    peak = std::max(peak, d.comfort[i]);
    integral += d.comfort[i] * d.peak_density * d.grid.step;
    counted += d.histogram[i];
  }
  EXPECT_DOUBLE_EQ(peak, 1.0);
  EXPECT_NEAR(integral, 1.0, 1e-6);
  EXPECT_EQ(counted, s.size());
  EXPECT_NEAR(d.peak_angle, 15, 1.0);
  EXPECT_GT(d.summary.max, 30);
  // The tails reach (nearly) zero inside the grid.
  EXPECT_LT(d.comfort.front(), 1e-6);
  EXPECT_LT(d.comfort.back(), 1e-6);
}

ComfortModel small_model() {
  ComfortModel m;
  m.provenance.tool = "zebc comfort-fit test";
  m.provenance.data = "synthetic";
  m.provenance.takes = {{"a.bvh", 10, 9, true}, {"b.bvh", 5, 5, false}};
  m.provenance.frames = 14;
  m.provenance.calibration = "a.bvh frame 1";
  m.dofs.push_back(fit_dof("belly.rotation", "CMF_x^belly", normal_sample(0, 5, 2000, 5)));
  m.dofs.push_back(fit_dof("belly.bend", "CMF_y^belly", normal_sample(1, 3, 2000, 6)));
  return m;
}

TEST(ComfortJson, WritesTheSameBytesAndReadsBack) {
  ComfortModel m = small_model();
  std::string a = write_comfort_json(m);
  EXPECT_EQ(a, write_comfort_json(small_model()));
  const ComfortModel back = read_comfort_json(a);
  ASSERT_EQ(back.dofs.size(), 2u);
  EXPECT_EQ(back.provenance.takes.size(), 2u);
  EXPECT_TRUE(back.provenance.takes[0].t_pose_dropped);
  EXPECT_EQ(back.provenance.frames, 14u);
  EXPECT_EQ(back.dofs[1].dof, "belly.bend");
  EXPECT_EQ(back.dofs[1].grid.first, m.dofs[1].grid.first);
  EXPECT_EQ(back.dofs[1].histogram, m.dofs[1].histogram);
  for (std::size_t i = 0; i < m.dofs[1].comfort.size(); ++i)
    EXPECT_NEAR(back.dofs[1].comfort[i], m.dofs[1].comfort[i], 5e-7);
  // Written again from what was read: identical bytes (the format is a fixed point).
  EXPECT_EQ(write_comfort_json(back), a);
}

TEST(ComfortJson, RefusesBrokenFiles) {
  std::string good = write_comfort_json(small_model());
  // The reason a file is refused, from the one exception of data files.
  auto refusal = [](std::string_view text) -> std::string {
    try {
      read_comfort_json(text);
    } catch (const DataError& e) {
      return e.what();
    }
    return "(read without an error)";
  };
  EXPECT_NE(refusal("{").find("invalid JSON"), std::string::npos);
  EXPECT_NE(refusal(R"({"format": "zebc-skeleton"})").find("not a zebc comfort file"), std::string::npos);
  std::string bad = good;
  bad.replace(bad.find("\"bins\": "), 8, "\"bins\": 1");  // the arrays no longer match
  EXPECT_NE(refusal(bad).find("must be arrays of"), std::string::npos) << refusal(bad);
}

}  // namespace
}  // namespace zebc::comfort
