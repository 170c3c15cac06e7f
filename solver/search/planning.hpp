// The planning of the jobs that densify a front the searches have found: gap
// fills (re-solving front structures at total lengths inside the largest gaps)
// and polishes (re-solving a structure's most accurate point at unlimited
// length, reweighted towards the sum of norms).
#pragma once

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/parallel/jobs.hpp"
#include "rdopt/solver/search/known_structures.hpp"

namespace rdopt::solver {

/// What gap filling and polishing remember between rounds.
struct FillMemory {
  std::map<std::size_t, std::set<long long>> tried;  ///< per structure id: gap-fill lengths tried (1e-4 m)
  std::set<std::size_t> polished;                    ///< structures whose unconstrained end was polished
};

/// Gap filling: for the largest gaps between neighbours of the front (inside
/// the reference box; by the area dE_task x min(dE_design, 1) an intermediate
/// point could claim), the longer neighbour's structure shorter by half the
/// gap's dE_design and the shorter neighbour's longer, warm-started from
/// them. Length costs already tried (to 1e-4, recorded in `tried`) are not tried
/// again: the step is halved instead (up to 7 times), so a gap that persists
/// is bisected towards its neighbours over generations. With `own_length_costs`
/// (per structure id, the length costs of all its points, front or not) the
/// longer neighbour's step is at least half the distance to its structure's
/// next shorter point: the stretch of its curve between them is unsampled,
/// and may reach below the shorter neighbour although the gap is narrow. At
/// most `max_jobs` jobs of at most 16 points.
std::vector<StructureJob> plan_gap_fills(const StructureArchive& archive, const problems::Problem& problem,
                                         const std::vector<CanonicalStructure>& structure_of_id,
                                         std::map<std::size_t, std::set<long long>>& tried, std::size_t max_jobs,
                                         const StructureSolveOptions& options, std::uint64_t seed,
                                         const std::vector<std::vector<double>>& own_length_costs = {});

/// Segment probes: a structure's solves sample its curve at a few length
/// costs; between two consecutive points of its own staircase, (d1, t1) and
/// (d2, t2) with d1 < d2 (E_design) and t1 > t2 (E_task), a curve that never
/// worsens with length lies at or above t2, so the corner (d1, t2) bounds what
/// the unsampled stretch could add to the front. Where the front does not
/// dominate that corner, for a structure with no point on the front (gap
/// filling samples the others) whose lean sweep may have stepped over the
/// one stretch that counts, the stretch is re-solved at its middle,
/// warm-started from the longer point;
/// the new point splits it, so a stretch that keeps its promise is bisected
/// over generations. Stretches by the area their corner alone would add to
/// the front, largest first; shorter than `min_width` in E_design, or tried
/// (`tried`, shared with gap filling), they are not probed. At most
/// `max_jobs` jobs of one point each, from different structures.
std::vector<StructureJob> plan_segment_probes(const StructureArchive& archive, const problems::Problem& problem,
                                              const KnownStructures& known,
                                              std::map<std::size_t, std::set<long long>>& tried, std::size_t max_jobs,
                                              double min_width, const StructureSolveOptions& options,
                                              std::uint64_t seed);

/// Polishing: the most accurate front point of each structure on the front
/// (not yet in `polished`) that misses a target (E_task above `task_tol`) is
/// re-solved at unlimited length from itself with the reweighted rounds of
/// `options` (IRLS towards the sum of norms). A structure's unconstrained end
/// bounds its curve over the widest range of E_design, and the search solves
/// new structures by least squares alone. At most `max_jobs` jobs, in front
/// order (by E_design).
std::vector<StructureJob> plan_polish(const StructureArchive& archive, const problems::Problem& problem,
                                      const std::vector<CanonicalStructure>& structure_of_id,
                                      std::set<std::size_t>& polished, std::size_t max_jobs, double task_tol,
                                      const StructureSolveOptions& options, std::uint64_t seed);

/// How many jobs of each kind one densifying round plans.
struct DensifyLimits {
  std::size_t fill_jobs = 0;
  std::size_t probe_jobs = 0;  ///< segment probes (0: none)
  double probe_min_width = 1e-3;
  std::size_t polish_jobs = 0;
};

/// One densifying round's jobs, run in this order: fills, then polishes.
struct DensifyRound {
  std::vector<StructureJob> fills;  ///< gap fills, then segment probes
  std::vector<StructureJob> polishes;
  /// Every job in run order.
  std::vector<StructureJob> jobs() const;
};

/// The round the hybrid plans every generation and the enumeration after its
/// structures, from what `known` holds: plan_gap_fills with `fill`,
/// plan_segment_probes with `fill`, plan_polish with `polish` (the archive's
/// E_task tolerance its task tolerance), `memory` remembering what was tried.
DensifyRound plan_densify_round(const KnownStructures& known, const problems::Problem& problem, FillMemory& memory,
                                const DensifyLimits& limits, const StructureSolveOptions& fill,
                                const StructureSolveOptions& polish, std::uint64_t seed);

}  // namespace rdopt::solver
