// Internal to solver/inner. What the minimiser of the sparse joint least
// squares (joint_sparse.hpp) and the tests' Ceres reference share: the variables - the lengths L and every
// target's x_t, where a joint whose range is proportional to its module's
// length is the fraction u = q / L, which makes its limits a box - the
// residual of one target, the projection onto the length budget, and the
// solution read back.
#pragma once

#include <ceres/ceres.h>

#include <cmath>
#include <memory>
#include <vector>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/joint_sparse.hpp"

namespace rdopt::solver::sparse {

// Which joints are solved as fractions u = q / L of their module's length.
struct JointParametrisation {
  const model::Chain& chain;
  bool proportional(int j) const { return chain.is_proportional(j); }
  // q from the solver's variables x at lengths L.
  double q(int j, const double* L, const double* x) const {
    return proportional(j) ? x[j] * L[chain.joint_module(j)] : x[j];
  }
};

// sqrt(w_t) e_t(L, q_t(L, x_t)) with parameter blocks [L (M), x_t (nq)]
// (L alone for a rigid chain); Jacobians row-major, 6 x M and 6 x nq.
class TargetResidual final : public ceres::CostFunction {
 public:
  TargetResidual(const model::Chain& chain, const model::Target& target, double weight);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const model::Chain& chain_;
  const model::Target& target_;
  double scale_;
  mutable model::KinematicsData kd_;  // one problem evaluates on one thread at a time per block
  mutable Eigen::VectorXd q_;
};

/// v within 1e-9 of the range (plus 1e-9) of b's lower or upper bound: a
/// length there is not free to move for the budget's multiplier.
inline bool on_a_bound(double v, const model::Interval& b) {
  const double tol = 1e-9 * (1.0 + b.upper - b.lower);
  return v <= b.lower + tol || v >= b.upper - tol;
}

/// y's lengths that are neither fixed (lower = upper) nor held moved along c
/// onto sum c y = budget within their bounds: the exact root of the
/// piecewise-linear sum c clamp(y - lambda c) = budget (all at a bound if the
/// budget lies outside the bounds' range).
void project_onto_budget(const std::vector<model::Interval>& bounds, const std::vector<double>& costs, double budget,
                         const std::vector<char>& held, double* y);

/// The variables of one solve and the problem they belong to.
struct Variables {
  /// L clamped into its bounds and scaled onto the budget (as the Ipopt path
  /// starts), x_t clamped into the joints' boxes; a residual per target.
  Variables(const JointProblem& problem, const JointStart& start);

  int M() const { return chain.num_modules(); }
  int nq() const { return chain.num_joints(); }
  std::size_t T() const { return p.targets.size(); }
  double* x(std::size_t t) { return xs.data() + t * static_cast<std::size_t>(nq()); }
  const double* x(std::size_t t) const { return xs.data() + t * static_cast<std::size_t>(nq()); }
  double weight(std::size_t t) const { return start.weights.empty() ? 1.0 : start.weights[t]; }
  bool budgeted() const { return std::isfinite(start.length_budget); }
  double cost(const std::vector<double>& lengths) const;

  /// The lengths onto the budget, q from x within the limits at those
  /// lengths, and the objective there, into `out` (its iterations and status
  /// are the minimiser's).
  void solution(JointSolution& out);

  const JointProblem& p;
  const JointStart& start;
  const model::Chain& chain;
  const JointParametrisation param;
  const std::vector<double> c;  ///< the length costs (all 1 if the problem has none)
  std::vector<double> L;
  /// Every target's x_t, in target order in one buffer: Ceres orders the
  /// eliminated blocks by address, so this keeps its order (and the result's
  /// last bits) independent of where the allocator puts them.
  std::vector<double> xs;
  std::vector<model::Interval> box;  ///< x's box per joint
  std::vector<std::unique_ptr<TargetResidual>> residuals;
};

/// Throws std::invalid_argument unless the start's and the problem's sizes match the chain.
void check_sizes(const JointProblem& problem, const JointStart& start);

/// The minimiser, from the variables' start; it leaves its point in `v`.
void minimize_projected_lm(Variables& v, const SparseJointOptions& o, JointSolution& out);

}  // namespace rdopt::solver::sparse
