// What a search runs in, given once for each method (hybrid, black box,
// enumeration): its workers and where they run, its seed, where its
// evaluations are kept for resuming, who hears of its progress, and the time
// earlier sessions of a resumed run spent.
#pragma once

#include <cstdint>

#include "rdopt/solver/parallel/evaluation_store.hpp"
#include "rdopt/solver/parallel/process_pool.hpp"
#include "rdopt/solver/parallel/worker_pool.hpp"
#include "rdopt/solver/search/progress.hpp"

namespace rdopt::solver {

struct RunContext {
  /// Worker processes (hybrid, enumeration) or threads (black box); with a
  /// pool, its size.
  int workers = 2;
  /// Every random choice of the search derives from it.
  std::uint64_t seed = 1;
  /// The jobs run on this pool (an MPI pool of `workers` workers; it
  /// outlives the search) instead of on `workers` forked processes (or
  /// threads), with the same result.
  WorkerPool* pool = nullptr;
  /// Evaluations kept for resuming (nullptr: none): a resumed run replays
  /// the search, takes every stored reply and ends where an uninterrupted
  /// run would.
  EvaluationStore* store = nullptr;
  /// After every generation (or batch); returning false stops the search there.
  ProgressCallback on_progress = nullptr;
  /// Wall time already spent by earlier sessions of a resumed run (counts
  /// against a time budget).
  double elapsed_offset_s = 0;
  /// A worker process silent this long on one job is taken for hung: it is
  /// killed and the search throws WorkerHung (the run stays resumable).
  /// Under a time budget, the jobs still running half a second past its end
  /// are killed and the search ends with what it has.
  double worker_silence_limit_s = ProcessPool::kDefaultSilenceLimitS;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

}  // namespace rdopt::solver
