// The incremental forward kinematics (forward_kinematics.h): reusing one
// Data over postures that change a few DOFs at a time gives, bit for bit,
// the frames of a full pass on a fresh Data.
#include <gtest/gtest.h>

#include "solver_fixture.h"

namespace zebc::testing {
namespace {

void expect_same_frames(const skeleton::Model& m, const kinematics::Data& a, const kinematics::Data& b) {
  for (int i = 0; i < m.bone_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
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
      const int k = static_cast<int>(rng.uniform(0, m.dof_count() - 1e-9));
      const skeleton::Dof& d = m.dofs[static_cast<std::size_t>(k)];
      q[k] = rng.uniform(d.min_deg, d.max_deg);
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

}  // namespace
}  // namespace zebc::testing
