// The thumb's CMC complex (docs/anatomy.md section 3): the MCP joint runs on a
// circle as the scaphoid turns, the opposition axis is 9 degrees off the
// forearm, and opposition brings the thumb tip towards the little fingertip.
#include <gtest/gtest.h>

#include "backend/dependencies/thumb_cmc.h"
#include "backend/kinematics/forward_kinematics.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using zebc::kinematics::Data;
using zebc::skeleton::Side;
using zebc::testing::stdlib_skeleton;

class Thumb : public ::testing::TestWithParam<Side> {};

TEST_P(Thumb, McpJointStaysOnACircleAsTheScaphoidTurns) {
  const auto& m = stdlib_skeleton();
  const auto cmc = *zebc::dependencies::thumb_cmc(m, GetParam());
  for (double flexion : {-10.0, 0.0, 7.0}) {
    Data data(m);
    data.posture[cmc.flexion.index] = flexion;
    data.posture[zebc::testing::dof_id(m, std::string("wrist_") + (GetParam() == Side::Left ? "l" : "r") + ".flexion").index] = 30;
    zebc::kinematics::forward_kinematics(m, data);
    const auto first = zebc::dependencies::mcp_circle(m, data, cmc);
    EXPECT_GT(first.radius, 0.2);  // the trapezium puts the MCP well off the axis
    for (double opposition = 0; opposition <= 42; opposition += 3) {
      data.posture[cmc.opposition.index] = opposition;
      zebc::kinematics::forward_kinematics(m, data);
      const auto c = zebc::dependencies::mcp_circle(m, data, cmc);
      EXPECT_NEAR(c.radius, first.radius, 1e-9);
      EXPECT_LT((c.centre - first.centre).norm(), 1e-9);
      EXPECT_LT((c.axis - first.axis).norm(), 1e-9);  // the opposition axis does not move
    }
  }
}

TEST_P(Thumb, OppositionAxisIsNineDegreesOffTheForearm) {
  const auto& m = stdlib_skeleton();
  const auto cmc = *zebc::dependencies::thumb_cmc(m, GetParam());
  Data data(m);
  zebc::kinematics::forward_kinematics(m, data);
  EXPECT_NEAR(zebc::dependencies::opposition_axis_angle(m, data, cmc), 9.0, 1e-4);
  EXPECT_EQ(cmc.axis_angle_deg, 9.0);
}

TEST_P(Thumb, OppositionBringsTheThumbTipTowardsTheLittleFingertip) {
  const auto& m = stdlib_skeleton();
  const auto cmc = *zebc::dependencies::thumb_cmc(m, GetParam());
  const std::string s = GetParam() == Side::Left ? "l" : "r";
  const auto tip = zebc::testing::site_id(m, "T_TIP(" + s + ")");
  const auto little = zebc::testing::site_id(m, "L_TIP(" + s + ")");
  Data data(m);
  double previous = 1e9;
  for (double opposition = 0; opposition <= 42; opposition += 6) {
    data.posture[cmc.opposition.index] = opposition;
    zebc::kinematics::forward_kinematics(m, data);
    const double gap = (zebc::kinematics::site_position(m, data, tip) - zebc::kinematics::site_position(m, data, little)).norm();
    EXPECT_LT(gap, previous) << "opposition " << opposition;
    previous = gap;
  }
  // Opposed, with the thumb and the little finger flexed, the tips nearly meet.
  for (const char* d : {"thumb_1", "thumb_2", "thumb_3"}) data.posture[zebc::testing::dof_id(m, std::string(d) + "_" + s + ".flexion").index] = 40;
  for (const char* d : {"little_1", "little_2"}) data.posture[zebc::testing::dof_id(m, std::string(d) + "_" + s + ".flexion").index] = 60;
  zebc::kinematics::forward_kinematics(m, data);
  const double opposed = (zebc::kinematics::site_position(m, data, tip) - zebc::kinematics::site_position(m, data, little)).norm();
  EXPECT_LT(opposed, previous);
}

INSTANTIATE_TEST_SUITE_P(BothHands, Thumb, ::testing::Values(Side::Left, Side::Right));

}  // namespace
