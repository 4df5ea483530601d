// The solver's parallel loop (backend/solver/parallel.h): every item once, on
// the worker i % workers, the pool reused across calls and job counts, and a
// worker's exception rethrown to the caller rather than ending the process.
#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "backend/solver/parallel.h"

namespace zebc::testing {
namespace {

TEST(ParallelFor, EveryItemOnceOnItsFixedWorker) {
  for (int jobs : {1, 2, 3, 8}) {
    for (int count : {0, 1, 2, 5, 65}) {
      std::vector<int> seen(static_cast<std::size_t>(count), 0), worker(static_cast<std::size_t>(count), -1);
      solver::parallel_for(count, jobs, [&](int i, int w) {
        ++seen[static_cast<std::size_t>(i)];
        worker[static_cast<std::size_t>(i)] = w;
      });
      const int workers = jobs <= 1 || count <= 1 ? 1 : std::min(jobs, count);
      for (int i = 0; i < count; ++i) {
        EXPECT_EQ(seen[static_cast<std::size_t>(i)], 1) << "jobs " << jobs << " item " << i;
        EXPECT_EQ(worker[static_cast<std::size_t>(i)], i % workers) << "jobs " << jobs << " item " << i;
      }
    }
  }
}

TEST(ParallelFor, ThePoolRunsManyCallsInARow) {
  std::atomic<long> sum = 0;
  for (int call = 0; call < 2000; ++call) {
    solver::parallel_for(4, 2, [&](int i, int) { sum += i; });
  }
  EXPECT_EQ(sum.load(), 2000L * 6);
}

TEST(ParallelFor, AWorkersExceptionReachesTheCaller) {
  // Item 1 runs on worker 1 (a pool thread), item 2 on the caller.
  for (int bad : {1, 2}) {
    EXPECT_THROW(solver::parallel_for(4, 2,
                                      [&](int i, int) {
                                        if (i == bad) throw std::runtime_error("expression nested too deep");
                                      }),
                 std::runtime_error);
  }
  // And the pool still works afterwards.
  std::atomic<int> n = 0;
  solver::parallel_for(10, 2, [&](int, int) { ++n; });
  EXPECT_EQ(n.load(), 10);
}

}  // namespace
}  // namespace zebc::testing
