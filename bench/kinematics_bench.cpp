// The solver's hot path on the standard skeleton: forward kinematics of a
// whole posture, a site Jacobian, and applying the joint dependencies.
#include <benchmark/benchmark.h>

#include <random>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/data.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/kinematics/jacobians.h"
#include "backend/skeleton/load.h"

namespace {

const zebc::skeleton::Model& model() {
  static const auto m = zebc::skeleton::load_model(std::string(ZEBC_SOURCE_DIR) + "/stdlib/skeleton.json");
  return m;
}

zebc::skeleton::Posture random_posture(std::mt19937& rng) {
  const auto& m = model();
  zebc::skeleton::Posture q(m.dof_count());
  for (zebc::skeleton::DofId k : m.dofs.ids()) {
    const auto& d = m.dofs[k];
    q[k.index] = std::uniform_real_distribution<double>(d.min_deg, d.max_deg)(rng);
  }
  return q;
}

void BM_ForwardKinematics(benchmark::State& state) {
  std::mt19937 rng(1);
  zebc::kinematics::Data data(model());
  data.posture = random_posture(rng);
  for (auto _ : state) {
    zebc::kinematics::forward_kinematics(model(), data);
    benchmark::DoNotOptimize(data.joint_position.back());
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_SiteJacobian(benchmark::State& state) {
  std::mt19937 rng(2);
  zebc::kinematics::Data data(model());
  zebc::kinematics::forward_kinematics(model(), data, random_posture(rng));
  const auto site = *zebc::skeleton::find_site(model(), "I_TIP(r)");
  Eigen::Matrix3Xd j(3, model().dof_count());
  for (auto _ : state) {
    zebc::kinematics::site_jacobian(model(), data, site, j);
    benchmark::DoNotOptimize(j.data());
  }
}
BENCHMARK(BM_SiteJacobian);

void BM_ApplyAllDependencies(benchmark::State& state) {
  std::mt19937 rng(3);
  const auto q0 = random_posture(rng);
  for (auto _ : state) {
    auto q = q0;
    zebc::dependencies::apply_all_dependencies(model(), q);
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_ApplyAllDependencies);

}  // namespace

BENCHMARK_MAIN();
