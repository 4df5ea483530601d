// Analytic Jacobians against central finite differences at random postures:
// every site, and the DIR/NRM vectors of every bone (relative error < 1e-6).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/kinematics/jacobians.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using Eigen::Matrix3Xd;
using zebc::kinematics::Data;
using zebc::kinematics::forward_kinematics;
using zebc::testing::stdlib_skeleton;

constexpr double kStepDeg = 1e-3;

zebc::skeleton::Posture random_posture(const zebc::skeleton::Model& m, std::mt19937& rng) {
  zebc::skeleton::Posture q(m.dof_count());
  for (zebc::skeleton::DofId k : m.dofs.ids()) {
    const auto& d = m.dofs[k];
    q[k.index] = std::uniform_real_distribution<double>(d.min_deg, d.max_deg)(rng);
  }
  return q;
}

double relative_error(const Matrix3Xd& analytic, const Matrix3Xd& numeric) {
  return (analytic - numeric).norm() / std::max(numeric.norm(), 1e-12);
}

TEST(KinematicsJacobian, SitesAndBoneVectorsMatchCentralDifferences) {
  const auto& m = stdlib_skeleton();
  std::mt19937 rng(2024);
  const int n = m.dof_count();
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = random_posture(m, rng);
    Data data(m), plus(m), minus(m);
    forward_kinematics(m, data, q);
    // Finite differences of every site and bone vector, one DOF at a time.
    zebc::IndexedVector<zebc::skeleton::SiteTag, Matrix3Xd> site_fd(m.sites.size(), Matrix3Xd(3, n));
    zebc::skeleton::PerBone<Matrix3Xd> dir_fd(m.bone_name.size(), Matrix3Xd(3, n));
    zebc::skeleton::PerBone<Matrix3Xd> nrm_fd = dir_fd;
    for (int k = 0; k < n; ++k) {
      auto qp = q, qm = q;
      qp[k] += kStepDeg;
      qm[k] -= kStepDeg;
      forward_kinematics(m, plus, qp);
      forward_kinematics(m, minus, qm);
      for (zebc::skeleton::SiteId id : m.sites.ids()) {
        site_fd[id].col(k) =
            (zebc::kinematics::site_position(m, plus, id) - zebc::kinematics::site_position(m, minus, id)) / (2 * kStepDeg);
      }
      for (zebc::skeleton::BoneId id : m.bones()) {
        dir_fd[id].col(k) =
            (zebc::kinematics::bone_direction(plus, id) - zebc::kinematics::bone_direction(minus, id)) / (2 * kStepDeg);
        nrm_fd[id].col(k) =
            (zebc::kinematics::bone_normal(plus, id) - zebc::kinematics::bone_normal(minus, id)) / (2 * kStepDeg);
      }
    }
    Matrix3Xd j;
    for (zebc::skeleton::SiteId s : m.sites.ids()) {
      zebc::kinematics::site_jacobian(m, data, s, j);
      EXPECT_LT(relative_error(j, site_fd[s]), 1e-6) << m.sites[s].name;
    }
    for (zebc::skeleton::BoneId b : m.bones()) {
      zebc::kinematics::bone_vector_jacobian(m, data, b, Eigen::Vector3d::UnitX(), j);
      EXPECT_LT(relative_error(j, dir_fd[b]), 1e-6) << "DIR " << m.bone_name[b];
      zebc::kinematics::bone_vector_jacobian(m, data, b, Eigen::Vector3d::UnitY(), j);
      EXPECT_LT(relative_error(j, nrm_fd[b]), 1e-6) << "NRM " << m.bone_name[b];
    }
  }
}

TEST(KinematicsJacobian, ADofOutsideTheChainHasAZeroColumn) {
  const auto& m = stdlib_skeleton();
  Data data(m);
  forward_kinematics(m, data);
  Matrix3Xd j;
  zebc::kinematics::site_jacobian(m, data, zebc::testing::site_id(m, "PA(l)"), j);
  EXPECT_EQ(j.cols(), m.dof_count());
  EXPECT_TRUE(j.col(zebc::testing::dof_id(m, "elbow_r.flexion").index).isZero());
  EXPECT_TRUE(j.col(zebc::testing::dof_id(m, "index_1_l.flexion").index).isZero());
  EXPECT_FALSE(j.col(zebc::testing::dof_id(m, "elbow_l.flexion").index).isZero());
}

TEST(KinematicsJacobian, SomeColumnsOnlyAreTheFullJacobiansColumnsBitForBit) {
  // Every third DOF, in a shuffled column order: each column must be its
  // DOF's column of the full Jacobian, whether that DOF moves the point or not.
  const auto& m = stdlib_skeleton();
  std::mt19937 rng(7);
  std::vector<zebc::skeleton::DofId> dofs;
  for (zebc::skeleton::DofId k : m.dofs.ids())
    if (k.index % 3 == 0) dofs.push_back(k);
  std::shuffle(dofs.begin(), dofs.end(), rng);
  zebc::skeleton::PerDof<int> column_of(m.dofs.size(), -1);
  for (std::size_t c = 0; c < dofs.size(); ++c) column_of[dofs[c]] = static_cast<int>(c);
  Data data(m);
  forward_kinematics(m, data, random_posture(m, rng));
  Matrix3Xd full, some(3, static_cast<Eigen::Index>(dofs.size()));
  const auto expect_columns = [&](const char* what) {
    for (std::size_t c = 0; c < dofs.size(); ++c) {
      EXPECT_EQ(some.col(static_cast<Eigen::Index>(c)), full.col(dofs[c].index)) << what << " DOF " << dofs[c].index;
    }
  };
  for (zebc::skeleton::SiteId site : m.sites.ids()) {
    zebc::kinematics::site_jacobian(m, data, site, full);
    some.setConstant(7.0);  // no stale column may survive
    zebc::kinematics::site_jacobian(m, data, site, column_of, some);
    expect_columns("site");
  }
  for (zebc::skeleton::BoneId bone : m.bones()) {
    const Eigen::Vector3d local = Eigen::Vector3d(0.3, 1, -0.2).normalized();
    zebc::kinematics::bone_vector_jacobian(m, data, bone, local, full);
    some.setConstant(7.0);
    zebc::kinematics::bone_vector_jacobian(m, data, bone, local, column_of, some);
    expect_columns("bone vector");
  }
}

}  // namespace
