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

  virtual ~WorkerPool() = default;
  /// Workers (1: the jobs run in this process).
  virtual int size() const = 0;
  /// Runs the jobs; throws std::runtime_error if a worker dies or a required
  /// job fails, WorkerHung if one is silent past the silence limit,
  /// PoolStopped if `stop_at` passes first. After either of the last two the
  /// pool takes no more jobs. `on_reply` sees the successful replies only.
  ///
  /// Jobs from index `required` on are spares: a spare starts only on a
  /// worker that would otherwise wait while a required job still runs (the
  /// next batch's likely jobs, computed during a batch's last long job), and
  /// run() returns once every required job and every started spare is done.
  /// A spare never started returns an empty reply; a failed one is no error.
  virtual std::vector<std::string> run(const std::vector<std::string>& jobs,
                                       std::optional<Clock::time_point> stop_at = std::nullopt,
                                       const OnReply& on_reply = nullptr, std::size_t required = kAllRequired) = 0;
};

}  // namespace rdopt::solver
