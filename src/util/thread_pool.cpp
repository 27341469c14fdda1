#include "nidplan/util/thread_pool.h"

#include <algorithm>

namespace nidplan::util {

ThreadPool::ThreadPool(std::size_t threads) {
  if (threads == 0)
    threads = std::max<std::size_t>(1, std::thread::hardware_concurrency());
  for (std::size_t i = 1; i < threads; ++i)
    workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_)
    t.join();
}

void ThreadPool::drain(std::unique_lock<std::mutex>& lock) {
  while (next_ < n_) {
    const std::size_t i = next_++;
    ++active_;
    const auto* job = job_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      (*job)(i);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure && !error_)
      error_ = failure;
    --active_;
  }
  if (active_ == 0)
    done_.notify_all();
}

void ThreadPool::work() {
  std::size_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_)
      return;
    seen = generation_;
    drain(lock);
  }
}

void ThreadPool::parallelFor(std::size_t n, const std::function<void(std::size_t)>& f) {
  std::unique_lock<std::mutex> lock(mutex_);
  job_ = &f;
  n_ = n;
  next_ = 0;
  error_ = nullptr;
  ++generation_;
  wake_.notify_all();
  drain(lock);
  done_.wait(lock, [&] { return next_ >= n_ && active_ == 0; });
  job_ = nullptr;
  const std::exception_ptr e = error_;
  lock.unlock();
  if (e)
    std::rethrow_exception(e);
}

}  // namespace nidplan::util
