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
#include "rdopt/solver/search/budget.hpp"
#include "rdopt/solver/search/nsga2.hpp"
#include "rdopt/solver/search/run_context.hpp"

namespace rdopt::solver {

struct BlackBoxOptions {
  /// Trials and/or wall clock (checked between generations).
  Budget budget = default_budget(Method::kBlackBox);
  /// Workers (threads; with a pool, its jobs), seed, store, progress, a
  /// resumed run's elapsed time.
  RunContext run = {};
  /// NSGA-II settings; its seed is derived from run.seed.
  Nsga2Options nsga2 = {};
  /// IK policy of every trial; its seed is derived from run.seed.
  IkOptions ik = {};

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
