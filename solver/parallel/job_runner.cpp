#include "solver/parallel/job_runner.hpp"

#include <algorithm>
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

std::vector<std::string> JobRunner::run(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at,
                                        const std::vector<std::string>& spares) {
  std::vector<std::string> replies(jobs.size()), todo, keys;  // keys: of todo's jobs
  std::vector<std::size_t> where;
  const std::map<std::string, std::string> ahead = std::move(ahead_);  // only the last batch's spares are kept
  ahead_.clear();
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::string key = job_key(jobs[i]);
    if (const auto a = ahead.find(key); a != ahead.end()) {
      replies[i] = a->second;
      if (store_ != nullptr) store_->store({{key, replies[i]}});
      ++spares_used_;
    } else if (auto stored = store_ != nullptr ? store_->find(key) : std::nullopt) {
      replies[i] = std::move(*stored);
      ++from_store_;
    } else {
      todo.push_back(jobs[i]);
      keys.push_back(std::move(key));
      where.push_back(i);
    }
  }
  const std::size_t required = todo.size();
  for (const std::string& job : spares) {
    std::string key = job_key(job);
    if (std::find(keys.begin(), keys.end(), key) != keys.end() || (store_ != nullptr && store_->find(key))) continue;
    todo.push_back(job);
    keys.push_back(std::move(key));
  }
  std::vector<char> got(jobs.size(), 0);
  for (std::size_t i = 0; i < jobs.size(); ++i) got[i] = 1;
  for (std::size_t i : where) got[i] = 0;
  const WorkerPool::OnReply on_reply = [&](std::size_t k, const std::string& reply) {
    if (k >= required) {
      ahead_[keys[k]] = reply;
      ++spares_run_;
      return;
    }
    if (store_ != nullptr) store_->store({{keys[k], reply}});
    replies[where[k]] = reply;
    got[where[k]] = 1;
  };
  std::vector<std::string> computed;
  try {
    computed = pool_->run(todo, stop_at, on_reply, required);
  } catch (const PoolStopped& e) {
    std::vector<std::optional<std::string>> partial(jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (got[i]) partial[i] = std::move(replies[i]);
    }
    throw BatchStopped(e.what(), std::move(partial));
  }
  for (std::size_t k = 0; k < required; ++k) replies[where[k]] = computed[k];
  return replies;
}

}  // namespace rdopt::solver
