// The thread pool: every index runs exactly once, the lowest index's exception is the one
// rethrown (after every task has run), the pool stays usable afterwards, many small jobs in a
// row neither lose nor repeat work, a worker that wakes late never runs a task of a batch that has
// returned, the size is capped, and a refused thread start is a clean error.

#include "columba/thread_pool.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "columba/error.hpp"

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

// A batch returns once its tasks are done, without waiting for every worker to check in; a worker
// that wakes after that must find nothing left to run. Each task checks that its batch has not
// returned yet.
TEST(ThreadPool, LateWorkersNeverRunATaskOfAReturnedBatch) {
  ThreadPool pool(3);
  std::atomic<int> returned{-1};
  std::atomic<int> late{0};
  for (int batch = 0; batch < 5000; ++batch) {
    const std::size_t count = 1 + static_cast<std::size_t>(batch % 4);
    std::vector<std::atomic<int>> hits(count);
    pool.parallel_for(count, [&, batch](std::size_t i) {
      if (returned.load() >= batch) late.fetch_add(1);
      hits[i].fetch_add(1);
    });
    returned.store(batch);
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << "batch " << batch;
  }
  EXPECT_EQ(late.load(), 0);
}

TEST(ThreadPool, SizeBeyondTheLimitIsAUsageErrorNamingIt) {
  for (const int threads : {-1, ThreadPool::kMaxThreads + 1, 999999}) {
    try {
      ThreadPool pool(threads);
      FAIL() << threads << " threads accepted";
    } catch (const Error& e) {
      EXPECT_TRUE(e.is_usage());
      EXPECT_NE(std::string(e.what()).find(std::to_string(ThreadPool::kMaxThreads)),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(ThreadPool(ThreadPool::kMaxThreads).size(), ThreadPool::kMaxThreads);
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define COLUMBA_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define COLUMBA_SANITIZED 1
#endif
#endif

#ifndef COLUMBA_SANITIZED
// With the address space capped, the system refuses a thread stack part-way through a large pool:
// the constructor must join the threads it started and throw an Error, never std::terminate().
// Runs in a child process (the death test); its exit code says what happened.
[[noreturn]] void start_a_pool_under_a_capped_address_space() {
  const rlim_t cap = rlim_t{512} << 20;  // 512 MiB: about 60 default 8 MiB stacks
  const rlimit limit{cap, cap};
  setrlimit(RLIMIT_AS, &limit);
  try {
    ThreadPool pool(ThreadPool::kMaxThreads);
    std::_Exit(3);  // every thread started: the cap did not bite
  } catch (const Error& e) {
    const bool named = std::string(e.what()).find("cannot start thread") != std::string::npos;
    std::_Exit(!e.is_usage() && named ? 0 : 4);
  }
}
#endif

TEST(ThreadPoolDeathTest, RefusedThreadStartIsACleanError) {
#ifdef COLUMBA_SANITIZED
  GTEST_SKIP() << "a sanitizer reserves more address space than the cap allows";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(start_a_pool_under_a_capped_address_space(), ::testing::ExitedWithCode(0), "");
#endif
}

}  // namespace
}  // namespace columba
