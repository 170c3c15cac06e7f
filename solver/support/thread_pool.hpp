// A fixed pool of worker threads running index ranges. Results must not
// depend on which worker runs which index (every task here is a pure function
// of its index), so dynamic scheduling keeps runs reproducible.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rdopt::solver {

class ThreadPool {
 public:
  /// `workers` threads (at least 1; with 1, run() runs on the caller's thread).
  explicit ThreadPool(int workers);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return workers_; }
  /// Runs task(i, worker) for every i in [0, n) and waits; rethrows the first
  /// exception a task threw.
  void run(std::size_t n, const std::function<void(std::size_t index, int worker)>& task);

 private:
  void loop(int worker);

  int workers_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, int)>* task_ = nullptr;
  std::size_t next_ = 0, count_ = 0, finished_ = 0;
  long long epoch_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace rdopt::solver
