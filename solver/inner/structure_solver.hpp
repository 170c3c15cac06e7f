// Internal to the structure solve (structure_front.hpp): the solver of one
// structure's front and its building blocks. structure_steps.cpp holds the
// blocks (per-pose refinement, batched least squares with reweighting, the
// exact-reach solve, initial states, branch switching); structure_sweeps.cpp
// the sweeps made of them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "rdopt/solver/support/clock.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/support/thread_pool.hpp"
#include "rdopt/solver/inner/joint_nlp.hpp"
#include "rdopt/solver/inner/structure_front.hpp"

namespace rdopt::solver {

class StructureSolver {
 public:
  StructureSolver(const problems::Problem& problem, const CanonicalStructure& s, const StructureSolveOptions& o,
                  const SolveRun& run);

  /// The sweeps (structure_sweeps.cpp).
  StructureFront run(const std::vector<Solution>& warm);
  StructureFront run_points(const std::vector<double>& length_sums, const std::vector<Solution>& warm);
  StructureFront run_at(double length_sum, const std::vector<Solution>& warm);

 private:
  /// A point of the solve: reduced lengths, a joint vector and error per target.
  struct State {
    std::vector<double> L;
    std::vector<Eigen::VectorXd> q;
    std::vector<double> errors;
    double e_task = std::numeric_limits<double>::infinity();
  };

  /// The random streams of the per-pose IK, one per use, so that a point's
  /// result does not depend on what else the solve did. Round r of state k of
  /// a batch on stream s draws from s * 4096 + k * 16 + r (r = 15: its shrink
  /// to the shortest length).
  enum Stream : std::uint64_t {
    kTopRounds = 1,          ///< the unconstrained solves
    kAtLengthRounds = 2,     ///< run_at's solves
    kSweepRounds = 3,        ///< the first sweep batch
    kAdaptiveRounds = 5,     ///< the adaptive batch
    kPointRounds = 9,        ///< run_points' solves
    kSweepStart = 200,       ///< + k: the shrunk start of sweep point k
    kAdaptiveStart = 300,    ///< + k: the shrunk start of adaptive point k (from 1)
    kPointStart = 400,       ///< + k: the shrunk start of run_points' point k
    kInitial = 1000,         ///< + c: initial candidate c
    kBranchIk = 5000,        ///< + round: the IK branches of a branch-switching round
    kBranchRounds = 6000,    ///< + round: that round's solves
    kExactReach = 7777,      ///< the refinement of the exact-reach solve
    kReachBisection = 7800,  ///< + i: bisection i's shrunk start (its solve: kReachRounds)
    kReachRounds = 11,       ///< the bisections' solves
  };

  // The sweeps' parts (structure_sweeps.cpp).
  State top(const std::vector<Solution>& warm);
  void add_adaptive_points(std::vector<State> points);
  State bisect_reach_end(const std::vector<State>& points, State end);
  StructureFront run_rigid();

  // The building blocks (structure_steps.cpp).
  /// The sparse minimiser alone (it has bounds alone: not for a structure
  /// with torque limits, whose NLP is Ipopt's where a limit breaks).
  bool sparse() const { return jp_.limits == nullptr && sparse_path(); }
  /// With torque limits on the sparse path: each start by the sparse
  /// minimiser first, then by Ipopt's NLP where its optimum breaks a limit.
  bool sparse_first() const { return jp_.limits != nullptr && sparse_path(); }
  bool sparse_path() const {
    return o_.nlp == NlpPath::kSparse ||
           (o_.nlp == NlpPath::kAuto && static_cast<int>(targets_.size()) >= o_.sparse_from_targets);
  }
  std::vector<JointSolution> solve_starts(const std::vector<JointStart>& starts, const JointNlpOptions& no);
  std::vector<JointSolution> solve_nlp(const std::vector<JointStart>& starts, const std::vector<JointStart>& hints,
                                       const JointNlpOptions& no);
  /// NLP rounds of a workcell's working set of pairs (solve_nlp).
  static constexpr int kWorkingSetRounds = 3;
  bool holds_limits(const JointSolution& sol) const;
  bool out_of_time() const { return deadline_ && Clock::now() > *deadline_; }
  double lower_cost() const { return s_.min_length_cost(); }
  double cost(const std::vector<double>& L) const { return s_.length_cost(L); }
  std::uint64_t rng_seed() const;
  State refine(const std::vector<double>& L, const std::vector<std::vector<Eigen::VectorXd>>& seeds,
               std::uint64_t stream);
  State refine_impl(const std::vector<double>& L, const std::vector<std::vector<Eigen::VectorXd>>& seeds,
                    std::uint64_t stream);
  /// Targets per chunk of the per-pose refinement (the unit of its threads).
  static constexpr std::size_t kRefineChunk = 64;
  static std::vector<std::vector<Eigen::VectorXd>> seeds_of(const std::vector<const State*>& states,
                                                            std::size_t targets);
  std::vector<State> solve_ls(std::vector<State> cur, const std::vector<double>& eps, std::uint64_t stream,
                              double tolerance, int rounds = -1);
  std::vector<double> within_budget(std::vector<double> L, double eps) const;
  State shrunk(const State& from, double eps, std::uint64_t stream);
  int top_rounds() const { return o_.top_reweight_rounds < 0 ? o_.reweight_rounds : o_.top_reweight_rounds; }
  std::optional<State> exact_reach(const State& from);
  std::vector<State> initial(const std::vector<Solution>& warm);
  State switch_branches(State cur, double eps);
  void add(const State& st);
  StructureFront finish();

  const problems::Problem& problem_;
  const CanonicalStructure& s_;
  StructureSolveOptions o_;
  std::uint64_t seed_;  // the solve's (SolveRun::seed)
  model::Chain chain_;  // the reduced structure's (its lengths are unused: the NLP passes its own)
  std::vector<model::Target> targets_;
  PoseConstraintModel limit_model_;  // the structure's pose constraints (jp_.limits, if any)
  JointProblem jp_;
  Rng rng_;
  std::unique_ptr<ThreadPool> pool_;  // the refinement's chunks, the sparse solves
  Clock::time_point start_;
  std::optional<Clock::time_point> deadline_;
  double reach_tol_ = 0;
  StructureFront out_;
  std::vector<DesignResult> all_;
};

}  // namespace rdopt::solver
