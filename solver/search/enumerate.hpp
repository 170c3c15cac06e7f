// Reference fronts by exhaustive enumeration: every canonical structure solved
// by a thorough inner solve (skipping those whose best conceivable point,
// (0, DOF + shortest total length), the front already dominates - exact), then
// gap-filling rounds on the structures of the union front until the gaps
// between its neighbours are small, each also polishing the unconstrained end
// of every front structure not polished yet (the hybrid's plan_polish). Structures are solved in batches on worker
// processes; the caller stores each batch (resumability lives in the CLI).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "problems/problem.hpp"
#include "solver/search/progress.hpp"
#include "solver/inner/structure_solve.hpp"

namespace rdopt::solver {

/// The thorough inner solve of the reference fronts: denser sweeps, more
/// reweighting, starts and branch switching than the search's default.
StructureSolveOptions thorough_solve_options();
/// The thorough polish (plan_polish): thorough_solve_options with the six
/// reweighting rounds of the hybrid's polish.
StructureSolveOptions thorough_polish_options();

struct EnumerateOptions {
  int workers = 2;
  int batch = 32;             ///< structures per batch
  int fill_rounds = 50;       ///< gap-filling rounds at the end, at most (they stop when no gap is left)
  int fill_jobs = 24;         ///< structures re-solved per gap-filling round
  StructureSolveOptions solve = thorough_solve_options();
  StructureSolveOptions polish = thorough_polish_options();
  std::uint64_t seed = 1;
  /// Fronts solved before (a resumed run), by store key: not solved again.
  /// A structure's whole front is keyed by its canonical key, a gap-filling
  /// job by fill_key(); a resumed run replays the rounds (their plans depend
  /// only on what was solved before them) and takes the fills it finds here,
  /// so it ends with the front of an uninterrupted run.
  std::map<std::string, StructureFront> done;
  /// After every batch: the fronts just solved and their store keys.
  std::function<void(const std::vector<StructureFront>&, const std::vector<std::string>& keys)> on_batch = nullptr;
  /// Polled between batches; true stops the enumeration there.
  std::function<bool()> stop = nullptr;
  ProgressCallback on_progress = nullptr;
};

struct EnumerationResult {
  SearchResult search;            ///< archive, structures (one record each), history
  std::size_t total = 0;          ///< canonical structures
  std::size_t solved = 0;         ///< solved in this run
  std::size_t resumed = 0;        ///< whole fronts taken from options.done
  std::size_t fills_resumed = 0;  ///< gap-filling jobs taken from options.done
  std::size_t pruned = 0;         ///< dominated by the bound, not solved
  std::size_t polished = 0;       ///< front structures re-solved at unlimited length (plan_polish)
  int fill_rounds = 0;            ///< gap-filling rounds run
  bool complete = false;          ///< every structure solved or pruned, gaps filled
};

/// The store key of gap-filling round `round`'s job `job` on `canonical`.
std::string fill_key(const std::string& canonical, int round, std::size_t job);

EnumerationResult enumerate_structures(const problems::Problem& problem, const EnumerateOptions& options);

}  // namespace rdopt::solver
