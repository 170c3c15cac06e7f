// Internal to the joint NLP (joint_tnlp.cpp): the pose constraints of every
// target's pose, lower_i <= c_i(L, q_t) <= upper_i (pose_constraints.hpp:
// torque limits, clearances), their Jacobian over [L; q_t] and the term they
// add to the Lagrangian's Hessian, per block of the batched NLP.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rdopt/solver/inner/pose_constraints.hpp"

namespace rdopt::solver {

/// Multipliers up to this leave a pose's constraints out of the Hessian term.
inline constexpr double kNegligibleMultiplier = 1e-8;

class JointConstraintTerms {
 public:
  /// No model: no constraints (size() = 0). bounds: the reduced lengths'.
  JointConstraintTerms(const PoseConstraintModel* model, int blocks, std::vector<model::Interval> bounds);

  /// Rows per pose.
  int size() const { return size_; }
  /// Row i's bounds (the same in every block and pose).
  double lower(int i) const { return row_bounds(i, torque_rows_).lower; }
  double upper(int i) const { return row_bounds(i, torque_rows_).upper; }
  /// Block b's lengths are L (reduced): its constraints are rebuilt there.
  void set_lengths(int b, const std::vector<double>& L);
  /// c at pose q of block b.
  Eigen::VectorXd values(int b, const Eigen::VectorXd& q) const { return at_[b]->values(q); }
  /// [d c / d L, d c / d q] at pose q of block b: size() x (lengths + joints).
  Eigen::MatrixXd jacobian(int b, const Eigen::VectorXd& q) const;
  /// Per pose t of block b (at lengths L, set_lengths(b, L) called),
  /// sum_i lambda_t,i d^2 c_i / d[L; q_t]^2 by central differences of the
  /// analytic Jacobian (one-sided at a length bound; symmetrised), the
  /// limits rebuilt once per shifted length; lambda: size() per pose. A pose
  /// whose multipliers are all within kNegligibleMultiplier gets 0.
  std::vector<Eigen::MatrixXd> weighted_hessians(int b, const std::vector<double>& L,
                                                 const std::vector<Eigen::VectorXd>& q, const double* lambda) const;

 private:
  const PoseConstraintModel* model_;
  std::vector<model::Interval> bounds_;
  int lengths_;
  int size_;
  int torque_rows_;
  std::vector<std::optional<PoseConstraints>> at_;
};

}  // namespace rdopt::solver
