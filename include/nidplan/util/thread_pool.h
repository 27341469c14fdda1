#pragma once
// A fixed set of worker threads for data-parallel loops. Work is handed out by index and results
// are written by index, so a computation gives the same result for any number of threads.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace nidplan::util {

class ThreadPool {
 public:
  /// `threads` = 0: one per core. The calling thread works too, so k threads start k - 1 workers.
  explicit ThreadPool(std::size_t threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t size() const { return workers_.size() + 1; }
  /// Runs f(i) for every i in [0, n) and waits for all; the first exception is rethrown.
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& f);

 private:
  void work();
  void drain(std::unique_lock<std::mutex>& lock);  // runs items until none is left

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t n_ = 0, next_ = 0, active_ = 0, generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace nidplan::util
