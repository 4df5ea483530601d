// The same DOF values on both sides give mirror-image postures: left/right
// mirroring of frames and DOF signs keeps every movement's anatomical meaning.
#include <gtest/gtest.h>

#include <random>

#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using zebc::kinematics::Data;
using zebc::testing::stdlib_skeleton;

TEST(KinematicsMirror, SameAnglesOnBothSidesGiveMirroredSites) {
  const auto& m = stdlib_skeleton();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Data data(m);
    // Random angles for the left side, copied to the right; the spine stays at
    // rest (it is one midline chain, not mirrored).
    for (zebc::skeleton::DofId k : m.dofs.ids()) {
      const auto& dof = m.dofs[k];
      if (dof.name.find("_l.") == std::string::npos) continue;
      std::uniform_real_distribution<double> u(dof.min_deg, dof.max_deg);
      data.posture[k.index] = u(rng);
      std::string right = dof.name;
      right[right.find("_l.") + 1] = 'r';
      data.posture[zebc::testing::dof_id(m, right).index] = data.posture[k.index];
    }
    zebc::kinematics::forward_kinematics(m, data);
    for (zebc::skeleton::SiteId s : m.sites.ids()) {
      const std::string& name = m.sites[s].name;
      const auto open = name.find("(l");
      if (open == std::string::npos) continue;
      std::string other = name;
      other[open + 1] = 'r';
      Eigen::Vector3d p = zebc::kinematics::site_position(m, data, s);
      p.x() = -p.x();
      EXPECT_LT((zebc::kinematics::site_position(m, data, zebc::testing::site_id(m, other)) - p).norm(), 1e-9)
          << name << " trial " << trial;
    }
  }
}

}  // namespace
