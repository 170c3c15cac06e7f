#include "rdopt/solver/support/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace rdopt::solver {
namespace {

// Every index runs exactly once, on a worker in [0, workers), over many
// runs of one pool (n of 0, fewer and more indices than workers), and each
// run returns only when all its tasks are done.
TEST(ThreadPool, RunsEveryIndexOnceAndWaitsForAll) {
  for (const int workers : {1, 2, 4}) {
    ThreadPool pool(workers);
    EXPECT_EQ(pool.size(), workers);
    for (const std::size_t n : {0, 1, 3, 100, 1000}) {
      std::vector<std::atomic<int>> runs(n);
      std::atomic<int> bad_worker = 0;
      pool.run(n, [&](std::size_t i, int w) {
        runs[i].fetch_add(1);
        if (w < 0 || w >= workers) bad_worker.fetch_add(1);
      });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << "index " << i << " of " << n;
      EXPECT_EQ(bad_worker.load(), 0);
    }
  }
}

// One worker runs on the caller's thread; more run on threads of their own.
TEST(ThreadPool, OneWorkerIsTheCallersThread) {
  const std::thread::id caller = std::this_thread::get_id();
  ThreadPool one(1);
  std::thread::id ran;
  one.run(1, [&](std::size_t, int) { ran = std::this_thread::get_id(); });
  EXPECT_EQ(ran, caller);
  ThreadPool two(2);
  std::vector<std::thread::id> ids(50);
  two.run(ids.size(), [&](std::size_t i, int) { ids[i] = std::this_thread::get_id(); });
  for (const auto& id : ids) EXPECT_NE(id, caller);
}

// A task's exception reaches the caller after the run; the pool stays usable.
TEST(ThreadPool, RethrowsATasksExceptionAndStaysUsable) {
  ThreadPool pool(2);
  std::atomic<int> done = 0;
  EXPECT_THROW(pool.run(20,
                        [&](std::size_t i, int) {
                          if (i == 7) throw std::runtime_error("task 7");
                          done.fetch_add(1);
                        }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 19);  // the others still ran
  std::atomic<long> sum = 0;
  pool.run(10, [&](std::size_t i, int) { sum.fetch_add(static_cast<long>(i)); });
  EXPECT_EQ(sum.load(), 45);
}

}  // namespace
}  // namespace rdopt::solver
