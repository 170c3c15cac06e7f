// Either search behind one call, as the command line and the Python module
// run them: the settings a user gives, every other option at its default.
#pragma once

#include <cstdint>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/inner/structure_front.hpp"
#include "rdopt/solver/search/budget.hpp"
#include "rdopt/solver/search/run_context.hpp"

namespace rdopt::solver {

struct SearchOptions {
  Method method = Method::kHybrid;
  /// Nothing set: default_budget(method).
  Budget budget = {};
  /// Workers (processes for the hybrid, threads for the black box), seed,
  /// pool, store, progress, a resumed run's elapsed time: the method's own.
  RunContext run = {};
  /// Most IK starts per target: the black box's policy; the hybrid takes at
  /// most its own (HybridOptions::ik).
  int ik_starts = IkOptions{}.max_starts;
  IkBackend ik_backend = IkBackend::kLevenbergMarquardt;
  NlpPath nlp = NlpPath::kAuto;  ///< the hybrid's structure solves (structure_front.hpp)
  /// The hybrid's structure solves per generation (HybridOptions::batch; 0:
  /// 4 per worker, at least 8). The same batch gives the same front on any
  /// number of workers.
  int batch = 0;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// run_hybrid or run_blackbox with these settings.
SearchResult run_search(const problems::Problem& problem, const SearchOptions& options);

}  // namespace rdopt::solver
