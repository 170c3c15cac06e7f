// What every design search (the black-box baseline, the hybrid, the
// enumeration) reports: the trials, the hypervolume history and the Pareto
// archive of the designs found.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rdopt/model/design.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

/// Tolerance of front archives: E_task values closer than the IK tolerance
/// times the number of targets are ties (below the solver's precision).
Point2 task_tolerance(const problems::Problem& problem, double ik_tolerance);

/// A result's header for `problem`: its name, file and content hash, the
/// catalog, the reference point, `method` and `seed` (no designs yet).
RunResult run_result_of(const problems::Problem& problem, const std::string& method, std::uint64_t seed);

struct TrialRecord {
  long long number = 0;
  int generation = 0;
  model::Design design;
  double e_task = 0;
  double e_design = 0;
  double elapsed_s = 0;  ///< since the start of the run, when its result was known
  bool cached = false;   ///< a duplicate of an earlier trial: not evaluated again
};

/// The record of an evaluated design, numbered next in `trials`.
inline TrialRecord make_trial(const DesignResult& d, const std::vector<TrialRecord>& trials, int generation,
                              double elapsed_s) {
  TrialRecord t;
  t.number = static_cast<long long>(trials.size());
  t.generation = generation;
  t.design = d.design;
  t.e_task = d.e_task;
  t.e_design = d.e_design;
  t.elapsed_s = elapsed_s;
  return t;
}

/// One structure the hybrid solved (its front).
struct StructureRecord {
  long long number = 0;
  int generation = 0;
  std::string genome;     ///< the module types as bred
  std::string canonical;  ///< the equivalent structure actually solved
  int dof = 0;
  std::size_t points = 0;
  double best_e_task = 0;
  double min_e_design = 0;
  double contribution = 0;  ///< exclusive hypervolume in the final front
  int nlp_solves = 0;
  double solve_s = 0;    ///< the structure solve's own wall time
  double elapsed_s = 0;  ///< since the start of the run, when it was known
  bool timed_out = false;
};

struct HistoryPoint {
  double elapsed_s = 0;
  long long trials = 0;
  long long evaluations = 0;
  double hypervolume = 0;
};

struct SearchResult {
  ParetoArchive<DesignResult> archive;
  std::vector<TrialRecord> trials;          ///< black box: every trial; hybrid: every point of every structure
  std::vector<StructureRecord> structures;  ///< hybrid only
  std::vector<HistoryPoint> history;
  long long evaluations = 0;  ///< distinct designs (black box) or structures (hybrid) evaluated
  long long gap_fills = 0;    ///< hybrid: gap-filling jobs on structures already solved
  long long polished = 0;     ///< hybrid: unconstrained ends re-solved towards the sum of norms
  long long screened = 0;     ///< hybrid: structures screened by IK only
  long long from_store = 0;   ///< evaluations (or jobs) a resumed run took from its store
  double wall_time_s = 0;
  double sampling_time_s = 0;    ///< the search's own bookkeeping
  double evaluation_time_s = 0;  ///< wall time spent evaluating designs
  bool stopped_early = false;    ///< the callback asked to stop
  /// Hybrid and enumeration: the pool's workers, their seconds on jobs, and
  /// the search process's seconds waiting for a reply (WorkerPool::Usage).
  int workers = 0;
  double worker_busy_s = 0;
  double reply_wait_s = 0;

  /// The archive as a RunResult (designs sorted by E_task, all pareto = true).
  RunResult to_run_result(const problems::Problem& problem, const std::string& method, std::uint64_t seed) const;
};

}  // namespace rdopt::solver
