// The pools' bookkeeping (ProcessPool, MpiPool): what each worker runs during
// one WorkerPool::run() - a job of the batch, a spare an earlier run left
// running (late), or nothing - and which of the batch's jobs are not started
// yet, the required ones first.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rdopt/solver/support/clock.hpp"

namespace rdopt::solver {

/// A spare still running when its run() returned: its bytes, since when.
struct CarriedSpare {
  std::string job;
  Clock::time_point since;
};

class WorkerSlots {
 public:
  /// Takes back the spares `carried` holds (per worker; emptied): each is the
  /// batch's job of the same bytes where one is not taken yet, else late.
  WorkerSlots(const std::vector<std::string>& jobs, std::vector<std::optional<CarriedSpare>>& carried);

  /// The next job not started, marked started on worker w now; nullopt: none.
  std::optional<std::size_t> start_next(std::size_t w);
  bool busy(std::size_t w) const { return running_[w] != kFree; }
  bool late(std::size_t w) const { return running_[w] == kLate; }
  /// The batch's job on worker w (not free, not late).
  std::size_t job(std::size_t w) const { return static_cast<std::size_t>(running_[w]); }
  Clock::time_point since(std::size_t w) const { return since_[w]; }
  /// Worker w replied: it is free; the bytes of its late spare if it ran one.
  std::optional<std::string> finish(std::size_t w);
  /// What still runs (the batch's spares, late ones) into `carried`.
  void carry_out(std::vector<std::optional<CarriedSpare>>& carried);

 private:
  static constexpr long long kFree = -1, kLate = -2;
  const std::vector<std::string>& jobs_;
  std::vector<long long> running_;
  std::vector<Clock::time_point> since_;
  std::vector<std::string> late_;  // a late spare's bytes
  std::vector<char> started_;
  std::size_t next_ = 0;
};

}  // namespace rdopt::solver
