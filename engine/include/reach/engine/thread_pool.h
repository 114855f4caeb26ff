// A small fixed thread pool for ticking characters in parallel. Owned by the
// caller (no global pool); the calling thread works too. ParallelFor
// allocates nothing: the job is a FunctionRef and indices are handed out by
// an atomic counter, so which thread runs an index varies but every index
// runs exactly once. Results are identical to a serial loop as long as the
// body for one index touches only that index's data.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "reach/ik/function_ref.h"

namespace reach {

class ThreadPool {
 public:
  // A ParallelFor runs on `threads` threads (>= 1): the caller's and
  // threads - 1 workers (1: serially, on the caller's).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Threads that run a ParallelFor: the workers plus the caller.
  int thread_count() const { return static_cast<int>(threads_.size()) + 1; }

  // Calls body(begin, end) on disjoint ranges covering [0, n), in chunks of
  // `grain` indices (>= 1), and returns when all have run. Not reentrant:
  // one ParallelFor at a time per pool (REACH_ASSERT).
  void ParallelFor(int n, int grain, FunctionRef<void(int begin, int end)> body);

 private:
  void WorkerLoop();
  void RunChunks();

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  uint64_t job_ = 0;        // generation of the current job (guarded by mutex_)
  int busy_workers_ = 0;    // workers still inside the current job (guarded)
  bool stop_ = false;       // guarded
  bool running_ = false;    // a ParallelFor is in progress (caller side)
  FunctionRef<void(int, int)> body_;
  int n_ = 0, grain_ = 1;
  std::atomic<int> next_{0};
};

}  // namespace reach
