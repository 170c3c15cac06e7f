#include "rdopt/solver/inner/joint_sparse.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "rdopt/solver/inner/sparse_variables.hpp"
#include "rdopt/solver/support/require.hpp"

namespace rdopt::solver::sparse {

void check_sizes(const JointProblem& problem, const JointStart& start) {
  const model::Chain& chain = *problem.chain;
  const int M = chain.num_modules(), nq = chain.num_joints();
  const std::size_t T = problem.targets.size();
  if (static_cast<int>(problem.length_bounds.size()) != M || static_cast<int>(start.lengths.size()) != M ||
      start.q.size() != T || (!start.weights.empty() && start.weights.size() != T) ||
      (!problem.length_costs.empty() && static_cast<int>(problem.length_costs.size()) != M) ||
      std::any_of(start.q.begin(), start.q.end(), [nq](const Eigen::VectorXd& q) { return q.size() != nq; })) {
    throw std::invalid_argument("solve_joint_sparse: sizes do not match the chain and targets");
  }
}

}  // namespace rdopt::solver::sparse

namespace rdopt::solver {

void SparseJointOptions::validate() const {
  const Require require("SparseJointOptions");
  require(max_iterations >= 1, "max_iterations must be at least 1");
  require(decrease_tolerance >= 0 && gradient_tolerance >= 0 && parameter_tolerance >= 0,
          "the tolerances must not be negative");
  require(budget_tolerance > 0, "budget_tolerance must be > 0");
}

JointSolution solve_joint_sparse(const JointProblem& problem, const JointStart& start, const SparseJointOptions& o) {
  o.validate();
  sparse::check_sizes(problem, start);
  sparse::Variables v(problem, start);
  JointSolution out;
  sparse::minimize_projected_lm(v, o, out);
  v.solution(out);
  return out;
}

}  // namespace rdopt::solver
