// The thread pool: every index runs exactly once, the lowest index's exception is the one
// rethrown (after every task has run), the pool stays usable afterwards, and many small jobs in a
// row neither lose nor repeat work.

#include "columba/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace columba {
namespace {

TEST(ThreadPool, SizeCountsTheCallingThread) {
  EXPECT_EQ(ThreadPool(1).size(), 1);
  EXPECT_EQ(ThreadPool(3).size(), 3);
  EXPECT_EQ(ThreadPool(0).size(), ThreadPool::hardware_threads());
  EXPECT_GE(ThreadPool::hardware_threads(), 1);
}

void expect_every_index_once(ThreadPool& pool, std::size_t count) {
  std::vector<std::atomic<int>> hits(count);
  pool.parallel_for(count, [&](std::size_t i) { hits[i].fetch_add(1); });
  for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << "index " << i;
}

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  for (const int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    for (const std::size_t count : {0u, 1u, 2u, 3u, 150u, 10007u}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", count " + std::to_string(count));
      expect_every_index_once(pool, count);
    }
  }
}

TEST(ThreadPool, UsesMoreThanOneThreadWhenItHasThem) {
  ThreadPool pool(2);
  const auto caller = std::this_thread::get_id();
  std::atomic<bool> elsewhere{false};
  std::atomic<int> started{0};
  // Each task waits (briefly) for the other, so both threads must be working at once.
  pool.parallel_for(2, [&](std::size_t) {
    started.fetch_add(1);
    for (int spin = 0; spin < 2000000 && started.load() < 2; ++spin) std::this_thread::yield();
    if (std::this_thread::get_id() != caller) elsewhere = true;
  });
  EXPECT_EQ(started.load(), 2);
  EXPECT_TRUE(elsewhere.load());
}

TEST(ThreadPool, RethrowsTheLowestIndexExceptionAfterEveryTaskRan) {
  ThreadPool pool(4);
  for (int round = 0; round < 50; ++round) {
    std::atomic<int> ran{0};
    try {
      pool.parallel_for(1000, [&](std::size_t i) {
        ran.fetch_add(1);
        if (i == 900 || i == 17 || i == 5 || i == 999) throw std::runtime_error(std::to_string(i));
      });
      FAIL() << "nothing rethrown";
    } catch (const std::runtime_error& e) {
      ASSERT_STREQ(e.what(), "5") << "round " << round;
    }
    ASSERT_EQ(ran.load(), 1000) << "round " << round;
  }
}

TEST(ThreadPool, RethrowsExceptionsOfAnyType) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.parallel_for(10,
                                 [](std::size_t i) {
                                   if (i == 3) throw 42;
                                 }),
               int);
}

TEST(ThreadPool, StaysUsableAfterAnException) {
  ThreadPool pool(3);
  EXPECT_THROW(pool.parallel_for(100, [](std::size_t) { throw std::logic_error("x"); }),
               std::logic_error);
  EXPECT_NO_THROW(expect_every_index_once(pool, 100));
  EXPECT_NO_THROW(pool.parallel_for(1, [](std::size_t) {}));
}

TEST(ThreadPool, TortureManySmallJobsInARow) {
  ThreadPool pool(3);
  std::atomic<long> total{0};
  long expected = 0;
  for (int job = 0; job < 3000; ++job) {
    const std::size_t count = static_cast<std::size_t>(job % 9);
    pool.parallel_for(count, [&](std::size_t i) { total.fetch_add(static_cast<long>(i) + 1); });
    expected += static_cast<long>(count * (count + 1) / 2);
  }
  EXPECT_EQ(total.load(), expected);
}

TEST(ThreadPool, ManyPoolsCreatedAndDestroyed) {
  for (int i = 0; i < 50; ++i) {
    ThreadPool pool(3);
    expect_every_index_once(pool, 16);
  }
}

}  // namespace
}  // namespace columba
