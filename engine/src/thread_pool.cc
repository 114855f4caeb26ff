#include "reach/engine/thread_pool.h"

#include <algorithm>

#include "reach/ik/assert.h"

namespace reach {

ThreadPool::ThreadPool(int threads) {
  REACH_ASSERT(threads >= 1, "ThreadPool: needs at least one thread (the caller's)");
  threads_.reserve(threads - 1);
  for (int i = 1; i < threads; ++i) threads_.emplace_back([this] { WorkerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ThreadPool::RunChunks() {
  for (;;) {
    const int begin = next_.fetch_add(grain_, std::memory_order_relaxed);
    if (begin >= n_) return;
    body_(begin, std::min(n_, begin + grain_));
  }
}

void ThreadPool::WorkerLoop() {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || job_ != seen; });
      if (stop_) return;
      seen = job_;
    }
    RunChunks();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_workers_;
    }
    done_.notify_one();
  }
}

void ThreadPool::ParallelFor(int n, int grain, FunctionRef<void(int, int)> body) {
  REACH_ASSERT(!running_, "ThreadPool::ParallelFor is not reentrant");
  if (n <= 0) return;
  grain = std::max(grain, 1);
  if (threads_.empty() || n <= grain) {
    for (int begin = 0; begin < n; begin += grain) body(begin, std::min(n, begin + grain));
    return;
  }
  running_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = body;
    n_ = n;
    grain_ = grain;
    next_.store(0, std::memory_order_relaxed);
    busy_workers_ = static_cast<int>(threads_.size());
    ++job_;
  }
  wake_.notify_all();
  RunChunks();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_workers_ == 0; });
  }
  running_ = false;
}

}  // namespace reach
