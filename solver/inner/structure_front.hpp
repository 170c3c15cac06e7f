// The structure solve: the front of one structure, E_task as a function of
// the length part of E_design, sum_m c_m L_m (c_m: the module's length cost per
// metre; the paper's catalog: E_length, the total length), by an
// epsilon-constraint sweep sum c L <= eps of the joint NLP (joint_nlp.hpp),
// warm-started along the sweep from the long end down to the cheapest end.
//
//  1. initial lengths: a relative's solution (warm start), one scaled to the
//     targets' distance from the root, and seeded random ones; for each, the
//     joint vectors by multi-start per-pose IK; the best is kept;
//  2. the unconstrained solve (eps = infinity) of the best few, batched:
//     least squares, then reweighted rounds towards the sum of norms (IRLS);
//     where targets are missed, branch switching: the local minima of the
//     joint problem are mostly a wrong IK branch at one target, so the worst
//     targets' other branches are swapped in and re-solved;
//  3. if every target is reached: the exact-reach end, min sum c L s.t. e_t = 0;
//  4. the sweep: eps from that length cost down to that of the lower bounds;
//  5. every point is refined pose by pose at its final lengths (multi-start IK
//     seeded with the NLP's joints), and reports the true E_task = sum ||e_t||.
// Only Ipopt's calls make this single-threaded per process.
#pragma once

#include <chrono>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/inner/warm_start.hpp"

namespace rdopt::solver {

/// Which solver takes the least squares of the sweep: Ipopt (all points of a
/// batch in one NLP) or the sparse Levenberg-Marquardt (joint_sparse.hpp, one
/// problem per point); kAuto picks by the number of targets.
enum class NlpPath { kAuto, kIpopt, kSparse };

struct StructureSolveOptions {
  int sweep_points = 8;     ///< epsilon values below the long end (first batch)
  int adaptive_points = 6;  ///< points of the adaptive second batch (0: none)
  /// Bisections of the length cost between the sweep's last point that
  /// misses a target and its shortest one that reaches them all: the
  /// exact-reach solve is a local optimum, a sweep point shrunk to a budget
  /// can reach every target at a shorter length. 0 (the searches'): none.
  int reach_bisections = 0;
  int reweight_rounds = 1;  ///< IRLS rounds after the first least-squares solve
  /// IRLS rounds of the unconstrained solves (eps = infinity; -1: reweight_rounds).
  /// That point bounds a structure's front below over the widest range of
  /// E_design, and where targets are missed the sum of norms prefers reaching
  /// most targets exactly over least squares' even spread.
  int top_reweight_rounds = -1;
  /// A state stops reweighting once a round improves its E_task by less than
  /// this fraction.
  double reweight_stop = 1e-3;
  double reweight_delta = 1e-3;  ///< weights 1 / max(||e_t||, delta)
  int random_candidates = 4;     ///< random initial length vectors besides the scaled ones
  int top_starts = 3;            ///< best initial candidates solved (batched) at eps = infinity
  /// Branch switching at the unconstrained end when a target is missed: the
  /// worst targets' other IK branches (distinct local optima at the current
  /// lengths) are swapped in one at a time and re-solved in one batch.
  int branch_rounds = 2;
  int branch_targets = 0;       ///< worst targets tried per round (0: all)
  int branch_alternatives = 3;  ///< branches tried per target
  /// Only near misses switch branches: E_task below this times the number of
  /// targets (a structure far from reaching them has no wrong branch to fix).
  double branch_threshold = 0.01;
  /// Iterations of each NLP, on either path (Ipopt's max_iter, the sparse
  /// minimiser's Levenberg-Marquardt steps).
  int nlp_max_iterations = 100;
  /// Ipopt's tol for the sweep: the per-pose refinement makes E_task exact at
  /// the NLP's lengths, so lengths need first-order accuracy only. (The
  /// sparse path is another minimiser with its own stopping tests, fixed at
  /// SparseJointOptions' defaults: joint_sparse.hpp.)
  double nlp_tolerance = 1e-6;
  /// Ipopt's tol for the unconstrained solves: a structure with fewer joints
  /// than pose dimensions reaches its targets only on a thin set of lengths,
  /// which a loose tolerance stops short of.
  double top_tolerance = 1e-10;
  IkOptions ik = {.max_starts = 6};  ///< per-pose refinement policy
  /// On tasks of `large_task_targets` targets or more the refinement runs at
  /// most `large_task_starts` starts per pose: the least squares' own q, the
  /// previous point's and q = 0 (ik.max_starts still caps it). There the
  /// least squares' q was the best of six starts on 99 % of the poses or more
  /// and the starts were 75-80 % of the solve (bench/notebook/experiments.md, "The
  /// refinement's starts on large tasks").
  int large_task_targets = 100;
  int large_task_starts = 3;
  /// Structures without joints: points sampled evenly over the total length
  /// (FK only, no NLP).
  int rigid_points = 400;
  /// Ipopt's print_level in every NLP of the solve (0: silent, 5: its log).
  int ipopt_print_level = 0;
  /// Ipopt options "name=value" applied over rdopt's own (joint_nlp.hpp).
  std::vector<std::string> ipopt_options = {};
  NlpPath nlp = NlpPath::kAuto;
  /// kAuto's switch-over: the sparse path from this many targets on (1: on
  /// every task, where it was measured faster at equal fronts; the figures:
  /// bench/notebook/experiments.md, "Ipopt vs the sparse path").
  int sparse_from_targets = 1;
  /// Threads of the per-pose refinement and of the sparse solves (Ipopt's
  /// stay on the calling thread). The result does not depend on them.
  int threads = 1;

