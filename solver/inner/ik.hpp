// Inverse kinematics for one pose: the joint vector q within the chain's limits
// minimising ||e(q)||, e = [p_WT - p_WE; log(R_WT R_WE^T)] (docs/spec.md).
//
// Local solvers (minimise 1/2 ||e||^2, equivalent to ||e|| for one pose):
//  - kLevenbergMarquardt: a bound-constrained Levenberg-Marquardt of our own
//    (active-set projection on the box, Nielsen's damping update). It works in
//    a preallocated workspace: no allocation per iteration.
//  - kCeres: the same problem in ceres::Problem (DENSE_QR, box bounds), kept as
//    the reference the fast solver is tested and benchmarked against.
// The multi-start policy (solve_pose): q = 0 first (unless start_from_zero is
// off), then the caller's seeds
// (e.g. the solutions found for the task's other targets), then seeded random
// starts uniform in the limits, until ||e|| < tolerance or the budget
// (max_starts, and an optional wall-clock deadline) is spent.
//
// An IkSolver owns a copy of the chain and its workspace: use one per thread;
// any number of them may run in parallel.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <concepts>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "rdopt/solver/support/clock.hpp"
#include "rdopt/model/chain.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/inner/pose_constraints.hpp"

namespace rdopt::solver {

enum class IkBackend { kLevenbergMarquardt, kCeres };

/// The local solver's preallocated matrices (ik.cpp).
struct IkSolverWorkspace;
/// The pose constraints' term of a constrained local solve (ik.cpp).
class ConstraintPenalty;

struct IkOptions {
  IkBackend backend = IkBackend::kLevenbergMarquardt;
  /// A pose counts as reached when ||e|| < tolerance.
  double tolerance = 1e-6;
  /// Iterations of one local solve.
  int max_iterations = 100;
  /// Local solves per pose (q = 0, seeds and random starts together).
  int max_starts = 12;
  /// Stop a pose's restarts once this much wall time is spent (nullopt: none;
  /// a deadline makes results depend on the machine's speed).
  std::optional<std::chrono::nanoseconds> time_budget = std::nullopt;
  /// Seed of the random starts (each pose draws from its own stream).
  std::uint64_t seed = 0;
  /// Start from q = 0 before the seeds (off: the seeds first, for refining a
  /// known good solution).
  bool start_from_zero = true;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, IkOptions>
void fields(V& v, T& o) {
  v(o.backend, o.tolerance, o.max_iterations, o.max_starts, o.time_budget, o.seed, o.start_from_zero);
}

enum class IkStatus {
  kConverged,     ///< ||e|| < tolerance
  kLocalMinimum,  ///< stopped without reaching the tolerance (no further decrease)
  kMaxIterations,
};

struct IkLocalResult {
  Eigen::VectorXd q;
  double error = 0;  ///< ||e(q)||
  int iterations = 0;
  IkStatus status = IkStatus::kLocalMinimum;
  double violation = 0;  ///< of the pose constraints at q (PoseConstraints::violation); 0 without them
};

struct IkResult {
  Eigen::VectorXd q;       ///< best joint vector found (within the limits)
  double error = 0;        ///< ||e(q)||
  bool converged = false;  ///< ||e|| < tolerance, within the pose constraints
  double violation = 0;    ///< of the pose constraints at q; above kConstraintTolerance: no start held them
  int starts = 0;          ///< local solves run
  int iterations = 0;      ///< over all local solves
  int best_start = 0;      ///< 0-based index of the start that gave q
};

class IkSolver {
 public:
  /// With `limits` (the chain's, PoseConstraints::of) every local solve keeps
  /// them (an augmented Lagrangian around the Levenberg-Marquardt solver, whatever
  /// the backend: Ceres's is the unconstrained reference), and a start that
  /// holds them beats one that does not.
  explicit IkSolver(const model::Chain& chain, IkOptions options = {},
                    std::optional<PoseConstraints> limits = std::nullopt);
  ~IkSolver();
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;

  const model::Chain& chain() const { return chain_; }
  const IkOptions& options() const { return options_; }

  /// One local solve from q0 (clamped into the limits first).
  IkLocalResult solve_local(const model::Target& X_WT, const Eigen::VectorXd& q0);

  /// Distinct local optima (joint vectors more than `separation` apart,
  /// best first) from q = 0 and `starts` random starts: the IK branches of a
  /// pose, for searches that must choose between them.
  std::vector<IkLocalResult> local_optima(const model::Target& X_WT, int starts, std::uint64_t stream,
                                          double separation = 0.1);

  /// The multi-start policy. `stream` selects the random stream (use the
  /// target's index) so results do not depend on the order poses are solved in.
  IkResult solve_pose(const model::Target& X_WT, std::span<const Eigen::VectorXd> seeds = {}, std::uint64_t stream = 0);

 private:
  IkLocalResult solve_local_lm(const model::Target& X_WT, const Eigen::VectorXd& q0, const ConstraintPenalty* penalty);
  IkLocalResult solve_local_constrained(const model::Target& X_WT, const Eigen::VectorXd& q0);
  /// Augmented-Lagrangian rounds of a constrained local solve.
  static constexpr int kLoadRounds = 12;

  model::Chain chain_;
  IkOptions options_;
  std::optional<PoseConstraints> limits_;
  using Workspace = IkSolverWorkspace;
  std::unique_ptr<Workspace> ws_;
  struct CeresBackend;
  std::unique_ptr<CeresBackend> ceres_;
};

/// The joint vector and error of every target of a task.
struct TaskSolution {
  std::vector<Eigen::VectorXd> q;
  std::vector<double> errors;  ///< ||e_i||
  double e_task = 0;           ///< sum of errors
  int starts = 0;
  int iterations = 0;
  /// False if a deadline stopped it: q and errors hold the targets before it.
  bool complete = true;
};

/// Solves every target in order; each target's seeds are the solutions of the
/// targets before it. Deterministic for given options. Past `deadline` it
/// solves no further target (complete = false): a design of a large target
/// set takes seconds to evaluate, and a timed run must end on time.
TaskSolution solve_task(const model::Chain& chain, std::span<const model::Target> targets,
                        const IkOptions& options = {}, std::optional<Clock::time_point> deadline = std::nullopt);
/// Same, reusing a solver (and its workspace) built for the chain.
TaskSolution solve_task(IkSolver& solver, std::span<const model::Target> targets,
                        std::optional<Clock::time_point> deadline = std::nullopt);

/// Same for a design of a problem, under its pose constraints (PoseConstraints::of).
TaskSolution solve_task(const problems::Problem& problem, const model::Design& design, const IkOptions& options,
                        std::optional<Clock::time_point> deadline = std::nullopt);

/// Evaluates a design on a problem: IK of every target (solve_task), errors
/// recomputed by FK from the returned joint vectors. Throws
/// std::invalid_argument for a design that does not fit the problem.
DesignResult evaluate_design(const problems::Problem& problem, const model::Design& design,
                             const IkOptions& options = {});
/// The same, or nullopt if `deadline` passed before every target was solved.
std::optional<DesignResult> evaluate_design_until(const problems::Problem& problem, const model::Design& design,
                                                  const IkOptions& options, std::optional<Clock::time_point> deadline);

}  // namespace rdopt::solver
