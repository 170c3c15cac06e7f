#include "rdopt/solver/parallel/job_runner.hpp"

#include <algorithm>
#include <utility>

#include "rdopt/solver/parallel/jobs.hpp"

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
  Batch b = run_batch(jobs, stop_at, spares);
  if (b.stopped) throw PoolStopped("JobRunner: stopped at its stop time");
  std::vector<std::string> replies;
  for (std::optional<std::string>& r : b.replies) replies.push_back(std::move(*r));
  return replies;
}

JobRunner::Batch JobRunner::run_until(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at,
                                      const std::vector<std::string>& spares) {
  return run_batch(jobs, stop_at, spares);
}

JobRunner::Batch JobRunner::run_batch(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at,
                                      const std::vector<std::string>& spares) {
  Batch out;
  out.replies.resize(jobs.size());
  std::vector<std::string> todo, keys;  // keys: of todo's jobs
  auto& replies = out.replies;
  std::vector<std::size_t> where;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::string key = job_key(jobs[i]);
    if (const auto a = ahead_.find(key); a != ahead_.end()) {
      replies[i] = std::move(a->second);
      ahead_.erase(a);
      if (store_ != nullptr) store_->store({{key, *replies[i]}});
      ++spares_used_;
    } else if (auto stored = store_ != nullptr ? store_->find(key) : std::nullopt) {
      replies[i] = std::move(*stored);
      ++from_store_;
      if (clock_ != nullptr) clock_->replayed();
    } else {
      todo.push_back(jobs[i]);
      keys.push_back(std::move(key));
      where.push_back(i);
    }
  }
  const std::size_t required = todo.size();
  if (clock_ != nullptr && required > 0) clock_->computing();
  for (const std::string& job : spares) {
    std::string key = job_key(job);
    if (ahead_.count(key) || std::find(keys.begin(), keys.end(), key) != keys.end() ||
        (store_ != nullptr && store_->find(key)))
      continue;
    todo.push_back(job);
    keys.push_back(std::move(key));
  }
  // Each reply taken (and stored) as it arrives, so a stopped batch keeps it.
  const WorkerPool::OnReply on_reply = [&](std::size_t k, const std::string& reply) {
    if (k >= required) {
      ahead_[keys[k]] = reply;
      ++spares_run_;
      return;
    }
    if (store_ != nullptr) store_->store({{keys[k], reply}});
    replies[where[k]] = reply;
  };
  try {
    (void)pool_->run(todo, stop_at, on_reply, required);
  } catch (const PoolStopped&) {
    out.stopped = true;
  }
  for (auto& [job, reply] : pool_->take_late_spares()) {
    ahead_[job_key(job)] = std::move(reply);
    ++spares_run_;
  }
  // Spares a later batch never held (mispredicted) are dropped now and then.
  if (ahead_.size() > kMaxAhead) ahead_.clear();
  return out;
}

}  // namespace rdopt::solver
