// rdopt's gradient-hybrid search: a genetic search over structures (the N
// module types) whose every evaluation is the structure's whole front from the
// structure solve (inner/structure_front.hpp: one least squares over the
// lengths and every target's joint vector per point of its sweep - rdopt's
// projected Levenberg-Marquardt by default, or Ipopt's batched joint NLP -
// refined pose by pose).
//
//  - structures are canonicalised (structure.hpp) and memoised: each
//    equivalence class is solved once; a structure whose best conceivable
//    point, (0, DOF + its shortest total length), is already dominated is not
//    solved at all;
//  - fitness: a structure's exclusive contribution to the global front's
//    hypervolume; structures off the front rank by how far their points are
//    from it (additive epsilon);
//  - children: binary tournaments, uniform crossover of module types, then
//    mutation (change a type, swap neighbours, turn a joint into F or an F
//    into a joint); the best `population` structures survive (elitism);
//  - screening: screen_factor times more children are bred than solved; each
//    is evaluated cheaply by per-pose IK at its relative's lengths and at
//    lengths scaled to the targets, and only those whose screened designs are
//    closest to the front (additive epsilon) get the structure solve;
//  - pre-screening: from the second generation on, every canonical structure
//    with 2..prescreen_max_dof joint variables is screened once (IK at
//    lengths scaled to the targets, and on the small levels at its
//    relative's), one DOF level per generation; the unsolved ones compete with each
//    generation's bred children for at most half of the structure solves, by the
//    same measure;
//  - polishing: the most accurate front point of each structure on the front
//    that misses targets is re-solved once at unlimited length, reweighted
//    towards the sum of norms (new structures get least squares only);
//  - a child starts from the solution of its nearest evaluated relative
//    (fewest differing modules), mapped onto its modules;
//  - gap filling: each generation also re-solves structures already found at
//    total lengths inside the largest gaps of the global front (a structure's
//    front is a continuous curve the structure solve samples at a few points);
//  - a generation's structures are solved in parallel in worker processes
//    (Ipopt is not thread-safe) and taken in order: the front depends on the
//    seed, not on the number of workers (given a structure budget).
#pragma once

#include <algorithm>
#include <cstdint>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/inner/structure_front.hpp"
#include "rdopt/solver/search/budget.hpp"
#include "rdopt/solver/search/run_context.hpp"

namespace rdopt::solver {

struct HybridOptions {
  /// Wall clock and/or structures solved.
  Budget budget = default_budget(Method::kHybrid);
  /// Workers, seed, pool, store, progress, a resumed run's elapsed time.
  RunContext run = {};
  int population = 24;  ///< structures kept as parents
  int batch = 0;        ///< structures per generation (0: default_batch(run.workers))
  /// From this generation on, the next one is planned while it runs (from
  /// the generations before it) and its jobs are its spares, so no worker
  /// waits. The first ones are planned from every reply before them: they
  /// carry the pre-screen's DOF levels, each ranked against the front the
  /// level before left (planned ahead from generation 1, fk-hang5's median
  /// share at 2 s fell from 90.9 to 74.1 %; from 4 it stays 90.9 %).
  int plan_ahead_from = 4;
  double crossover_prob = 0.5;
  /// Children bred per solved structure: all are screened (per-pose IK at
  /// their relative's lengths and at lengths scaled to the targets), the
  /// closest to the front are solved.
  int screen_factor = 6;
  /// Structures with 2..prescreen_max_dof joint variables are all screened
  /// after the first generation (0: none).
  int prescreen_max_dof = 4;
  /// On long chains the pre-screen stops at the largest DOF whose structures
  /// number at most this many.
  long long prescreen_max_structures = 30000;
  /// The generation that runs the pre-screen (>= 1).
  int prescreen_generation = 1;
  /// Pre-screen one DOF level per generation (2 in prescreen_generation, 3
  /// in the next, ...), so the best of a level are solved while the next is
  /// screened, instead of every level in prescreen_generation.
  bool prescreen_by_level = true;
  /// The pre-screen's IK starts per pose (0: ik.max_starts). It only ranks
  /// structures, and fewer starts (with the re-screen below) reach the
  /// reference front sooner (docs/hybrid.md, "Pre-screen starts").
  int prescreen_starts = 2;
  /// A DOF level above prescreen_relative_max_dof (screened at the three
  /// scales only) takes more starts than prescreen_starts, up to
  /// ik.max_starts, while its pose solves (three scales at every target of
  /// every structure of the level) stay within this many (0: never): two
  /// starts misrank structures that the level's best depend on, and the
  /// default admits the servo catalog's 4-DOF level on its 6 targets at 2.
  long long prescreen_level_pose_solves = 150000;
  /// Then the best this many of each DOF level screened with fewer than
  /// ik.max_starts are screened again with them.
  int prescreen_rescreen = 16;
  /// Pre-screened structures of at most this many joint variables are also
  /// screened at their nearest solved relative's lengths (the bred
  /// children's first screen point): the uniform scales can rank a
  /// structure far from its own optimum. Larger levels (the servo catalog's
  /// 4-DOF one: 4,131 structures) would wait longer for their solves.
  int prescreen_relative_max_dof = 3;
  /// Gap-filling rounds after the structure budget is spent (or every
  /// structure is solved), while time remains.
  int final_fill_rounds = 4;
  /// Segment probes per generation (plan_segment_probes; 0: none): stretches
  /// between a structure's own points, on the front or behind it, that could
  /// still add to the front, re-solved at their middles. Stretches narrower
  /// than probe_min_width (E_design) are not probed.
  int probe_jobs = 2;
  double probe_min_width = 1e-3;
  /// The per-pose IK of the screening and of every structure solve (it
  /// replaces the `ik` of the three solve options below).
  IkOptions ik = {.max_starts = 6};
  /// How every structure solve solves its NLPs (it replaces the `nlp` of the
  /// three solve options below): one choice for the whole run.
  NlpPath nlp = NlpPath::kAuto;
  /// The screening's IK starts per pose on tasks of solve.large_task_targets
  /// targets or more (at most ik.max_starts): a screen only ranks
  /// structures, and there its starts took most of the workers' time
  /// (bench/notebook/experiments.md, "Screening on large tasks").
  int large_task_screen_starts = 1;
  /// The solve of a new structure: lean (gap filling densifies later).
  StructureSolveOptions solve = {.sweep_points = 6, .adaptive_points = 4, .reweight_rounds = 0};
  /// The re-solve of a front structure's most accurate point at unlimited
  /// length, reweighted towards the sum of norms (plan_polish).
  StructureSolveOptions polish = {.reweight_rounds = 6};
  /// The solve of gap-filling points (reweighted towards the sum of norms).
  StructureSolveOptions fill = {.reweight_rounds = 1};
  /// Under a time budget, every structure job (solve, polish, fill) stops
  /// after this many seconds, or at the run's end if that comes first;
  /// without one, jobs end by their iteration and start limits alone.
  double job_time_limit_s = 5.0;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
  /// 4 structures per worker, at least 8: enough that a worker rarely waits
  /// for a generation's last job, not so many that the breeding lags.
  static int default_batch(int workers) { return std::max(8, 4 * workers); }
  /// The batch in force.
  int batch_in_force() const { return batch > 0 ? batch : default_batch(run.workers); }
};

/// Runs the search. Throws std::invalid_argument for invalid options.
SearchResult run_hybrid(const problems::Problem& problem, const HybridOptions& options);

}  // namespace rdopt::solver
