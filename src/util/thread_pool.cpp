#include "nidplan/util/thread_pool.h"

#include <algorithm>

namespace nidplan::util {

ThreadPool::ThreadPool(std::size_t threads)
    : threads_(threads ? threads : std::max<std::size_t>(1, std::thread::hardware_concurrency())) {
  workers_.reserve(threads_ - 1);
  for (std::size_t i = 1; i < threads_; ++i)
    workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_)
    t.join();
}

ThreadPool::Loop* ThreadPool::nextLoop() {
  if (running_ >= size())
    return nullptr;
  for (Loop& l : loops_)
    if (l.next < l.n)
      return &l;
  return nullptr;
}

void ThreadPool::runItem(Loop& loop, std::unique_lock<std::mutex>& lock) {
  const std::size_t i = loop.next++;
  ++loop.active;
  ++running_;
  lock.unlock();
  std::exception_ptr failure;
  try {
    (*loop.f)(i);
  } catch (...) {
    failure = std::current_exception();
  }
  lock.lock();
  if (failure && !loop.error)
    loop.error = failure;
  --loop.active;
  --running_;
  // a thread is free: for a waiting caller's items, a worker's, or a caller whose loop is done
  changed_.notify_all();
}

void ThreadPool::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    Loop* loop = nullptr;
    changed_.wait(lock, [&] { return stop_ || (loop = nextLoop()) != nullptr; });
    if (stop_)
      return;
    runItem(*loop, lock);
  }
}

void ThreadPool::parallelFor(std::size_t n, const std::function<void(std::size_t)>& f) {
  std::unique_lock<std::mutex> lock(mutex_);
  loops_.push_back(Loop{&f, n, 0, 0, nullptr});
  Loop& loop = loops_.back();
  changed_.notify_all();
  // the caller works on its own loop's items while a thread is free for them
  for (;;) {
    changed_.wait(lock, [&] { return loop.done() || (loop.next < loop.n && running_ < size()); });
    if (loop.done())
      break;
    runItem(loop, lock);
  }
  const std::exception_ptr e = loop.error;
  for (auto it = loops_.begin(); it != loops_.end(); ++it)
    if (&*it == &loop) {
      loops_.erase(it);
      break;
    }
  lock.unlock();
  if (e)
    std::rethrow_exception(e);
}

}  // namespace nidplan::util
