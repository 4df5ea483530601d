// The building blocks of transitions: the Accel easing curve and the Arc path.
#include <cmath>

#include <gtest/gtest.h>

#include "backend/animation/arc_path.h"
#include "backend/animation/easing.h"

namespace zebc::animation {
namespace {

TEST(Easing, EndsAtZeroAndOneForEveryAccel) {
  for (double k : {-3.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0}) {
    EXPECT_DOUBLE_EQ(eased_progress(0.0, k), 0.0) << k;
    EXPECT_DOUBLE_EQ(eased_progress(1.0, k), 1.0) << k;
    EXPECT_DOUBLE_EQ(eased_progress(-0.5, k), 0.0) << "clamped";
    EXPECT_DOUBLE_EQ(eased_progress(1.5, k), 1.0) << "clamped";
  }
}

TEST(Easing, ZeroIsLinearPositiveAcceleratesNegativeDecelerates) {
  for (double t = 0.05; t < 1.0; t += 0.05) {
    EXPECT_NEAR(eased_progress(t, 0.0), t, 1e-15);
    EXPECT_LT(eased_progress(t, 1.0), t);   // behind at first: starts slow
    EXPECT_GT(eased_progress(t, -1.0), t);  // ahead at first: starts fast
    EXPECT_NEAR(eased_progress(t, 1.0), t * t, 1e-15);
    EXPECT_NEAR(eased_progress(t, -1.0), 1 - (1 - t) * (1 - t), 1e-15);
  }
}

TEST(Easing, MonotonicWithSpeedBelowTheBound) {
  for (double k : {-2.0, -1.0, 0.0, 1.0, 3.0}) {
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
      const double a = eased_progress(static_cast<double>(i) / n, k);
      const double b = eased_progress(static_cast<double>(i + 1) / n, k);
      EXPECT_GE(b, a);
      EXPECT_LE((b - a) * n, max_easing_speed(k) + 1e-9) << k;
    }
  }
}

TEST(ArcPath, ZeroBulgeIsTheStraightSegment) {
  const ArcPath path({0, 0, 0}, {2, 4, 6}, {0, 0, 0});
  EXPECT_TRUE(path.straight());
  EXPECT_TRUE(path.point(0.25).isApprox(Eigen::Vector3d(0.5, 1, 1.5)));
}

TEST(ArcPath, BulgeMakesACircleThroughTheMovedMidpoint) {
  const Eigen::Vector3d from(0, 0, 0), to(2, 0, 0), bulge(0, 1, 0);  // a half circle of radius 1
  const ArcPath path(from, to, bulge);
  ASSERT_FALSE(path.straight());
  EXPECT_TRUE(path.point(0).isApprox(from));
  EXPECT_TRUE(path.point(1).isApprox(to));
  EXPECT_NEAR((path.point(0.5) - Eigen::Vector3d(1, 1, 0)).norm(), 0, 1e-12);
  for (double s = 0; s <= 1.0; s += 0.125) {
    EXPECT_NEAR((path.point(s) - Eigen::Vector3d(1, 0, 0)).norm(), 1.0, 1e-12) << s;
    EXPECT_GE(path.point(s).y(), -1e-12) << "stays on the bulge's side";
  }
}

TEST(ArcPath, ShallowBulgeStaysNearTheChordAndPassesThroughTheMidpoint) {
  const Eigen::Vector3d from(0, 0, 0), to(0, 0, 4), bulge(0.5, 0, 0);
  const ArcPath path(from, to, bulge);
  EXPECT_NEAR((path.point(0.5) - Eigen::Vector3d(0.5, 0, 2)).norm(), 0, 1e-12);
  for (int i = 1; i < 10; ++i) {
    const double s = i / 10.0;
    EXPECT_GT(path.point(s).x(), 0) << s;
    EXPECT_LE(path.point(s).x(), 0.5 + 1e-12) << s;
  }
}

}  // namespace
}  // namespace zebc::animation
