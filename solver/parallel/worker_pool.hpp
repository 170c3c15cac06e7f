// Where a search's jobs run: worker processes forked on this machine
// (ProcessPool) or the ranks of an MPI job (MpiPool, solver/parallel/mpi_pool.hpp).
// A pool runs a batch of byte-string jobs, at most one per worker at a time,
// and returns the replies in job order, so a search's result does not depend
// on which worker ran which job, nor on the kind of pool.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rdopt/solver/support/clock.hpp"

namespace rdopt::solver {

/// run() was stopped at its stop time; the running jobs were abandoned.
class PoolStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// A worker was silent on one job for longer than the silence limit.
class WorkerHung : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class WorkerPool {
 public:
  /// Called with a job's index and its reply as each arrives (before run()
  /// returns), e.g. to store it at once: a run that dies mid-batch keeps it.
  using OnReply = std::function<void(std::size_t job, const std::string& reply)>;

  static constexpr std::size_t kAllRequired = std::numeric_limits<std::size_t>::max();

  /// What the workers did so far, as the caller saw it: worker-seconds on
  /// jobs (each from its dispatch to its reply), the jobs replied to, and the
  /// caller's seconds waiting for a reply inside run(). busy_s over
  /// size() x the wall time is the workers' busy share; the caller's own is
  /// 1 - wait_s over the wall time.
  struct Usage {
    double busy_s = 0;
    double wait_s = 0;
    long long jobs = 0;
  };

  virtual ~WorkerPool() = default;
  /// Workers (1: the jobs run in this process).
  virtual int size() const = 0;
  const Usage& usage() const { return usage_; }
  /// The replies of spares that were still running when their run()
  /// returned and came back during a later one that had no job of their
  /// bytes, as (job, reply); each is handed out once.
  std::vector<std::pair<std::string, std::string>> take_late_spares() { return std::exchange(late_spares_, {}); }
  /// Runs the jobs; throws std::runtime_error if a worker dies or a required
  /// job fails, WorkerHung if one is silent past the silence limit,
  /// PoolStopped if `stop_at` passes first. After either of the last two the
  /// pool takes no more jobs. `on_reply` sees the successful replies only.
  ///
  /// Jobs from index `required` on are spares (the next batch's likely
  /// jobs): a spare starts on a worker no required job is waiting for, and
  /// run() returns once every required job is done, after every free worker
  /// has taken a spare. The spares still running then go on while the caller
  /// works (a search's own bookkeeping between batches), and a later run()
  /// takes them back: one whose bytes equal one of its jobs counts as that job
  /// (it is not sent again), the others' replies go to take_late_spares().
  /// A spare that comes back within its own run() is reported to `on_reply`;
  /// one never started returns an empty reply; a failed one is no error.
  virtual std::vector<std::string> run(const std::vector<std::string>& jobs,
                                       std::optional<Clock::time_point> stop_at = std::nullopt,
                                       const OnReply& on_reply = nullptr, std::size_t required = kAllRequired) = 0;

 protected:
  /// A job replied to after `busy` seconds on its worker.
  void count_job(double busy) {
    usage_.busy_s += busy;
    ++usage_.jobs;
  }
  Usage usage_;
  std::vector<std::pair<std::string, std::string>> late_spares_;
};

}  // namespace rdopt::solver
