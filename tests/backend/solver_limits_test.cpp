// No returned posture ever violates a joint range, whatever the targets
// (reachable or not, consistent or not), on both skeletons and both methods.
#include <gtest/gtest.h>

#include "solver_fixture.h"

namespace zebc::testing {
namespace {

Eigen::Vector3d random_vector(solver::RandomStream& rng, double scale) {
  return Eigen::Vector3d(rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale));
}

TEST(SolverLimits, RandomProblemsNeverLeaveTheRanges) {
  const skeleton::Model& m = stdlib_skeleton();
  kinematics::Data rest(m);
  kinematics::forward_kinematics(m, rest, skeleton::rest_posture(m));
  const Eigen::Vector3d chest = kinematics::site_position(m, rest, site_id(m, "ST"));
  const char* sites[] = {"PA(r)", "PA(l)", "I_TIP(r)", "T_TIP(l)", "WR(r)", "EL(l)"};
  const char* vectors[] = {"palm(r)", "palm(l)", "forearm(r)", "head", "index(l,1)"};
  solver::RandomStream rng(77);
  solver::SolverParams params;
  params.exploration_count = 16;
  params.refine_count = 2;
  params.max_iterations = 20;
  for (int trial = 0; trial < 40; ++trial) {
    solver::Problem p;
    p.start = random_posture(m, 500 + static_cast<std::uint64_t>(trial));
    const int count = 1 + static_cast<int>(rng.uniform() * 4);
    for (int c = 0; c < count; ++c) {
      if (rng.uniform() < 0.5) {
        const char* site = sites[static_cast<std::size_t>(rng.uniform() * 6)];
        p.constraints.push_back(solver::place(m, site_id(m, site), solver::Target::fixed(chest + random_vector(rng, 12)), site));
      } else {
        const skeleton::BoneAxes v = bone_axes(m, vectors[static_cast<std::size_t>(rng.uniform() * 5)]);
        const solver::Target t = solver::Target::fixed(random_vector(rng, 1).normalized());
        p.constraints.push_back(rng.uniform() < 0.7 ? solver::orient_along(solver::Subject::direction(v), t)
                                                    : solver::orient_perp(solver::Subject::normal(v), t));
      }
    }
    params.method = trial % 2 ? solver::Method::jacobian_transpose : solver::Method::damped_least_squares;
    params.seed = static_cast<std::uint64_t>(trial);
    const solver::Solution s = solver::solve(m, p, params);
    ASSERT_TRUE(dependencies::within_ranges(m, s.posture)) << "trial " << trial;
    for (zebc::skeleton::DofId k : m.dofs.ids()) {
      const skeleton::Dof& d = m.dofs[k];
      ASSERT_GE(s.posture[k.index], d.min_deg) << d.name << " trial " << trial;
      ASSERT_LE(s.posture[k.index], d.max_deg) << d.name << " trial " << trial;
    }
  }
}

TEST(SolverLimits, KdlArmJointsStayWithinLimitsAndReportTheOnesOnABound) {
  const skeleton::Model& m = kdl_arm();
  solver::RandomStream rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    solver::Problem p;
    p.constraints = {solver::place(m, site_id(m, "PALM"), solver::Target::fixed(random_vector(rng, 14)), "palm")};
    solver::SolverParams params;
    params.exploration_count = 8;
    params.refine_count = 2;
    params.seed = static_cast<std::uint64_t>(trial);
    const solver::Solution s = solver::solve(m, p, params);
    ASSERT_TRUE(dependencies::within_ranges(m, s.posture, 0.0)) << "trial " << trial;
    for (skeleton::DofId d : s.at_limit) {
      const double v = s.posture[d.index];
      EXPECT_TRUE(std::abs(v - m.dof(d).min_deg) < 1e-6 || std::abs(v - m.dof(d).max_deg) < 1e-6) << m.dof(d).name;
    }
  }
}

}  // namespace
}  // namespace zebc::testing
