// A fixed-partition parallel loop: item i goes to worker i % workers, so each
// worker's scratch state is its own and results written per item do not
// depend on the number of threads.
//
// The workers are kept between calls (one pool per calling thread): a key
// posture runs a dozen loops of 1-2 ms in all, and starting threads for each
// cost a fifth of that.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace zebc::solver {

class WorkerPool {
 public:
  explicit WorkerPool(int jobs);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int jobs() const { return static_cast<int>(threads_.size()) + 1; }
  // body(item, worker) for every item in [0, count), on min(jobs, count)
  // workers, the calling thread being worker 0; returns when all are done.
  // The first exception a worker throws is rethrown here.
  void run(int count, const std::function<void(int, int)>& body);

 private:
  void work(int w);

  std::mutex mutex_;
  std::condition_variable start_, done_;
  std::vector<std::thread> threads_;
  const std::function<void(int, int)>* body_ = nullptr;
  int count_ = 0, workers_ = 0, pending_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

// The calling thread's pool of `jobs` workers (made, or remade for another
// count, on first use).
WorkerPool& worker_pool(int jobs);

// Calls body(item, worker) for every item in [0, count); worker < jobs.
template <class Body>
void parallel_for(int count, int jobs, Body&& body) {
  if (jobs <= 1 || count <= 1) {
    for (int i = 0; i < count; ++i) body(i, 0);
    return;
  }
  const std::function<void(int, int)> f = [&body](int i, int w) { body(i, w); };
  worker_pool(jobs).run(count, f);
}

}  // namespace zebc::solver
