// Runs a batch of jobs (jobs.hpp) on a worker pool, taking the replies a
// resumed run has stored: a search is deterministic for its seed, so a
// resumed run replays it from the start and finds its earlier jobs' replies
// under their keys (job_key: the job without its time limits). Each new reply
// is stored as it arrives, so a run killed mid-batch (or whose MPI job ends
// with a dead rank) keeps every reply it received.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "problems/problem.hpp"
#include "solver/parallel/evaluation_store.hpp"
#include "solver/parallel/process_pool.hpp"
#include "solver/parallel/worker_pool.hpp"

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
  /// The replies, in job order. Past `stop_at` the running jobs are abandoned
  /// and PoolStopped is thrown (the replies received so far are stored).
  std::vector<std::string> run(const std::vector<std::string>& jobs,
                               std::optional<Clock::time_point> stop_at = std::nullopt);
  /// Replies taken from the store so far.
  long long from_store() const { return from_store_; }

 private:
  std::unique_ptr<ProcessPool> own_;  // when no pool was given
  WorkerPool* pool_;
  EvaluationStore* store_;
  long long from_store_ = 0;
};

}  // namespace rdopt::solver
