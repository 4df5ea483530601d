#include "backend/solver/parallel.h"

namespace zebc::solver {

WorkerPool::WorkerPool(int jobs) {
  for (int w = 1; w < jobs; ++w) threads_.emplace_back([this, w] { work(w); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::work(int w) {
  std::uint64_t seen = 0;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    start_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    const std::function<void(int, int)>& body = *body_;
    const int count = count_, workers = workers_;
    lock.unlock();
    std::exception_ptr error;
    if (w < workers) {
      try {
        for (int i = w; i < count; i += workers) body(i, w);
      } catch (...) {
        error = std::current_exception();
      }
    }
    lock.lock();
    if (error && !error_) error_ = error;
    if (--pending_ == 0) done_.notify_one();
  }
}

void WorkerPool::run(int count, const std::function<void(int, int)>& body) {
  const int workers = jobs() < count ? jobs() : count;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    count_ = count;
    workers_ = workers;
    pending_ = static_cast<int>(threads_.size());
    error_ = nullptr;
    ++generation_;
  }
  start_.notify_all();
  std::exception_ptr error;
  try {
    for (int i = 0; i < count; i += workers) body(i, 0);
  } catch (...) {
    error = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  if (!error) error = error_;
  body_ = nullptr;
  lock.unlock();
  if (error) std::rethrow_exception(error);
}

WorkerPool& worker_pool(int jobs) {
  thread_local std::unique_ptr<WorkerPool> pool;
  if (!pool || pool->jobs() != jobs) {
    pool.reset();
    pool = std::make_unique<WorkerPool>(jobs);
  }
  return *pool;
}

}  // namespace zebc::solver
