#include "rdopt/solver/support/thread_pool.hpp"

#include <algorithm>

namespace rdopt::solver {

ThreadPool::ThreadPool(int workers) : workers_(std::max(1, workers)) {
  if (workers_ > 1) {
    for (int w = 0; w < workers_; ++w) threads_.emplace_back([this, w] { loop(w); });
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t, int)>& task) {
  if (threads_.empty()) {
    for (std::size_t i = 0; i < n; ++i) task(i, 0);
    return;
  }
  std::unique_lock lock(mutex_);
  task_ = &task;
  next_ = 0;
  count_ = n;
  finished_ = 0;
  error_ = nullptr;
  ++epoch_;
  wake_.notify_all();
  done_.wait(lock, [&] { return finished_ == count_; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void ThreadPool::loop(int worker) {
  long long seen = 0;
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || (epoch_ != seen && next_ < count_); });
    if (stop_) return;
    while (next_ < count_) {
      const std::size_t i = next_++;
      const auto* task = task_;
      lock.unlock();
      try {
        (*task)(i, worker);
      } catch (...) {
        std::lock_guard g(mutex_);
        if (!error_) error_ = std::current_exception();
      }
      lock.lock();
      if (++finished_ == count_) done_.notify_all();
    }
    seen = epoch_;
  }
}

}  // namespace rdopt::solver
