// The joint least squares of one structure, sparse: the same problem as the
// joint NLP's least squares (joint_nlp.hpp),
//
//   min 1/2 sum_t w_t ||e_t(L, q_t)||^2
//   s.t. sum c L <= length_budget, L in bounds, q_t in limits (q <= b L, a L <= q
//        for ranges proportional to L),
//
// solved by Levenberg-Marquardt with bundle adjustment's structure: each
// target's joint vector couples only with itself and the few lengths, so a
// Schur complement eliminates every target's block onto the lengths (the
// targets are the points, the lengths the one camera). A joint whose range is
// proportional to its module's length is solved as the fraction u = q / L in
// [a, b], which makes its limits a box. The length budget, the one coupled
// constraint, is exact: where it binds, the lengths move on the hyperplane
// sum c L = budget within their bounds (a step is projected back onto them);
// where it does not (its multiplier would be negative), the lengths keep
// their boxes alone.
//
// The minimiser is rdopt's projected Levenberg-Marquardt (projected_lm.cpp),
// which updates the active sets of the bounds and the budget at every
// iteration and forms the M x M Schur complement itself (Ceres's, whose
// projected steps stall at a bound, took 5-10x the iterations; it stays in
// the tests as the reference, tests/solver/inner/ceres_sparse_reference.hpp).
// Thread-safe (one problem per call).
#pragma once

#include <vector>

#include "rdopt/solver/inner/joint_nlp.hpp"

namespace rdopt::solver {

struct SparseJointOptions {
  int max_iterations = 100;  ///< Levenberg-Marquardt iterations
  /// It stops once a step decreases the objective by less than this
  /// fraction of it (or moves less than parameter_tolerance): Gauss-Newton
  /// converges linearly where targets stay unreached, and the objective then
  /// lies a few times this above its minimum.
  double decrease_tolerance = 1e-10;
  /// ... or once the projected gradient's largest entry is at most this.
  double gradient_tolerance = 1e-15;
  double parameter_tolerance = 1e-12;
  /// The budget binds once sum c L exceeds it by more than this (a final
  /// scaling removes the rest).
  double budget_tolerance = 1e-9;
  /// It stops at its first iteration past this wall-clock time
  /// (kTimeLimit, the best point so far); none: iterations and tolerances
  /// alone end it, the same on every machine.
  std::optional<Clock::time_point> deadline = std::nullopt;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Solves from `start` (its weights: w_t, empty: all 1). The returned lengths
/// lie within their bounds and the budget, the joints within their limits.
/// Throws std::invalid_argument on mismatched sizes.
JointSolution solve_joint_sparse(const JointProblem& problem, const JointStart& start,
                                 const SparseJointOptions& options = {});

}  // namespace rdopt::solver
