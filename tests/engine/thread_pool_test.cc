#include "reach/engine/thread_pool.h"

#include <atomic>
#include <vector>

#include <gtest/gtest.h>

namespace reach {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.thread_count(), threads);
    for (int n : {0, 1, 2, 7, 100, 1000}) {
      for (int grain : {1, 3, 64}) {
        std::vector<std::atomic<int>> hits(n);
        pool.ParallelFor(n, grain, [&](int begin, int end) {
          ASSERT_LE(end - begin, grain);
          for (int i = begin; i < end; ++i) hits[i].fetch_add(1);
        });
        for (int i = 0; i < n; ++i)
          ASSERT_EQ(hits[i].load(), 1) << "threads " << threads << " n " << n << " grain " << grain;
      }
    }
  }
}

TEST(ThreadPool, ManyJobsInARowGiveTheSerialResult) {
  ThreadPool pool(3);
  std::vector<double> parallel(257, 0.0), serial(257, 0.0);
  for (int job = 0; job < 500; ++job) {
    auto step = [&](std::vector<double>& v, int begin, int end) {
      for (int i = begin; i < end; ++i) v[i] = v[i] * 0.5 + i * job;
    };
    pool.ParallelFor(257, 4, [&](int b, int e) { step(parallel, b, e); });
    step(serial, 0, 257);
  }
  EXPECT_EQ(parallel, serial);
}

}  // namespace
}  // namespace reach
