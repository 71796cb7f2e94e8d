// The forward pass's thread pool: every item exactly once, on any pool size, and a task's
// exception back on the caller.
#include "lm/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace saycan::lm {
namespace {

TEST(ThreadPool, RunsEveryItemOnceOnEveryPoolSize) {
  for (std::size_t threads : {1u, 2u, 3u}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (std::size_t n : {0u, 1u, 2u, 7u, 100u}) {
      std::vector<std::atomic<int>> runs(n);
      std::atomic<bool> thread_in_range = true;
      pool.for_each(n, [&](std::size_t item, std::size_t thread) {
        ++runs[item];
        if (thread >= threads) thread_in_range = false;
      });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i], 1) << threads << " threads, item " << i << " of " << n;
      EXPECT_TRUE(thread_in_range);
    }
  }
  EXPECT_GE(ThreadPool().size(), 1u);
}

// Calls follow each other faster than the workers wake: a late worker must neither take an
// item of a call twice nor miss one.
TEST(ThreadPool, BackToBackCallsRunEveryItemOnce) {
  ThreadPool pool(3);
  std::vector<std::atomic<int>> runs(16);
  for (int call = 1; call <= 20000; ++call) {
    const std::size_t n = 2 + static_cast<std::size_t>(call % 14);
    for (std::size_t i = 0; i < n; ++i) runs[i] = 0;
    // Each call's task adds its own number, so an item run by an earlier call's task shows.
    pool.for_each(n, [&runs, call](std::size_t item, std::size_t) { runs[item] += call; });
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(runs[i], call) << "item " << i;
  }
}

TEST(ThreadPool, RethrowsATasksExceptionAndStaysUsable) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.for_each(50,
                             [](std::size_t item, std::size_t) {
                               if (item == 17) throw std::runtime_error("item 17");
                             }),
               std::runtime_error);
  std::atomic<int> total = 0;
  pool.for_each(10, [&](std::size_t item, std::size_t) { total += static_cast<int>(item); });
  EXPECT_EQ(total, 45);
}

}  // namespace
}  // namespace saycan::lm
