#pragma once
// A fixed set of worker threads for data-parallel loops. Work is handed out by index and results
// are written by index, so a computation gives the same result for any number of threads.
// Several threads may run loops on one pool at once (a tuning's restarts run side by side,
// TuningSettings::restarts_at_once): the workers take the loops' items oldest loop first, and
// never more items run at once than the pool has threads.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <list>
#include <mutex>
#include <thread>
#include <vector>

namespace nidplan::util {

class ThreadPool {
 public:
  /// `threads` = 0: one per core. A calling thread works too, so k threads start k - 1 workers.
  explicit ThreadPool(std::size_t threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t size() const { return threads_; }
  /// Runs f(i) for every i in [0, n) and waits for all; the first exception is rethrown. From
  /// any thread but the pool's own (f must not call it).
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& f);

 private:
  struct Loop {
    const std::function<void(std::size_t)>* f;
    std::size_t n, next = 0, active = 0;
    std::exception_ptr error;
    bool done() const { return next >= n && active == 0; }
  };

  void work();
  /// The oldest loop with an item left, if a thread is free for it; null otherwise.
  Loop* nextLoop();
  /// Runs one item of `loop` (the lock held on entry and on return).
  void runItem(Loop& loop, std::unique_lock<std::mutex>& lock);

  // fixed before the workers start, which read it while the constructor still starts others
  const std::size_t threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable changed_;  // an item started or ended, a loop came, or stop
  std::list<Loop> loops_;            // in the order they came
  std::size_t running_ = 0;          // items running, on workers and callers
  bool stop_ = false;
};

}  // namespace nidplan::util
