// Runs a batch of jobs (jobs.hpp) on worker processes, taking the replies a
// resumed run has stored: a search is deterministic for its seed, so a
// resumed run replays it from the start and finds its earlier jobs' replies
// under their keys (job_key: the job without its time limits). New replies
// are stored in one transaction per batch.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "problems/problem.hpp"
#include "solver/parallel/evaluation_store.hpp"
#include "solver/parallel/process_pool.hpp"

namespace rdopt::solver {

class JobRunner {
 public:
  /// Forks `workers` processes running run_job on `problem` (build it before
  /// any thread starts); `store` may be nullptr (nothing kept). A worker
  /// silent on one job for `silence_limit_s` is killed (ProcessPool).
  JobRunner(const problems::Problem& problem, int workers, EvaluationStore* store,
            double silence_limit_s = ProcessPool::kDefaultSilenceLimitS);

  int workers() const { return pool_.size(); }
  /// The replies, in job order. Past `stop_at` the running jobs are killed
  /// and PoolStopped is thrown (their replies are lost, the earlier batches'
  /// are stored).
  std::vector<std::string> run(const std::vector<std::string>& jobs,
                               std::optional<Clock::time_point> stop_at = std::nullopt);
  /// Replies taken from the store so far.
  long long from_store() const { return from_store_; }

 private:
  ProcessPool pool_;
  EvaluationStore* store_;
  long long from_store_ = 0;
};

}  // namespace rdopt::solver
