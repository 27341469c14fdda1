#include "nidplan/util/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <stdexcept>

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
