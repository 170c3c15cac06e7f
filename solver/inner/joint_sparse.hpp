// The joint least squares of one structure, sparse: the same problem as the
// joint NLP's least squares (joint_nlp.hpp),
//
//   min 1/2 sum_t w_t ||e_t(L, q_t)||^2
//   s.t. sum c L <= length_budget, L in bounds, q_t in limits (q <= b L, a L <= q
//        for ranges proportional to L),
//
// solved by Ceres's Levenberg-Marquardt with bundle adjustment's structure:
// each target's joint vector couples only with itself and the few lengths, so
// a Schur complement eliminates every target's block onto the lengths (the
// targets are the points, the lengths the one camera). A joint whose range is
// proportional to its module's length is solved as the fraction u = q / L in
// [a, b], which makes its limits a box; the length budget, the one coupled
// constraint, by an augmented Lagrangian on it, and the lengths are scaled onto
// it at the end, so a solution never exceeds it. Thread-safe (Ceres; one
// problem per call).
#pragma once

#include <vector>

#include "solver/inner/joint_nlp.hpp"

namespace rdopt::solver {

/// Ceres's linear solver for the eliminated system.
enum class SchurSolver {
  kSparse,     ///< SPARSE_SCHUR with SuiteSparse's CHOLMOD
  kDense,      ///< DENSE_SCHUR
  kIterative,  ///< ITERATIVE_SCHUR with the SCHUR_JACOBI preconditioner
};

struct SparseJointOptions {
  SchurSolver linear_solver = SchurSolver::kSparse;
  int max_iterations = 100;       ///< Levenberg-Marquardt iterations per round
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  /// Augmented-Lagrangian rounds on the length budget (a budget that does
  /// not bind ends after the first).
  int budget_rounds = 10;
  /// The budget counts as met once sum c L - budget is below this (the final
  /// scaling removes the rest).
  double budget_tolerance = 1e-9;
  int threads = 1;  ///< Ceres's threads for one problem

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Solves from `start` (its weights: w_t, empty: all 1). The returned lengths
/// lie within their bounds and the budget, the joints within their limits.
/// Throws std::invalid_argument on mismatched sizes.
JointSolution solve_joint_sparse(const JointProblem& problem, const JointStart& start,
                                 const SparseJointOptions& options = {});

}  // namespace rdopt::solver
