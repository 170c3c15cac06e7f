// The joint NLP of one structure: the lengths L and the joint vectors q_t of
// every target together, solved by Ipopt (interior point, MUMPS).
//
//   least squares:  min 1/2 sum_t w_t ||e_t(L, q_t)||^2
//                   s.t. sum c L <= length_budget, L in bounds, q_t in limits,
//                        q_tj <= L_m for the prismatic joints j of module m,
//                        lower_i <= c_i(L, q_t) <= upper_i for the pose
//                        constraints i (torque limits, clearances, if any;
//                        their Hessian term by differences of their
//                        analytic Jacobian),
//                   with the exact Gauss-Newton Hessian sum_t w_t J_t^T J_t.
//   exact reach:    min sum c L  s.t. e_t(L, q_t) = 0 for all t, same bounds,
//                   with a limited-memory Hessian (the constraints' second
//                   derivatives are not available),
// with c_m the modules' length costs per metre (E_design's length part).
// Reweighting w_t = 1 / max(||e_t||, delta) over a few rounds turns the least
// squares into the sum of norms E_task (iteratively reweighted least squares).
//
// Debian's Ipopt 3.11 with sequential MUMPS is not thread-safe: call this from
// one thread per process (rdopt runs structure solves in worker processes).
// Every solve sets all of Ipopt's options afresh (nothing carries over from an
// earlier one); an ipopt.opt file in the working directory is ignored.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rdopt/solver/support/clock.hpp"
#include "rdopt/model/chain.hpp"
#include "rdopt/model/target.hpp"
#include "rdopt/solver/inner/pose_constraints.hpp"

namespace rdopt::solver {

struct JointProblem {
  const model::Chain* chain = nullptr;  ///< structure, root and axis; its own lengths are unused
  std::span<const model::Target> targets;
  std::vector<model::Interval> length_bounds;  ///< per module of the chain
  std::vector<double> length_costs = {};       ///< c_m per module of the chain; empty: all 1
  /// The pose constraints of the structure's designs, if any: then every
  /// pose also keeps lower_i <= c_i(L, q_t) <= upper_i (pose_constraints.hpp).
  const PoseConstraintModel* limits = nullptr;
};

enum class JointObjective { kLeastSquares, kExactReach };

struct JointNlpOptions {
  JointObjective objective = JointObjective::kLeastSquares;
  double length_budget = std::numeric_limits<double>::infinity();  ///< epsilon of the sweep
  std::vector<double> weights = {};                                ///< w_t (least squares); empty: all 1
  int max_iterations = 100;
  double tolerance = 1e-9;  ///< Ipopt's tol
  /// Wall-clock deadline, enforced in Ipopt's intermediate callback.
  std::optional<Clock::time_point> deadline = std::nullopt;
  /// A warm start: a small initial barrier parameter keeps Ipopt near x0.
  bool warm_start = false;
  /// Damping added to the Gauss-Newton Hessian's diagonal (Levenberg-Marquardt
  /// within Ipopt): the Hessian is singular along redundant lengths and joints,
  /// where undamped Newton steps are huge and the line search cuts them. The
  /// objective and gradient are exact, so the optimum does not move.
  double hessian_damping = 1e-6;
  /// The Hessian of the least squares: the full one, by central differences of
  /// the analytic gradient (cheap here: a joint variable moves one target's
  /// terms only), or Gauss-Newton's J^T J. Gauss-Newton ignores sum e * d2e,
  /// which dominates at targets the structure cannot reach, and then Ipopt
  /// crawls; the full Hessian (Ipopt corrects its inertia) converges there.
  bool gauss_newton = false;
  /// Least squares: stop once the objective is below this (the per-pose IK
  /// refinement polishes the last digits far faster than Ipopt).
  double objective_target = 0.0;
  /// Ipopt's print_level (0: silent, 5: its iteration log).
  int print_level = 0;
  /// Ipopt options "name=value" applied over the ones above, each with the
  /// type Ipopt registers for it (for tuning and experiments, e.g.
  /// "mumps_pivot_order=2"); an unknown name or a value Ipopt refuses throws
  /// std::invalid_argument at the solve.
  std::vector<std::string> ipopt_options = {};

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

enum class JointStatus { kSolved, kAcceptable, kReachedTarget, kIterationLimit, kTimeLimit, kInfeasible, kFailed };
const char* to_string(JointStatus s);

struct JointSolution {
  std::vector<double> lengths;     ///< within bounds and the budget (clamped)
  std::vector<Eigen::VectorXd> q;  ///< within the limits (clamped)
  double objective = 0;
  int iterations = 0;
  JointStatus status = JointStatus::kFailed;
};

/// Lengths whose length cost sum c L exceeds `budget`, with their excess over
/// the lower bounds scaled so that it is the budget (all at the lower bounds if
/// even those cost more); others unchanged. `costs` empty: all 1.
void scale_onto_budget(const std::vector<model::Interval>& bounds, const std::vector<double>& costs, double budget,
                       std::vector<double>& lengths);

/// Solves from (L0, q0). Throws std::invalid_argument on mismatched sizes.
JointSolution solve_joint_nlp(const JointProblem& problem, const std::vector<double>& L0,
                              const std::vector<Eigen::VectorXd>& q0, const JointNlpOptions& options);

/// One independent instance of a batch: its start, length budget and weights.
struct JointStart {
  std::vector<double> lengths;
  std::vector<Eigen::VectorXd> q;
  double length_budget = std::numeric_limits<double>::infinity();
  std::vector<double> weights;  ///< empty: all 1
};

/// Several independent instances of the same problem (e.g. the points of an
/// epsilon sweep) as one block-diagonal NLP in a single Ipopt call: MUMPS's
/// fixed cost per call, which dominates at this size, is paid once per
/// iteration for all of them. options.length_budget and options.weights are
/// ignored (each start carries its own).
std::vector<JointSolution> solve_joint_nlp_batch(const JointProblem& problem, const std::vector<JointStart>& starts,
                                                 const JointNlpOptions& options);

}  // namespace rdopt::solver
