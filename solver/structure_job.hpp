// Internal to rdopt::solver: the job a worker process runs (one structure's
// inner solve: its whole front, or points at given total lengths), the codec
// of jobs and replies, and the planning of gap-filling jobs on a front.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "problems/problem.hpp"
#include "solver/pareto.hpp"
#include "solver/structure_front.hpp"

namespace rdopt::solver {

struct StructureJob {
  std::string canonical;
  std::vector<WarmStart> warm;       ///< whole front: warm starts; points: one per length
  std::vector<double> length_sums;   ///< empty: the whole front; else these points only
  InnerOptions inner;
  /// The run's end (steady clock, the same in every worker process): a job
  /// that waited in the pool's queue gets at most what is left of the run,
  /// whatever its inner.time_budget. Not part of the job's store key.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
};

/// Screening: designs evaluated by per-pose IK only (no NLP) - cheap, to rank
/// candidate structures before spending inner solves on them.
struct ScreenJob {
  std::vector<std::string> canonical;                  ///< structures
  std::vector<std::vector<std::vector<double>>> lengths;  ///< per structure: length vectors (N modules)
  IkOptions ik;
  /// The worker screens no structure after this instant (steady clock, which
  /// is the machine's monotonic clock, the same in every worker process); the
  /// ones left are not in the reply. Not part of the job's store key.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
};

std::string encode(const ScreenJob& job);
/// The reply: per structure screened (the job's first ones, all of them
/// unless its deadline passed), per length vector, the joint vectors.
std::vector<std::vector<DesignResult>> decode_screen(const std::string& bytes, const problems::Problem& problem,
                                                     const ScreenJob& job);

std::string encode(const StructureJob& job);
StructureJob decode_job(const std::string& bytes);
std::string encode(const StructureFront& front);
/// The reply of a job on structure s; every point's errors are recomputed by FK.
StructureFront decode_front(const std::string& bytes, const problems::Problem& problem, const CanonicalStructure& s);

/// The key of a job for an EvaluationStore: the job without its time budget.
std::string job_key(const std::string& job);

/// What a worker does with a job (either kind).
std::string run_structure_job(const problems::Problem& problem, const std::string& job);

/// A front whose entries remember the structure (by id) that produced them.
using StructureArchive = ParetoArchive<std::pair<DesignResult, std::size_t>>;

/// Gap filling: for the largest gaps between neighbours of the front (inside
/// the reference box; by the area dE_task x min(dE_design, 1) an intermediate
/// point could claim), the longer neighbour's structure shorter by half the
/// gap's dE_design and the shorter neighbour's longer, warm-started from
/// them. Lengths already tried (to 1e-4 m, recorded in `tried`) are not tried
/// again: the step is halved instead (up to 7 times), so a gap that persists
/// is bisected towards its neighbours over generations. With `own_lengths`
/// (per structure id, the total lengths of all its points, front or not) the
/// longer neighbour's step is at least half the distance to its structure's
/// next shorter point: the stretch of its curve between them is unsampled,
/// and may reach below the shorter neighbour although the gap is narrow. At
/// most `max_jobs` jobs of at most 16 points.
std::vector<StructureJob> plan_gap_fills(const StructureArchive& archive, const problems::Problem& problem,
                                         const std::vector<CanonicalStructure>& structure_of_id,
                                         std::map<std::size_t, std::set<long long>>& tried, std::size_t max_jobs,
                                         const InnerOptions& inner, std::uint64_t seed,
                                         const std::vector<std::vector<double>>& own_lengths = {});

/// Polishing: the most accurate front point of each structure on the front
/// (not yet in `polished`) that misses a target (E_task above `task_tol`) is
/// re-solved at unlimited length from itself with the reweighted rounds of
/// `inner` (IRLS towards the sum of norms). A structure's unconstrained end
/// bounds its curve over the widest range of E_design, and the search solves
/// new structures by least squares alone. At most `max_jobs` jobs, in front
/// order (by E_design).
std::vector<StructureJob> plan_polish(const StructureArchive& archive, const problems::Problem& problem,
                                      const std::vector<CanonicalStructure>& structure_of_id,
                                      std::set<std::size_t>& polished, std::size_t max_jobs, double task_tol,
                                      const InnerOptions& inner, std::uint64_t seed);

}  // namespace rdopt::solver
