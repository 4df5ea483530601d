// The incremental forward kinematics (forward_kinematics.h): reusing one
// Data over postures that change a few DOFs at a time gives, bit for bit,
// the frames of a full pass on a fresh Data; restricted to some bones, those
// bones' frames bit for bit, the others poisoned until asked for.
#include <cmath>

#include <gtest/gtest.h>

#include "solver_fixture.h"

namespace zebc::testing {
namespace {

void expect_same_frames(const skeleton::Model& m, const kinematics::Data& a, const kinematics::Data& b) {
  for (skeleton::BoneId k : m.bones()) {
    EXPECT_EQ(a.joint_position[k], b.joint_position[k]) << m.bone_name[k];
    EXPECT_EQ(a.joint_rotation[k].coeffs(), b.joint_rotation[k].coeffs()) << m.bone_name[k];
  }
  EXPECT_EQ(a.dof_axis, b.dof_axis);
}

TEST(IncrementalKinematics, MatchesAFullPassBitForBit) {
  const skeleton::Model& m = stdlib_skeleton();
  kinematics::Data reused(m);
  skeleton::Posture q = random_posture(m, 1);
  solver::RandomStream rng(7);
  for (int step = 0; step < 200; ++step) {
    // One DOF (a finger, the trunk, anything), sometimes several, sometimes none.
    const int changes = step % 7 == 0 ? 0 : 1 + step % 3;
    for (int c = 0; c < changes; ++c) {
      const skeleton::DofId k{static_cast<std::uint32_t>(rng.uniform(0, m.dof_count() - 1e-9))};
      const skeleton::Dof& d = m.dofs[k];
      q[k.index] = rng.uniform(d.min_deg, d.max_deg);
    }
    kinematics::forward_kinematics(m, reused, q);
    kinematics::Data fresh(m);
    kinematics::forward_kinematics(m, fresh, q);
    SCOPED_TRACE(step);
    expect_same_frames(m, reused, fresh);
    if (HasFailure()) return;
  }
}

TEST(IncrementalKinematics, AFullPassResetsWhatTheNextCallComparesAgainst) {
  // A posture written into data.posture and computed by the one-argument
  // call is what the next incremental call starts from.
  const skeleton::Model& m = stdlib_skeleton();
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, random_posture(m, 2));
  data.posture = random_posture(m, 3);
  kinematics::forward_kinematics(m, data);
  const skeleton::Posture next = random_posture(m, 4);
  kinematics::forward_kinematics(m, data, next);
  kinematics::Data fresh(m);
  kinematics::forward_kinematics(m, fresh, next);
  expect_same_frames(m, data, fresh);
}

// The bones from the right wrist up, and their ancestors: an arm stage's.
skeleton::PerBone<char> right_arm_up_to_the_wrist(const skeleton::Model& m) {
  skeleton::PerBone<char> bones(m.bone_name.size(), 0);
  const auto wrist = skeleton::find_bone(m, "wrist_r");
  EXPECT_TRUE(wrist.has_value());
  for (skeleton::BoneId b = wrist ? *wrist : skeleton::BoneId(); b.valid(); b = m.parent(b)) bones[b] = 1;
  return bones;
}

TEST(IncrementalKinematics, RestrictedToSomeBonesComputesThoseBitForBitAndPoisonsTheRest) {
  const skeleton::Model& m = stdlib_skeleton();
  const skeleton::PerBone<char> arm = right_arm_up_to_the_wrist(m);
  kinematics::Data reused(m);
  kinematics::forward_kinematics(m, reused, random_posture(m, 5));
  for (int step = 0; step < 20; ++step) {
    const skeleton::Posture q = random_posture(m, static_cast<std::uint64_t>(10 + step));
    // Every other call asks for every bone: the stale ones come back.
    const bool all = step % 2 == 1;
    kinematics::forward_kinematics(m, reused, q, all ? skeleton::PerBone<char>{} : arm);
    kinematics::Data fresh(m);
    kinematics::forward_kinematics(m, fresh, q);
    SCOPED_TRACE(step);
    int poisoned = 0;
    for (skeleton::BoneId k : m.bones()) {
      if (all || arm[k]) {
        EXPECT_EQ(reused.joint_position[k], fresh.joint_position[k]) << m.bone_name[k];
        EXPECT_EQ(reused.joint_rotation[k].coeffs(), fresh.joint_rotation[k].coeffs()) << m.bone_name[k];
      } else {
        // A random posture moves every bone: none is left valid.
        EXPECT_TRUE(std::isnan(reused.joint_position[k].x())) << m.bone_name[k];
        EXPECT_TRUE(std::isnan(reused.joint_rotation[k].w())) << m.bone_name[k];
        ++poisoned;
      }
    }
    if (!all) {
      EXPECT_GT(poisoned, 30);  // both hands' fingers at least
    }
    if (HasFailure()) return;
  }
}

TEST(IncrementalKinematics, AStaleBoneIsRecomputedWhenAskedForEvenIfItsDofsDidNotChange) {
  // The same posture twice: the fingers, left stale by the first
  // (restricted) call, must come back right in the second.
  const skeleton::Model& m = stdlib_skeleton();
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, random_posture(m, 6));
  skeleton::Posture q = random_posture(m, 7);
  kinematics::forward_kinematics(m, data, q, right_arm_up_to_the_wrist(m));
  kinematics::forward_kinematics(m, data, q);
  kinematics::Data fresh(m);
  kinematics::forward_kinematics(m, fresh, q);
  expect_same_frames(m, data, fresh);
}

}  // namespace
}  // namespace zebc::testing
