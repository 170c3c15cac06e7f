#include "solver/parallel/job_runner.hpp"

#include <utility>

#include "solver/parallel/jobs.hpp"

namespace rdopt::solver {

JobRunner::JobRunner(const problems::Problem& problem, int workers, EvaluationStore* store, double silence_limit_s)
    : pool_(workers, [&problem](const std::string& job) { return run_job(problem, job); }, silence_limit_s),
      store_(store) {}

std::vector<std::string> JobRunner::run(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at) {
  if (store_ == nullptr) return pool_.run(jobs, stop_at);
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
  const std::vector<std::string> computed = pool_.run(todo, stop_at);
  std::vector<std::pair<std::string, std::string>> batch;
  for (std::size_t k = 0; k < where.size(); ++k) {
    replies[where[k]] = computed[k];
    batch.emplace_back(keys[where[k]], computed[k]);
  }
  if (!batch.empty()) store_->store(batch);
  return replies;
}

}  // namespace rdopt::solver
