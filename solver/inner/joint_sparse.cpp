#include "solver/inner/joint_sparse.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "model/kinematics.hpp"
#include "solver/inner/joint_tnlp.hpp"

namespace rdopt::solver {

namespace {

// Which joints are solved as fractions u = q / L of their module's length.
struct JointParametrisation {
  const model::Chain& chain;
  bool proportional(int j) const { return chain.is_proportional(j); }
  // q from the solver's variables x at lengths L.
  double q(int j, const double* L, const double* x) const {
    return proportional(j) ? x[j] * L[chain.joint_module(j)] : x[j];
  }
};

// sqrt(w_t) e_t(L, q_t(L, x_t)) with parameter blocks [L (M), x_t (nq)].
class TargetResidual final : public ceres::CostFunction {
 public:
  TargetResidual(const model::Chain& chain, const model::Target& target, double weight)
      : chain_(chain), target_(target), scale_(std::sqrt(weight)), kd_(chain), q_(chain.num_joints()) {
    set_num_residuals(6);
    mutable_parameter_block_sizes()->push_back(chain.num_modules());
    mutable_parameter_block_sizes()->push_back(chain.num_joints());
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int M = chain_.num_modules(), nq = chain_.num_joints();
    const double* L = parameters[0];
    const double* x = parameters[1];
    const JointParametrisation p{chain_};
    for (int j = 0; j < nq; ++j) q_[j] = p.q(j, L, x);
    const std::span<const double> lengths(L, static_cast<std::size_t>(M));
    const bool derivatives = jacobians != nullptr && (jacobians[0] != nullptr || jacobians[1] != nullptr);
    if (derivatives) {
      model::compute_pose_error_derivatives(chain_, lengths, q_, target_, kd_);
    } else {
      model::compute_pose_error(chain_, lengths, q_, target_, kd_);
    }
    Eigen::Map<model::Vector6d> r(residuals);
    r = scale_ * kd_.e;
    if (!derivatives) return kd_.e.allFinite();
    using RowMajor = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>;
    if (jacobians[0] != nullptr) {  // d/dL: the lengths' own effect plus the proportional joints' q = u L
      Eigen::Map<RowMajor> JL(jacobians[0], 6, M);
      JL = scale_ * kd_.de_dL;
      for (int j = 0; j < nq; ++j) {
        if (p.proportional(j)) JL.col(chain_.joint_module(j)) += scale_ * x[j] * kd_.de_dq.col(j);
      }
    }
    if (jacobians[1] != nullptr) {
      Eigen::Map<RowMajor> Jx(jacobians[1], 6, nq);
      for (int j = 0; j < nq; ++j) {
        Jx.col(j) = scale_ * (p.proportional(j) ? L[chain_.joint_module(j)] : 1.0) * kd_.de_dq.col(j);
      }
    }
    return kd_.e.allFinite();
  }

 private:
  const model::Chain& chain_;
  const model::Target& target_;
  double scale_;
  mutable model::KinematicsData kd_;  // one problem evaluates on one thread at a time per block
  mutable Eigen::VectorXd q_;
};

// The augmented Lagrangian's term of the budget g(L) = sum c L - budget <= 0:
// (rho / 2) max(0, g + lambda / rho)^2, as the residual sqrt(rho) max(0, g + lambda / rho).
class BudgetResidual final : public ceres::CostFunction {
 public:
  BudgetResidual(std::vector<double> costs, double budget) : c_(std::move(costs)), budget_(budget) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(c_.size()));
  }
  void set(double rho, double lambda) { rho_ = rho, lambda_ = lambda; }
  double g(const double* L) const {
    double sum = 0;
    for (std::size_t m = 0; m < c_.size(); ++m) sum += c_[m] * L[m];
    return sum - budget_;
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double shifted = g(parameters[0]) + lambda_ / rho_;
    const double s = std::sqrt(rho_);
    residuals[0] = shifted > 0 ? s * shifted : 0.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (std::size_t m = 0; m < c_.size(); ++m) jacobians[0][m] = shifted > 0 ? s * c_[m] : 0.0;
    }
    return true;
  }

 private:
  std::vector<double> c_;
  double budget_;
  double rho_ = 1.0, lambda_ = 0.0;
};

ceres::LinearSolverType linear_solver(SchurSolver s) {
  switch (s) {
    case SchurSolver::kDense: return ceres::DENSE_SCHUR;
    case SchurSolver::kIterative: return ceres::ITERATIVE_SCHUR;
    case SchurSolver::kSparse: break;
  }
  return ceres::SPARSE_SCHUR;
}

