// Internal to the command line (rdopt_mpi, not installed). The ranks of an
// MPI job as a worker pool. Under `mpirun -np K rdopt ... --mpi`, rank 0 runs
// the search exactly as with a local pool of K-1 workers and ranks 1..K-1
// serve its jobs: each job and each reply is one message (the job codec's
// bytes), one job per worker at a time, replies in job order (so the front is
// the local pool's, byte for byte). Ipopt stays one solve per process. A rank
// that dies ends the whole MPI job (the launcher's doing); what rank 0 had
// received is in its store by then (JobRunner stores every reply as it
// arrives), so the run resumes from it.
#pragma once

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rdopt/solver/parallel/process_pool.hpp"
#include "rdopt/solver/parallel/worker_pool.hpp"
#include "rdopt/solver/parallel/worker_slots.hpp"

namespace rdopt::solver::mpi {

/// MPI_Init at construction, MPI_Finalize at destruction; on rank 0, first a
/// quit message to every worker rank that is still serving. One per process.
class Session {
 public:
  /// Throws std::runtime_error if MPI cannot be initialised.
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// The session ends with MPI_Abort instead of a quit message (a worker
  /// that hung cannot be told to quit).
  void abort_at_exit() { abort_ = true; }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool abort_ = false;
};

/// Rank 0's side: the other ranks of the session as workers.
class MpiPool final : public WorkerPool {
 public:
  /// What the pool sent and received: messages (jobs and replies) and their
  /// bytes (rank 0's waiting is in usage()).
  struct Stats {
    long long messages = 0;
    long long bytes = 0;
  };

  /// Rank 0 of a session of 2 ranks or more; `silence_limit_s` as ProcessPool's.
  explicit MpiPool(Session& session, double silence_limit_s = ProcessPool::kDefaultSilenceLimitS);
  /// Waits for the replies of jobs abandoned at a stop and of spares still
  /// running (each is bounded by its deadline), so that every worker is free
  /// to take its quit message.
  ~MpiPool() override;
  MpiPool(const MpiPool&) = delete;
  MpiPool& operator=(const MpiPool&) = delete;

  /// Sends every worker `setup` (what it needs to run jobs: the problem) and
  /// waits until each is ready; throws std::runtime_error with the first
  /// worker's failure (rank N: why).
  void start(const std::string& setup);
  int size() const override { return session_.size() - 1; }
  std::vector<std::string> run(const std::vector<std::string>& jobs,
                               std::optional<Clock::time_point> stop_at = std::nullopt,
                               const OnReply& on_reply = nullptr, std::size_t required = kAllRequired) override;
  const Stats& stats() const { return stats_; }
  /// From now on one line per job to `file` (kept open by the caller):
  /// batch, job, kind (its first byte), rank, sent and replied [s since the
  /// pool started], job and reply bytes. bench/mpi_scaling.py models larger
  /// pools from it.
  void trace_to(std::FILE* file) { trace_ = file; }

 private:
  // The next reply and its worker; throws at the stop time or a silence limit.
  std::pair<std::size_t, std::string> next_reply(const WorkerSlots& slots, std::optional<Clock::time_point> stop_at);

  Session& session_;
  double silence_limit_s_;
  bool closed_ = false;                               // stopped or hung: takes no more jobs
  std::vector<bool> busy_;                            // per worker (rank - 1): a job is out
  std::vector<std::optional<CarriedSpare>> carried_;  // per worker
  Stats stats_;
  std::FILE* trace_ = nullptr;
  long long batches_ = 0;
  Clock::time_point started_ = Clock::now();
};

/// A worker rank's life: waits for rank 0's setup, gets its work function
/// from `prepare(setup)` (an exception's message goes back to rank 0 as the
/// failure), then runs every job it is sent until rank 0 says quit.
void serve(const std::function<ProcessPool::Work(const std::string& setup)>& prepare);

}  // namespace rdopt::solver::mpi
