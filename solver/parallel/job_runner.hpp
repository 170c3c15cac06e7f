// Runs a batch of jobs (jobs.hpp) on a worker pool, taking the replies a
// resumed run has stored: a search is deterministic for its seed, so a
// resumed run replays it from the start and finds its earlier jobs' replies
// under their keys (job_key: the job without its time limits). Each new reply
// is stored as it arrives, so a run killed mid-batch (or whose MPI job ends
// with a dead rank) keeps every reply it received.
//
// Spares: a batch may name the jobs the next batch will probably hold; the
// workers that would wait for the batch's last long job run them instead,
// and go on with them while the caller works between batches
// (WorkerPool::run). A later batch takes their replies for the jobs it does
// hold (a job's reply depends on the job alone, so the results are those of
// a run without spares; mispredicted spares are wasted work only).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/parallel/evaluation_store.hpp"
#include "rdopt/solver/parallel/process_pool.hpp"
#include "rdopt/solver/parallel/worker_pool.hpp"

namespace rdopt::solver {

class JobRunner {
 public:
  /// Runs the jobs on `pool` if given (an MpiPool, say: it must outlive the
  /// runner), else forks `workers` processes running run_job on `problem`
  /// (build it before any thread starts). `store` may be nullptr (nothing
  /// kept). A forked worker silent on one job for `silence_limit_s` is killed.
  JobRunner(const problems::Problem& problem, int workers, EvaluationStore* store,
            double silence_limit_s = ProcessPool::kDefaultSilenceLimitS, WorkerPool* pool = nullptr);

  int workers() const { return pool_->size(); }
  /// What the pool's workers did so far (WorkerPool::Usage).
  const WorkerPool::Usage& usage() const { return pool_->usage(); }
  /// The replies, in job order. Past `stop_at` the running jobs are abandoned
  /// and PoolStopped is thrown (the replies received so far are stored).
  /// `spares`: the next batch's likely jobs, run by otherwise idle workers.
  std::vector<std::string> run(const std::vector<std::string>& jobs,
                               std::optional<Clock::time_point> stop_at = std::nullopt,
                               const std::vector<std::string>& spares = {});

  /// A batch's replies in job order: all of them, or, stopped at its stop
  /// time, those that came back (empty where a job was abandoned).
  struct Batch {
    std::vector<std::optional<std::string>> replies;
    bool stopped = false;
  };
  /// As run(), but past `stop_at` it returns what came back (stopped) instead
  /// of throwing: a timed search keeps every reply it received.
  Batch run_until(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at,
                  const std::vector<std::string>& spares = {});
  /// Replies taken from the store so far.
  long long from_store() const { return from_store_; }
  /// The run's clock, told of every reply taken from the store and of the
  /// first job computed (it does not count the replay); nullptr: none.
  void set_clock(SessionClock* clock) { clock_ = clock; }
  /// Spares run so far, and those of them a later batch used.
  long long spares_run() const { return spares_run_; }
  long long spares_used() const { return spares_used_; }

 private:
  Batch run_batch(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at,
                  const std::vector<std::string>& spares);

  std::unique_ptr<ProcessPool> own_;  // when no pool was given
  WorkerPool* pool_;
  EvaluationStore* store_;
  SessionClock* clock_ = nullptr;
  long long from_store_ = 0;
  long long spares_run_ = 0;
  long long spares_used_ = 0;
  static constexpr std::size_t kMaxAhead = 4096;
  std::map<std::string, std::string> ahead_;  // spares' replies no batch has taken yet, by job key
};

}  // namespace rdopt::solver