// One solve: the variables, the Ceres problem over them, and the
// augmented-Lagrangian rounds on the budget.
class SparseJointSolve {
 public:
  SparseJointSolve(const JointProblem& problem, const JointStart& start, const SparseJointOptions& o)
      : p_(problem), start_(start), o_(o), chain_(*problem.chain), param_{chain_},
        c_(problem.length_costs.empty() ? std::vector<double>(chain_.num_modules(), 1.0) : problem.length_costs) {}

  JointSolution run() {
    start_variables();
    build();
    JointSolution out = minimize();
    solution(out);
    return out;
  }

 private:
  int M() const { return chain_.num_modules(); }
  int nq() const { return chain_.num_joints(); }
  double weight(std::size_t t) const { return start_.weights.empty() ? 1.0 : start_.weights[t]; }
  bool budgeted() const { return std::isfinite(start_.length_budget); }

  // L clamped into its bounds and scaled onto the budget (as the Ipopt path
  // starts), x_t clamped into the joints' boxes.
  void start_variables() {
    L_.resize(M());
    for (int m = 0; m < M(); ++m) L_[m] = std::clamp(start_.lengths[m], p_.length_bounds[m].lower, p_.length_bounds[m].upper);
    scale_onto_budget(p_.length_bounds, c_, start_.length_budget, L_);
    box_.resize(nq());
    for (int j = 0; j < nq(); ++j) {
      box_[j] = param_.proportional(j) ? chain_.proportional_range(j) : joint_box(chain_, p_.length_bounds, j);
    }
    x_.assign(p_.targets.size(), std::vector<double>(static_cast<std::size_t>(nq())));
    for (std::size_t t = 0; t < x_.size(); ++t) {
      for (int j = 0; j < nq(); ++j) {
        const double v = param_.proportional(j) ? start_.q[t][j] / L_[chain_.joint_module(j)] : start_.q[t][j];
        x_[t][j] = std::clamp(v, box_[j].lower, box_[j].upper);
      }
    }
  }

  // The length block (bounded; fixed lengths held by a subset manifold, as a
  // box needs an interior), a joint block and a residual per target, the
  // budget's residual; the joint blocks are eliminated first.
  void build() {
    cp_.AddParameterBlock(L_.data(), M());
    std::vector<int> fixed;
    for (int m = 0; m < M(); ++m) {
      if (p_.length_bounds[m].lower == p_.length_bounds[m].upper) {
        fixed.push_back(m);
        continue;
      }
      cp_.SetParameterLowerBound(L_.data(), m, p_.length_bounds[m].lower);
      cp_.SetParameterUpperBound(L_.data(), m, p_.length_bounds[m].upper);
    }
    if (static_cast<int>(fixed.size()) == M()) {
      cp_.SetParameterBlockConstant(L_.data());
    } else if (!fixed.empty()) {
      cp_.SetManifold(L_.data(), new ceres::SubsetManifold(M(), fixed));
    }
    ordering_ = std::make_shared<ceres::ParameterBlockOrdering>();
    for (std::size_t t = 0; t < x_.size(); ++t) {
      cp_.AddParameterBlock(x_[t].data(), nq());
      for (int j = 0; j < nq(); ++j) {
        cp_.SetParameterLowerBound(x_[t].data(), j, box_[j].lower);
        cp_.SetParameterUpperBound(x_[t].data(), j, box_[j].upper);
      }
      ordering_->AddElementToGroup(x_[t].data(), 0);
      cp_.AddResidualBlock(new TargetResidual(chain_, p_.targets[t], weight(t)), nullptr, L_.data(), x_[t].data());
    }
    ordering_->AddElementToGroup(L_.data(), 1);
    if (budgeted()) {
      budget_ = new BudgetResidual(c_, start_.length_budget);
      cp_.AddResidualBlock(budget_, nullptr, L_.data());
    }
  }

  ceres::Solver::Options solver_options() const {
    ceres::Solver::Options so;
    so.linear_solver_type = linear_solver(o_.linear_solver);
    so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    so.preconditioner_type = ceres::SCHUR_JACOBI;
    so.linear_solver_ordering = ordering_;
    so.max_num_iterations = o_.max_iterations;
    so.function_tolerance = o_.function_tolerance;
    so.gradient_tolerance = o_.gradient_tolerance;
    so.parameter_tolerance = o_.parameter_tolerance;
    so.num_threads = o_.threads;
    so.logging_type = ceres::SILENT;
    return so;
  }

