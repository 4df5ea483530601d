// Scoring: comfort is 1 at the mode and falls off away from it; the posture
// score is the geometric mean of the per-DOF values, the raw product their
// product; DOFs outside the model are not scored.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "backend/comfort/comfort_json.h"
#include "backend/comfort/scoring.h"

namespace zebc::comfort {
namespace {

std::vector<double> normal_sample(double mean, double sd, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> dist(mean, sd);
  std::vector<double> v(n);
  for (auto& x : v) x = dist(rng);
  return v;
}

ComfortModel model() {
  ComfortModel m;
  m.dofs.push_back(fit_dof("waist.rotation", "CMF_x^waist", normal_sample(0, 10, 20000, 11)));
  m.dofs.push_back(fit_dof("elbow_l.flexion", "CMF_z^left_elbow", normal_sample(60, 25, 20000, 12)));
  return m;
}

TEST(ComfortScoring, OneAtTheModeFallingOffAway) {
  ComfortModel m = model();
  std::vector<std::string> layout = {"waist.rotation", "elbow_l.flexion"};
  ComfortScorer scorer(m, layout);
  const double mode = m.dofs[0].peak_angle;
  EXPECT_NEAR(scorer.dof_comfort(0, mode), 1.0, 1e-12);
  double previous = 1.0;
  for (double d = 2; d <= 40; d += 2) {
    double c = scorer.dof_comfort(0, mode + d);
    EXPECT_LT(c, previous) << d;
    previous = c;
  }
  EXPECT_NEAR(scorer.dof_comfort(0, mode + 10), std::exp(-0.5), 0.05);  // about one sd
  // Far outside the data: the floor, not zero.
  EXPECT_DOUBLE_EQ(scorer.dof_comfort(0, 500), kComfortFloor);
  EXPECT_DOUBLE_EQ(scorer.dof_comfort(0, -500), kComfortFloor);
  EXPECT_DOUBLE_EQ(scorer.dof_comfort(0, std::nan("")), kComfortFloor);
}

TEST(ComfortScoring, GeometricMeanAndRawProduct) {
  ComfortModel m = model();
  std::vector<std::string> layout = {"waist.rotation", "neck.flexion", "elbow_l.flexion"};
  ComfortScorer scorer(m, layout);
  EXPECT_EQ(scorer.size(), 3u);
  EXPECT_EQ(scorer.scored_count(), 2u);
  EXPECT_FALSE(scorer.scored(1));
  EXPECT_DOUBLE_EQ(scorer.dof_comfort(1, 45), 1.0);
  std::vector<double> posture = {12.0, 80.0, 100.0};
  double c0 = scorer.dof_comfort(0, 12.0), c2 = scorer.dof_comfort(2, 100.0);
  PostureComfort r = scorer.score(posture);
  EXPECT_EQ(r.dofs, 2u);
  EXPECT_NEAR(r.raw_product, c0 * c2, 1e-12);
  EXPECT_NEAR(r.geometric_mean, std::sqrt(c0 * c2), 1e-12);
  EXPECT_LT(r.geometric_mean, 1.0);
  std::vector<double> at_modes = {m.dofs[0].peak_angle, 0.0, m.dofs[1].peak_angle};
  EXPECT_NEAR(scorer.score(at_modes).geometric_mean, 1.0, 1e-12);
  EXPECT_THROW(scorer.score(std::vector<double>{1.0}), std::invalid_argument);
}

TEST(ComfortScoring, TheCommittedModelScoresOneAtEveryMode) {
  std::string path = std::string(ZEBC_SOURCE_DIR) + "/stdlib/comfort.json";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const comfort::ComfortModel model = comfort::read_comfort_json(text);
  EXPECT_EQ(model.dofs.size(), 23u);
  std::vector<std::string> layout;
  std::vector<double> modes;
  for (const auto& d : model.dofs) {
    layout.push_back(d.dof);
    modes.push_back(d.peak_angle);
    // Integrates to 1 before normalisation (up to the file's 6 decimals).
    double integral = 0;
    for (double c : d.comfort) integral += c * d.peak_density * d.grid.step;
    EXPECT_NEAR(integral, 1.0, 2e-3) << d.dof;
  }
  ComfortScorer scorer(model, layout);
  EXPECT_NEAR(scorer.score(modes).geometric_mean, 1.0, 1e-9);
  for (std::size_t i = 0; i < layout.size(); ++i) {
    EXPECT_NEAR(scorer.dof_comfort(i, modes[i]), 1.0, 1e-9) << layout[i];
    EXPECT_LT(scorer.dof_comfort(i, modes[i] + 90), 0.5) << layout[i];
  }
}

}  // namespace
}  // namespace zebc::comfort
