#include "nidplan/util/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <stdexcept>
#include <thread>
#include <vector>

using nidplan::util::ThreadPool;

TEST(ThreadPool, RunsEveryIndexOnceWhateverTheThreadCount) {
  for (std::size_t threads : {1u, 2u, 4u}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int round = 0; round < 20; ++round) {
      std::vector<int> hits(257, 0);
      pool.parallelFor(hits.size(), [&](std::size_t i) { hits[i] += 1; });
      for (int h : hits)
        ASSERT_EQ(h, 1);
    }
    pool.parallelFor(0, [](std::size_t) { FAIL(); });
  }
}

TEST(ThreadPool, UsesMoreThanOneThreadAndRethrows) {
  ThreadPool pool(2);
  // items 0 and 1 wait for each other: only two threads working at once get both through
  std::mutex m;
  std::condition_variable cv;
  int arrived = 0;
  bool met = true;
  pool.parallelFor(2, [&](std::size_t) {
    std::unique_lock<std::mutex> lock(m);
    ++arrived;
    cv.notify_all();
    if (!cv.wait_for(lock, std::chrono::seconds(30), [&] { return arrived == 2; }))
      met = false;
  });
  EXPECT_TRUE(met);
  EXPECT_THROW(pool.parallelFor(10,
                                [](std::size_t i) {
                                  if (i == 7)
                                    throw std::runtime_error("seven");
                                }),
               std::runtime_error);
  // and it still works afterwards
  std::atomic<int> n{0};
  pool.parallelFor(10, [&](std::size_t) { ++n; });
  EXPECT_EQ(n.load(), 10);
}

// A tuning's restarts side by side: several threads run loops on one pool at once; every item
// of every loop runs once, never more at once than the pool has threads, and a loop's
// exception reaches its own caller only.
TEST(ThreadPool, LoopsFromSeveralThreadsShareItsThreads) {
  ThreadPool pool(3);
  constexpr std::size_t kCallers = 5, kItems = 200;
  std::vector<std::vector<int>> hits(kCallers, std::vector<int>(kItems, 0));
  std::atomic<int> running{0}, most{0};
  std::vector<int> threw(kCallers, 0);
  std::vector<std::thread> callers;
  for (std::size_t c = 0; c < kCallers; ++c)
    callers.emplace_back([&, c] {
      try {
        pool.parallelFor(kItems, [&, c](std::size_t i) {
          const int now = ++running;
          for (int m = most.load(); now > m && !most.compare_exchange_weak(m, now);) {
          }
          std::this_thread::sleep_for(std::chrono::microseconds(50));
          hits[c][i] += 1;
          --running;
          if (c == 2 && i == 17)
            throw std::runtime_error("caller 2's item 17");
        });
      } catch (const std::runtime_error&) {
        threw[c] = 1;
      }
    });
  for (std::thread& t : callers)
    t.join();
  for (std::size_t c = 0; c < kCallers; ++c) {
    SCOPED_TRACE(c);
    for (int h : hits[c])
      ASSERT_EQ(h, 1);
    EXPECT_EQ(threw[c], c == 2 ? 1 : 0);
  }
  EXPECT_LE(most.load(), 3);
  EXPECT_GE(most.load(), 2);
}
