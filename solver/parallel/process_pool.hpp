// Worker processes for work that must not share a process (Ipopt 3.11 with
// sequential MUMPS is not thread-safe). The pool forks its workers when it is
// built - build it before starting any thread - and each worker runs `work`
// on the byte strings it is sent. Results come back in job order, so they do
// not depend on which worker ran which job. Workers die with the process that
// made them (PR_SET_PDEATHSIG); one silent for longer than the pool's silence
// limit is taken for hung and killed, and so are all running ones at a run's
// stop time.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rdopt/solver/support/clock.hpp"
#include "rdopt/solver/parallel/worker_pool.hpp"
#include "rdopt/solver/parallel/worker_slots.hpp"

namespace rdopt::solver {

class ProcessPool final : public WorkerPool {
 public:
  using Work = std::function<std::string(const std::string& job)>;
  /// The default silence limit: far longer than any job of rdopt takes (a
  /// structure solve on 729 targets takes ~15 s).
  static constexpr double kDefaultSilenceLimitS = 1200;

  /// workers >= 2 forks that many processes; 1 runs the jobs in this process
  /// (no limits apply there). Throws std::runtime_error (after reaping the
  /// workers it started) if a pipe or a fork fails.
  ProcessPool(int workers, Work work, double silence_limit_s = kDefaultSilenceLimitS);
  ~ProcessPool();
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  int size() const override { return workers_; }
  /// WorkerPool::run; after WorkerHung or PoolStopped the pool has no
  /// workers left (the running jobs' workers were killed).
  std::vector<std::string> run(const std::vector<std::string>& jobs,
                               std::optional<Clock::time_point> stop_at = std::nullopt,
                               const OnReply& on_reply = nullptr, std::size_t required = kAllRequired) override;

 private:
  struct Worker {
    pid_t pid = -1;
    int to_child = -1;
    int from_child = -1;
  };
  std::vector<std::string> run_here(const std::vector<std::string>& jobs, const OnReply& on_reply,
                                    std::size_t required);  // one worker
  void release();                                           // EOF to every worker, then reap them
  void kill_all();                                          // SIGKILL to every worker, then reap them
  WorkerHung hung_worker(std::size_t w);                    // kills every worker: worker w was silent too long
  // The workers whose reply is ready (waiting for one); throws at the stop
  // time or a silence limit.
  std::vector<std::size_t> wait_for_replies(const WorkerSlots& slots, std::optional<Clock::time_point> stop_at);
  PoolStopped stopped();  // kills every worker: the stop time passed
  int workers_;
  double silence_limit_s_;
  Work work_;
  std::vector<Worker> children_;
  std::vector<std::optional<CarriedSpare>> carried_;  // per worker
};

}  // namespace rdopt::solver
