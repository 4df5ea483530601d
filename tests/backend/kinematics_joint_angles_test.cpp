// dofs_from_local_rotation inverts local_rotation on every bone.
#include <gtest/gtest.h>

#include <random>

#include "backend/kinematics/forward_kinematics.h"
#include "backend/kinematics/joint_angles.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

TEST(KinematicsJointAngles, LocalRotationRoundTripsThroughTheDofs) {
  const auto& m = zebc::testing::stdlib_skeleton();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    zebc::skeleton::Posture q(m.dof_count());
    for (zebc::skeleton::DofId k : m.dofs.ids()) {
      const auto& d = m.dofs[k];
      q[k.index] = std::uniform_real_distribution<double>(d.min_deg, d.max_deg)(rng);
      // Away from the gimbal lock of the z-y-x split, where the angles are not unique.
      if (d.axis == zebc::skeleton::Axis::y && std::abs(std::abs(q[k.index]) - 90) < 1) q[k.index] = 80;
    }
    zebc::skeleton::Posture back = zebc::skeleton::Posture::Zero(m.dof_count());
    for (zebc::skeleton::BoneId bone : m.bones()) {
      zebc::kinematics::dofs_from_local_rotation(m, bone, zebc::kinematics::local_rotation(m, q, bone), back);
      const auto want = zebc::kinematics::local_rotation(m, q, bone);
      const auto got = zebc::kinematics::local_rotation(m, back, bone);
      EXPECT_LT(want.angularDistance(got), 1e-9) << m.bone_name[bone];
    }
    for (zebc::skeleton::DofId k : m.dofs.ids()) {
      const auto& d = m.dofs[k];
      EXPECT_NEAR(back[k.index], q[k.index], 1e-6) << d.name;  // the solution within the ranges is the original
    }
  }
}

}  // namespace