  // Levenberg-Marquardt rounds; between them the budget's multiplier is
  // updated, and its penalty raised where the excess shrinks too slowly.
  // Done once the budget holds and the multiplier is complementary to it (a
  // positive multiplier on a slack budget still pulls the lengths in).
  JointSolution minimize() {
    const ceres::Solver::Options so = solver_options();
    JointSolution out;
    double rho = 1.0, lambda = 0.0, last_g = 0.0;
    for (int round = 0; round < o_.budget_rounds; ++round) {
      if (budget_) budget_->set(rho, lambda);
      ceres::Solver::Summary summary;
      ceres::Solve(so, &cp_, &summary);
      out.iterations += static_cast<int>(summary.iterations.size());
      if (summary.termination_type == ceres::FAILURE) {
        out.status = JointStatus::kFailed;
        break;
      }
      out.status = summary.termination_type == ceres::CONVERGENCE ? JointStatus::kSolved : JointStatus::kIterationLimit;
      if (!budget_) break;
      const double g = budget_->g(L_.data());
      const double next = std::max(0.0, lambda + rho * g);
      const bool done = g <= o_.budget_tolerance && (next == 0.0 || g >= -o_.budget_tolerance);
      lambda = next;
      if (done) break;
      if (g > o_.budget_tolerance && round > 0 && g > 0.25 * last_g) rho *= 10.0;
      last_g = std::max(g, 0.0);
    }
    return out;
  }

  // The lengths onto the budget, q from x within the limits at those lengths,
  // and the objective there.
  void solution(JointSolution& out) {
    scale_onto_budget(p_.length_bounds, c_, start_.length_budget, L_);
    out.lengths = L_;
    out.objective = 0;
    model::KinematicsData kd(chain_);
    for (std::size_t t = 0; t < x_.size(); ++t) {
      Eigen::VectorXd q(nq());
      for (int j = 0; j < nq(); ++j) {
        const model::Interval lim = joint_limits_at(chain_, p_.length_bounds, j, L_[chain_.joint_module(j)]);
        q[j] = std::clamp(param_.q(j, L_.data(), x_[t].data()), lim.lower, lim.upper);
      }
      model::compute_pose_error(chain_, std::span<const double>(L_), q, p_.targets[t], kd);
      out.objective += 0.5 * weight(t) * kd.e.squaredNorm();
      out.q.push_back(std::move(q));
    }
  }

  const JointProblem& p_;
  const JointStart& start_;
  const SparseJointOptions& o_;
  const model::Chain& chain_;
  const JointParametrisation param_;
  const std::vector<double> c_;
  std::vector<double> L_;
  std::vector<std::vector<double>> x_;
  std::vector<model::Interval> box_;
  ceres::Problem cp_;
  std::shared_ptr<ceres::ParameterBlockOrdering> ordering_;
  BudgetResidual* budget_ = nullptr;  // owned by cp_
};

}  // namespace

void SparseJointOptions::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("SparseJointOptions: " + what);
  };
  require(max_iterations >= 1, "max_iterations must be at least 1");
  require(function_tolerance >= 0 && gradient_tolerance >= 0 && parameter_tolerance >= 0,
          "the tolerances must not be negative");
  require(budget_rounds >= 1, "budget_rounds must be at least 1");
  require(budget_tolerance > 0, "budget_tolerance must be > 0");
  require(threads >= 1 && threads <= 256, "threads must be from 1 to 256");
}

JointSolution solve_joint_sparse(const JointProblem& problem, const JointStart& start, const SparseJointOptions& o) {
  o.validate();
  const model::Chain& chain = *problem.chain;
  const int M = chain.num_modules(), nq = chain.num_joints();
  const std::size_t T = problem.targets.size();
  if (static_cast<int>(problem.length_bounds.size()) != M || static_cast<int>(start.lengths.size()) != M ||
      start.q.size() != T || (!start.weights.empty() && start.weights.size() != T) ||
      (!problem.length_costs.empty() && static_cast<int>(problem.length_costs.size()) != M) ||
      std::any_of(start.q.begin(), start.q.end(), [nq](const Eigen::VectorXd& q) { return q.size() != nq; })) {
    throw std::invalid_argument("solve_joint_sparse: sizes do not match the chain and targets");
  }
  if (nq == 0) throw std::invalid_argument("solve_joint_sparse: the chain has no joints");
  SparseJointSolve solve(problem, start, o);
  return solve.run();
}

}  // namespace rdopt::solver
