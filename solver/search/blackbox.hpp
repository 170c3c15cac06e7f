// The paper's method, the black-box baseline: Optuna 3.1's NSGA-II (see
// nsga2.hpp) over N categorical module types J_i and N reals C_i in [0, 1],
// L_i = L_min + (L_max - L_min) C_i with the bounds of type J_i (docs/spec.md); a
// trial evaluates its design by per-pose IK (solve_task). Genomes already seen
// are not evaluated again. A generation's trials are evaluated in parallel on
// `workers` threads; every evaluation is a pure function of the genome, so the
// result depends on the seed only, not on the number of workers.
#pragma once

#include <cstdint>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/parallel/evaluation_store.hpp"
#include "rdopt/solver/parallel/worker_pool.hpp"
#include "rdopt/solver/search/budget.hpp"
#include "rdopt/solver/search/nsga2.hpp"
#include "rdopt/solver/search/progress.hpp"

namespace rdopt::solver {

struct BlackBoxOptions {
  /// Trials and/or wall clock (checked between generations).
  Budget budget = default_budget(Method::kBlackBox);
  int workers = 2;
  std::uint64_t seed = 1;
  /// NSGA-II settings; its seed is derived from `seed`.
  Nsga2Options nsga2 = {};
  /// IK policy of every trial; its seed is derived from `seed`.
  IkOptions ik = {};
  /// After every generation; returning false stops the search there.
  ProgressCallback on_progress = nullptr;
  /// Evaluations kept for resuming (nullptr: none). A run resumed with the
  /// same options takes the stored ones and reaches the same front.
  EvaluationStore* store = nullptr;
  /// Wall time already spent by earlier sessions of a resumed run (counts
  /// against the budget).
  double elapsed_offset_s = 0;
  /// The trials run as jobs on this pool (an MPI pool of `workers` workers)
  /// instead of on `workers` threads; the front is the same.
  WorkerPool* pool = nullptr;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The design a genome encodes (types by index into problem.types).
model::Design decode_genome(const problems::Problem& problem, const Genome& genome);
/// The genome of a design (inverse of decode_genome up to rounding).
Genome encode_design(const problems::Problem& problem, const model::Design& design);

/// Runs the search. Throws std::invalid_argument for invalid options.
SearchResult run_blackbox(const problems::Problem& problem, const BlackBoxOptions& options);

}  // namespace rdopt::solver
