#include "solver/parallel/job_runner.hpp"

#include <utility>

#include "solver/parallel/jobs.hpp"

namespace rdopt::solver {

JobRunner::JobRunner(const problems::Problem& problem, int workers, EvaluationStore* store, double silence_limit_s,
                     WorkerPool* pool)
    : own_(pool ? nullptr
                : std::make_unique<ProcessPool>(
                      workers, [&problem](const std::string& job) { return run_job(problem, job); }, silence_limit_s)),
      pool_(pool ? pool : own_.get()),
      store_(store) {}

std::vector<std::string> JobRunner::run(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at) {
  if (store_ == nullptr) return pool_->run(jobs, stop_at);
  std::vector<std::string> replies(jobs.size()), keys(jobs.size()), todo;
  std::vector<std::size_t> where;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    keys[i] = job_key(jobs[i]);
    if (auto stored = store_->find(keys[i])) {
      replies[i] = std::move(*stored);
      ++from_store_;
    } else {
      todo.push_back(jobs[i]);
      where.push_back(i);
    }
  }
  const std::vector<std::string> computed =
      pool_->run(todo, stop_at, [&](std::size_t k, const std::string& reply) { store_->store({{keys[where[k]], reply}}); });
  for (std::size_t k = 0; k < where.size(); ++k) replies[where[k]] = computed[k];
  return replies;
}

}  // namespace rdopt::solver
