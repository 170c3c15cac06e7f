// The sparse joint least squares (rdopt/solver/inner/joint_sparse.hpp)
// solved by Ceres: its Levenberg-Marquardt with a Schur linear solver, the
// bounds as boxes. Ceres projects steps onto the boxes, which stalls at a
// bound the objective pushes against, so the active sets change over a few
// solves (active_set_rounds): each Levenberg-Marquardt solve holds the
// variables at their bounds and the budget binding or not, each corrects the
// sets the last one ended with, done once they stay. A reference for the
// tests, not a production path (5-10x the iterations of rdopt's own).
#pragma once

#include "rdopt/solver/inner/joint_nlp.hpp"

namespace rdopt::solver::testing_reference {

/// Ceres's linear solver for the eliminated system.
enum class CeresSchur {
  kSparse,     ///< SPARSE_SCHUR with SuiteSparse's CHOLMOD
  kDense,      ///< DENSE_SCHUR
  kIterative,  ///< ITERATIVE_SCHUR with the SCHUR_JACOBI preconditioner
};

struct CeresSparseOptions {
  CeresSchur linear_solver = CeresSchur::kSparse;
  int max_iterations = 100;  ///< per round
  /// Ceres's convergence tests. Tight: a front's E_task moves with the
  /// lengths at first order.
  double function_tolerance = 1e-15;
  double gradient_tolerance = 1e-15;
  double parameter_tolerance = 1e-12;
  int active_set_rounds = 8;
  double budget_tolerance = 1e-9;  ///< the budget binds once sum c L exceeds it by more
  int threads = 1;                 ///< Ceres's threads for one problem
};

/// As solve_joint_sparse: from `start`, the lengths within their bounds and
/// the budget, the joints within their limits.
JointSolution solve_joint_sparse_ceres(const JointProblem& problem, const JointStart& start,
                                       const CeresSparseOptions& options = {});

}  // namespace rdopt::solver::testing_reference
