#include "rdopt/solver/parallel/worker_slots.hpp"

#include <algorithm>

namespace rdopt::solver {

WorkerSlots::WorkerSlots(const std::vector<std::string>& jobs, std::vector<std::optional<CarriedSpare>>& carried)
    : jobs_(jobs),
      running_(carried.size(), kFree),
      since_(carried.size()),
      late_(carried.size()),
      started_(jobs.size(), 0) {
  for (std::size_t w = 0; w < carried.size(); ++w) {
    if (!carried[w]) continue;
    since_[w] = carried[w]->since;
    const auto same = std::find(jobs.begin(), jobs.end(), carried[w]->job);
    const auto i = static_cast<std::size_t>(same - jobs.begin());
    if (same != jobs.end() && !started_[i]) {
      running_[w] = static_cast<long long>(i);
      started_[i] = 1;
    } else {
      running_[w] = kLate;
      late_[w] = std::move(carried[w]->job);
    }
    carried[w].reset();
  }
}

std::optional<std::size_t> WorkerSlots::start_next(std::size_t w) {
  while (next_ < jobs_.size() && started_[next_]) ++next_;
  if (next_ >= jobs_.size()) return std::nullopt;
  started_[next_] = 1;
  running_[w] = static_cast<long long>(next_);
  since_[w] = Clock::now();
  return next_;
}

std::optional<std::string> WorkerSlots::finish(std::size_t w) {
  std::optional<std::string> spare;
  if (running_[w] == kLate) spare = std::move(late_[w]);
  running_[w] = kFree;
  return spare;
}

void WorkerSlots::carry_out(std::vector<std::optional<CarriedSpare>>& carried) {
  for (std::size_t w = 0; w < running_.size(); ++w) {
    if (running_[w] == kLate) carried[w] = CarriedSpare{std::move(late_[w]), since_[w]};
    if (running_[w] >= 0) carried[w] = CarriedSpare{jobs_[static_cast<std::size_t>(running_[w])], since_[w]};
  }
}

}  // namespace rdopt::solver
