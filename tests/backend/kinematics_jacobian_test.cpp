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
  for (int k = 0; k < m.dof_count(); ++k) {
    const auto& d = m.dofs[static_cast<std::size_t>(k)];
    q[k] = std::uniform_real_distribution<double>(d.min_deg, d.max_deg)(rng);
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
    std::vector<Matrix3Xd> site_fd(static_cast<std::size_t>(m.site_count()), Matrix3Xd(3, n));
    std::vector<Matrix3Xd> dir_fd(static_cast<std::size_t>(m.bone_count()), Matrix3Xd(3, n));
    std::vector<Matrix3Xd> nrm_fd = dir_fd;
    for (int k = 0; k < n; ++k) {
      auto qp = q, qm = q;
      qp[k] += kStepDeg;
      qm[k] -= kStepDeg;
      forward_kinematics(m, plus, qp);
      forward_kinematics(m, minus, qm);
      for (int s = 0; s < m.site_count(); ++s) {
        const zebc::skeleton::SiteId id(s);
        site_fd[static_cast<std::size_t>(s)].col(k) =
            (zebc::kinematics::site_position(m, plus, id) - zebc::kinematics::site_position(m, minus, id)) / (2 * kStepDeg);
      }
      for (int b = 0; b < m.bone_count(); ++b) {
        const zebc::skeleton::BoneId id(b);
        dir_fd[static_cast<std::size_t>(b)].col(k) =
            (zebc::kinematics::bone_direction(plus, id) - zebc::kinematics::bone_direction(minus, id)) / (2 * kStepDeg);
        nrm_fd[static_cast<std::size_t>(b)].col(k) =
            (zebc::kinematics::bone_normal(plus, id) - zebc::kinematics::bone_normal(minus, id)) / (2 * kStepDeg);
      }
    }
    Matrix3Xd j;
    for (int s = 0; s < m.site_count(); ++s) {
      zebc::kinematics::site_jacobian(m, data, zebc::skeleton::SiteId(s), j);
      EXPECT_LT(relative_error(j, site_fd[static_cast<std::size_t>(s)]), 1e-6) << m.sites[static_cast<std::size_t>(s)].name;
    }
    for (int b = 0; b < m.bone_count(); ++b) {
      zebc::kinematics::bone_vector_jacobian(m, data, zebc::skeleton::BoneId(b), Eigen::Vector3d::UnitX(), j);
      EXPECT_LT(relative_error(j, dir_fd[static_cast<std::size_t>(b)]), 1e-6) << "DIR " << m.bone_name[static_cast<std::size_t>(b)];
      zebc::kinematics::bone_vector_jacobian(m, data, zebc::skeleton::BoneId(b), Eigen::Vector3d::UnitY(), j);
      EXPECT_LT(relative_error(j, nrm_fd[static_cast<std::size_t>(b)]), 1e-6) << "NRM " << m.bone_name[static_cast<std::size_t>(b)];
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
  std::vector<int> dofs;
  for (int k = 0; k < m.dof_count(); k += 3) dofs.push_back(k);
  std::shuffle(dofs.begin(), dofs.end(), rng);
  std::vector<int> column_of(static_cast<std::size_t>(m.dof_count()), -1);
  for (std::size_t c = 0; c < dofs.size(); ++c) column_of[static_cast<std::size_t>(dofs[c])] = static_cast<int>(c);
  Data data(m);
  forward_kinematics(m, data, random_posture(m, rng));
  Matrix3Xd full, some(3, static_cast<Eigen::Index>(dofs.size()));
  const auto expect_columns = [&](const char* what) {
    for (std::size_t c = 0; c < dofs.size(); ++c) {
      EXPECT_EQ(some.col(static_cast<Eigen::Index>(c)), full.col(dofs[c])) << what << " DOF " << dofs[c];
    }
  };
  for (int s = 0; s < m.site_count(); ++s) {
    const zebc::skeleton::SiteId site(s);
    zebc::kinematics::site_jacobian(m, data, site, full);
    some.setConstant(7.0);  // no stale column may survive
    zebc::kinematics::site_jacobian(m, data, site, column_of, some);
    expect_columns("site");
  }
  for (int b = 0; b < m.bone_count(); ++b) {
    const zebc::skeleton::BoneId bone(b);
    const Eigen::Vector3d local = Eigen::Vector3d(0.3, 1, -0.2).normalized();
    zebc::kinematics::bone_vector_jacobian(m, data, bone, local, full);
    some.setConstant(7.0);
    zebc::kinematics::bone_vector_jacobian(m, data, bone, local, column_of, some);
    expect_columns("bone vector");
  }
}

}  // namespace