  /// Whether a task of this many targets gets the large tasks' settings
  /// (here and in the hybrid's screening).
  bool large_task(std::size_t targets) const { return targets >= static_cast<std::size_t>(large_task_targets); }

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, StructureSolveOptions>
void fields(V& v, T& o) {
  v(o.sweep_points, o.adaptive_points, o.reweight_rounds, o.top_reweight_rounds, o.reweight_stop, o.reweight_delta);
  v(o.random_candidates, o.top_starts, o.branch_rounds, o.branch_targets, o.branch_alternatives, o.branch_threshold);
  v(o.nlp_max_iterations, o.nlp_tolerance, o.top_tolerance, o.ik, o.rigid_points);
  v(o.ipopt_print_level, o.ipopt_options, o.nlp, o.sparse_from_targets, o.threads);
  v(o.large_task_targets, o.large_task_starts, o.reach_bisections);
}

/// What one solve is given besides its policy: the seed its random choices
/// (initial lengths, IK starts) derive from, and its wall-clock limit. Set
/// once, where the solve is planned (a search's job, a command's call).
struct SolveRun {
  std::uint64_t seed = 0;
  /// Wall-clock limit of the whole solve (nullopt: none).
  std::optional<std::chrono::duration<double>> time_budget = std::nullopt;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, SolveRun>
void fields(V& v, T& r) { v(r.seed, r.time_budget); }

/// What a structure solve did.
struct StructureSolveSummary {
  int nlp_solves = 0;
  int nlp_iterations = 0;
  double nlp_time_s = 0;  ///< in Ipopt
  int sparse_solves = 0;  ///< the sparse path's least squares (one per point and round)
  int sparse_iterations = 0;
  double sparse_time_s = 0;
  double ik_time_s = 0;  ///< in the per-pose refinement
  double wall_time_s = 0;
  bool timed_out = false;  ///< its time budget ended it
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, StructureSolveSummary>
void fields(V& v, T& s) {
  v(s.nlp_solves, s.nlp_iterations, s.nlp_time_s, s.sparse_solves, s.sparse_iterations, s.sparse_time_s);
  v(s.ik_time_s, s.wall_time_s, s.timed_out);
}

struct StructureFront {
  CanonicalStructure structure;
  std::vector<DesignResult> points;  ///< non-dominated among themselves, by E_design ascending
  bool reaches_all = false;          ///< some point has E_task below the task tolerance
  StructureSolveSummary summary;
};

/// The structure's front over its length cost.
StructureFront solve_structure(const problems::Problem& problem, const CanonicalStructure& structure,
                               const StructureSolveOptions& options = {}, const std::vector<Solution>& warm = {},
                               const SolveRun& run = {});

/// One point: the best design of the structure with sum c L <= length_sum.
/// Throws std::invalid_argument if length_sum is below the structure's least
/// length cost (or NaN).
StructureFront solve_structure_at_length(const problems::Problem& problem, const CanonicalStructure& structure,
                                         double length_sum, const StructureSolveOptions& options = {},
                                         const std::vector<Solution>& warm = {}, const SolveRun& run = {});

/// Points at given length costs, each started from its own warm start (a
/// neighbouring point of the front, shrunk to the budget if longer), all
/// solved in one batch: how the hybrid fills gaps of the global front.
StructureFront solve_structure_at_lengths(const problems::Problem& problem, const CanonicalStructure& structure,
                                          const std::vector<double>& length_sums,
                                          const std::vector<Solution>& warm_per_point,
                                          const StructureSolveOptions& options = {}, const SolveRun& run = {});

}  // namespace rdopt::solver
