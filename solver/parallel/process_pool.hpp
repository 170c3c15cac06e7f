// Worker processes for work that must not share a process (Ipopt 3.11 with
// sequential MUMPS is not thread-safe). The pool forks its workers when it is
// built - build it before starting any thread - and each worker runs `work`
// on the byte strings it is sent. Results come back in job order, so they do
// not depend on which worker ran which job.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace rdopt::solver {

class ProcessPool {
 public:
  using Work = std::function<std::string(const std::string& job)>;

  /// workers >= 2 forks that many processes; 1 runs the jobs in this process.
  /// Throws std::runtime_error (after reaping the workers it started) if a
  /// pipe or a fork fails.
  ProcessPool(int workers, Work work);
  ~ProcessPool();
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  int size() const { return workers_; }
  /// Runs every job, at most one per worker at a time; throws
  /// std::runtime_error if a worker dies or fails.
  std::vector<std::string> run(const std::vector<std::string>& jobs);

 private:
  struct Worker {
    pid_t pid = -1;
    int to_child = -1;
    int from_child = -1;
  };
  void release();  // EOF to every worker, then reap them
  int workers_;
  Work work_;
  std::vector<Worker> children_;
};

}  // namespace rdopt::solver
