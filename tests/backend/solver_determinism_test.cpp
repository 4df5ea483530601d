// The same seed gives the same bytes whatever the number of threads.
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "solver_fixture.h"

namespace zebc::testing {
namespace {

void append(std::string& out, const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }

std::string bytes(const solver::Solution& s) {
  std::string out;
  append(out, s.posture.data(), sizeof(double) * static_cast<std::size_t>(s.posture.size()));
  append(out, &s.ik_score, sizeof s.ik_score);
  append(out, &s.comfort, sizeof s.comfort);
  for (const solver::ConstraintResult& c : s.constraints) {
    append(out, &c.score, sizeof c.score);
    append(out, &c.residual, sizeof c.residual);
    out += c.met ? 'm' : '-';
  }
  for (skeleton::DofId d : s.at_limit) append(out, &d.index, sizeof d.index);
  const solver::SolveStatistics& st = s.stats;
  for (int v : {st.subproblems, st.explored, st.refined, st.iterations, static_cast<int>(st.from_exploration)}) {
    append(out, &v, sizeof v);
  }
  return out;
}

solver::Problem two_hands(const skeleton::Model& m) {
  const KnownPosture known(m, random_posture(m, 99));
  solver::Problem p;
  p.constraints = {known.place("PA(r)"), known.along_dir("palm(r)"), known.place("I_TIP(l)"),
                   known.along_nrm("palm(l)")};
  return p;
}

TEST(SolverDeterminism, SameSeedSameBytesWithOneAndTwoJobs) {
  const skeleton::Model& m = stdlib_skeleton();
  for (bool first : {false, true}) {
    solver::SolverParams params;
    params.seed = 12345;
    params.stop_at_first_accepted = first;
    params.refine_count = 6;
    params.jobs = 1;
    const std::string one = bytes(solver::solve(m, two_hands(m), params));
    params.jobs = 2;
    const std::string two = bytes(solver::solve(m, two_hands(m), params));
    params.jobs = 3;
    const std::string three = bytes(solver::solve(m, two_hands(m), params));
    EXPECT_EQ(one, two) << "stop_at_first_accepted " << first;
    EXPECT_EQ(one, three);
    params.jobs = 1;
    EXPECT_EQ(one, bytes(solver::solve(m, two_hands(m), params))) << "run to run";
  }
}

TEST(SolverDeterminism, SequenceIsThreadIndependentAndSeedSensitive) {
  const skeleton::Model& m = stdlib_skeleton();
  std::vector<solver::Problem> keys;
  for (int i = 0; i < 3; ++i) {
    solver::Problem p;
    const KnownPosture known(m, random_posture(m, 300 + static_cast<std::uint64_t>(i)));
    p.constraints = {known.place("PA(r)")};  // under-constrained: exploration matters
    keys.push_back(p);
  }
  solver::SolverParams params;
  params.seed = 7;
  params.continuity = 0;
  auto run = [&](int jobs, std::uint64_t seed) {
    params.jobs = jobs;
    params.seed = seed;
    std::string out;
    for (const solver::Solution& s : solver::solve_sequence(m, keys, params)) out += bytes(s);
    return out;
  };
  EXPECT_EQ(run(1, 7), run(2, 7));
  EXPECT_NE(run(1, 7), run(1, 8));
}

}  // namespace
}  // namespace zebc::testing
