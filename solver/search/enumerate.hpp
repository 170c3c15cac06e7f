// Reference fronts by exhaustive enumeration: every canonical structure solved
// by a thorough structure solve (skipping those whose best conceivable point,
// (0, DOF + shortest total length), the front already dominates - exact), then
// gap-filling rounds on the structures of the union front until the gaps
// between its neighbours are small, each also polishing the unconstrained end
// of every front structure not polished yet (the hybrid's plan_polish).
// Structures are solved in batches on worker processes; with a store, every
// batch's replies are kept and a resumed run takes them. An enumeration may be
// split into parts (every parts-th structure each) that run independently,
// e.g. as the tasks of a cluster's array job; the non-dominated union of the
// parts' fronts is then the reference.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/structure_front.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/search/run_context.hpp"

namespace rdopt::solver {

/// The thorough structure solve of the reference fronts: denser sweeps, more
/// reweighting, starts and branch switching than the search's default. No
/// time budget (the solves of an enumeration never have one).
StructureSolveOptions thorough_solve_options();
/// The thorough polish (plan_polish): thorough_solve_options with the six
/// reweighting rounds of the hybrid's polish.
StructureSolveOptions thorough_polish_options();

struct EnumerateOptions {
  /// Workers, seed, pool, store, progress (after every batch of structures
  /// or gap-filling round).
  RunContext run = {};
  int batch = 32;  ///< structures per batch
  /// While a batch's last jobs run, idle workers solve the structures the
  /// next batch will probably hold (JobRunner's spares): the same results,
  /// less waiting for a batch's slowest structure.
  bool spares = true;
  int fill_rounds = 50;  ///< gap-filling rounds at the end, at most (they stop when no gap is left)
  int fill_jobs = 24;    ///< structures re-solved per gap-filling round
  StructureSolveOptions solve = thorough_solve_options();
  StructureSolveOptions polish = thorough_polish_options();
  /// This run enumerates part `part` of `parts` (0 <= part < parts): the
  /// canonical structures at positions part, part + parts, part + 2 parts, ...
  /// of the enumeration order (by DOF, then shortest total length), so every
  /// part holds structures of every DOF. Each part prunes by its own front
  /// and fills its own gaps; the parts' union covers every structure once.
  int part = 0;
  int parts = 1;
  /// With a workcell, each structure the bound leaves is first solved
  /// without it (no obstacles, no self-collision: tens of times cheaper)
  /// and pruned when the front dominates that relaxed front's staircase
  /// (KnownStructures::dominated_by_relaxation): the held solve could add
  /// nothing. The bound is as good as the relaxed solve (both local).
  bool relaxation_bound = true;
  /// Points (E_task, E_design) of designs of this problem found elsewhere,
  /// e.g. the fronts of other parts: the bounds prune by them as by the
  /// run's own front (a structure they dominate at its best cannot add to
  /// the union), and they are not in this run's front. A resumed run needs
  /// the same points to plan the same batches.
  std::vector<Point2> bound_front;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

struct EnumerationResult {
  SearchResult search;                   ///< archive, structures (one record each), history
  std::size_t total = 0;                 ///< canonical structures (of every part)
  std::size_t in_part = 0;               ///< canonical structures of this part (total when there is one part)
  std::size_t solved = 0;                ///< structures solved in this run
  std::size_t resumed = 0;               ///< structures whose front came from the store
  std::size_t fills_resumed = 0;         ///< gap-filling jobs taken from the store
  std::size_t pruned = 0;                ///< dominated by the bound, not solved
  std::size_t pruned_by_relaxation = 0;  ///< solved without the workcell only: the front dominates that
  std::size_t polished = 0;              ///< front structures re-solved at unlimited length (plan_polish)
  long long spares_run = 0;              ///< structure jobs solved ahead by idle workers
  long long spares_used = 0;             ///< of them, those a later batch held
  int fill_rounds = 0;                   ///< gap-filling rounds run
  bool complete = false;                 ///< every structure solved or pruned, gaps filled
};

/// Throws std::invalid_argument for invalid options.
EnumerationResult enumerate_structures(const problems::Problem& problem, const EnumerateOptions& options);

}  // namespace rdopt::solver
