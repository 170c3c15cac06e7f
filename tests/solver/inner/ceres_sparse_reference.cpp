// The reference backend of the sparse joint least squares: Ceres's
// Levenberg-Marquardt with a Schur linear solver. rdopt solves the problem
// with its own projected Levenberg-Marquardt (solver/inner/projected_lm.cpp);
// this one, on Ceres's minimiser and linear algebra, is the independent check
// the tests compare it with.
#include "solver/inner/ceres_sparse_reference.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/sparse_variables.hpp"

namespace rdopt::solver::testing_reference {
namespace {

using sparse::on_a_bound;
using sparse::project_onto_budget;
using sparse::TargetResidual;
using sparse::Variables;

// The lengths' budget as a manifold: the lengths with sum c L = budget within
// their bounds. Its tangent space is the hyperplane c . d = 0 over the free
// lengths (the fixed ones, lower = upper, do not move), with an orthonormal
// basis B; a step x + B delta is projected back onto the bounds along c
// (L_m = clamp(y_m - lambda c_m), lambda such that the budget holds), so every
// point Ceres visits is feasible. Lengths held at a bound (the solve's active
// set) are left out of the tangent space, where a projected step would stall.
class BudgetManifold final : public ceres::Manifold {
 public:
  /// `held[m]`: length m stays where it is (at the bound it reached).
  BudgetManifold(const std::vector<model::Interval>& bounds, const std::vector<double>& costs, double budget,
                 const std::vector<char>& held)
      : bounds_(bounds), c_(costs), budget_(budget), held_(held) {
    const int M = static_cast<int>(bounds.size());
    for (int m = 0; m < M; ++m) {
      if (bounds[m].lower < bounds[m].upper && !held[m]) free_.push_back(m);
    }
    const int F = static_cast<int>(free_.size());
    Eigen::VectorXd v(F);
    for (int i = 0; i < F; ++i) v[i] = c_[free_[i]];
    basis_ = Eigen::MatrixXd::Zero(M, std::max(F - 1, 0));
    if (F < 2) return;
    // A Householder reflection maps v onto e_1; its other columns span v's complement.
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(v).householderQ();
    for (int i = 0; i < F; ++i) basis_.row(free_[i]) = Q.row(i).tail(F - 1);
  }

  int AmbientSize() const override { return static_cast<int>(bounds_.size()); }
  int TangentSize() const override { return static_cast<int>(basis_.cols()); }

  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    const int M = AmbientSize();
    Eigen::Map<Eigen::VectorXd> y(x_plus_delta, M);
    y = Eigen::Map<const Eigen::VectorXd>(x, M) + basis_ * Eigen::Map<const Eigen::VectorXd>(delta, TangentSize());
    project(y.data());
    return true;
  }
  bool PlusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobian, AmbientSize(),
                                                                                       TangentSize()) = basis_;
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    const int M = AmbientSize();
    Eigen::Map<Eigen::VectorXd>(y_minus_x, TangentSize()) =
        basis_.transpose() * (Eigen::Map<const Eigen::VectorXd>(y, M) - Eigen::Map<const Eigen::VectorXd>(x, M));
    return true;
  }
  bool MinusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        jacobian, TangentSize(), AmbientSize()) = basis_.transpose();
    return true;
  }

  /// y onto the budget within the bounds, along c (project_onto_budget).
  void project(double* y) const { project_onto_budget(bounds_, c_, budget_, held_, y); }

 private:
  const std::vector<model::Interval>& bounds_;
  const std::vector<double>& c_;
  double budget_;
  std::vector<char> held_;
  std::vector<int> free_;
  Eigen::MatrixXd basis_;
};

ceres::LinearSolverType linear_solver(CeresSchur s) {
  switch (s) {
    case CeresSchur::kDense:
      return ceres::DENSE_SCHUR;
    case CeresSchur::kIterative:
      return ceres::ITERATIVE_SCHUR;
    case CeresSchur::kSparse:
      break;
  }
  return ceres::SPARSE_SCHUR;
}

// One solve: the variables, a Ceres problem over them per round, and the
// rounds on the budget. A budget that binds is a manifold of the lengths
// (BudgetManifold), one that does not is dropped (the lengths keep their
// boxes); a round ends by checking which was right: a binding budget whose
// multiplier comes out negative (the objective wants a shorter design) is
// dropped, a dropped one that the lengths exceed binds.
class CeresRounds {
 public:
  CeresRounds(Variables& v, const CeresSparseOptions& o)
      : v_(v),
        p_(v.p),
        start_(v.start),
        o_(o),
        chain_(v.chain),
        c_(v.c),
        L_(v.L),
        box_(v.box),
        residuals_(v.residuals) {}

  void run(JointSolution& out) {
    held_L_.assign(static_cast<std::size_t>(M()), 0);
    held_x_.assign(T(), std::vector<char>(static_cast<std::size_t>(nq()), 0));
    bool binding = budgeted() && cost(L_) >= start_.length_budget - o_.budget_tolerance;
    for (int round = 0; round < o_.active_set_rounds; ++round) {
      if (binding) {
        budget_ = std::make_unique<BudgetManifold>(p_.length_bounds, c_, start_.length_budget, held_L_);
        budget_->project(L_.data());
      }
      if (!minimize(binding, out)) break;
      gradients();
      double mu = 0;  // the budget's multiplier
      if (budgeted() && !binding && cost(L_) > start_.length_budget + o_.budget_tolerance) {
        binding = true;  // the lengths exceed a budget thought slack
        held_L_.assign(held_L_.size(), 0);
        continue;
      }
      if (binding && (mu = multiplier()) < 0) {
        binding = false;  // the objective wants a shorter design: the budget does not bind
        held_L_.assign(held_L_.size(), 0);
        continue;
      }
      if (!update_holds(mu)) break;
    }
  }

 private:
  int M() const { return v_.M(); }
  int nq() const { return v_.nq(); }
  std::size_t T() const { return v_.T(); }
  double* x(std::size_t t) { return v_.x(t); }
  bool budgeted() const { return v_.budgeted(); }
  double cost(const std::vector<double>& L) const { return v_.cost(L); }

  // The round's problem: the length block (on the budget's manifold, or
  // boxed), a boxed joint block and a residual per target; the joint blocks
  // are eliminated first. Fixed lengths and the held variables stay where
  // they are (subset manifolds: a box needs an interior).
  void build(ceres::Problem& cp, bool binding) {
    manifolds_.clear();
    cp.AddParameterBlock(L_.data(), M());
    if (binding) {
      if (budget_->TangentSize() == 0) {
        cp.SetParameterBlockConstant(L_.data());
      } else {
        cp.SetManifold(L_.data(), budget_.get());
      }
    } else {
      std::vector<int> fixed;
      for (int m = 0; m < M(); ++m) {
        if (p_.length_bounds[m].lower == p_.length_bounds[m].upper || held_L_[m]) {
          fixed.push_back(m);
          continue;
        }
        cp.SetParameterLowerBound(L_.data(), m, p_.length_bounds[m].lower);
        cp.SetParameterUpperBound(L_.data(), m, p_.length_bounds[m].upper);
      }
      hold(cp, L_.data(), M(), fixed);
    }
    ordering_ = std::make_shared<ceres::ParameterBlockOrdering>();
    for (std::size_t t = 0; t < T(); ++t) {
      if (nq() == 0) {
        cp.AddResidualBlock(residuals_[t].get(), nullptr, L_.data());
        continue;
      }
      cp.AddParameterBlock(x(t), nq());
      std::vector<int> fixed;
      for (int j = 0; j < nq(); ++j) {
        if (held_x_[t][j]) {
          fixed.push_back(j);
          continue;
        }
        cp.SetParameterLowerBound(x(t), j, box_[j].lower);
        cp.SetParameterUpperBound(x(t), j, box_[j].upper);
      }
      hold(cp, x(t), nq(), fixed);
      ordering_->AddElementToGroup(x(t), 0);
      cp.AddResidualBlock(residuals_[t].get(), nullptr, L_.data(), x(t));
    }
    ordering_->AddElementToGroup(L_.data(), nq() > 0 ? 1 : 0);
  }

  void hold(ceres::Problem& cp, double* block, int size, const std::vector<int>& fixed) {
    if (fixed.empty()) return;
    if (static_cast<int>(fixed.size()) == size) {
      cp.SetParameterBlockConstant(block);
      return;
    }
    manifolds_.push_back(std::make_unique<ceres::SubsetManifold>(size, fixed));
    cp.SetManifold(block, manifolds_.back().get());
  }

  ceres::Solver::Options solver_options() const {
    ceres::Solver::Options so;
    so.linear_solver_type = linear_solver(o_.linear_solver);
    so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    so.preconditioner_type = ceres::SCHUR_JACOBI;
    so.linear_solver_ordering = ordering_;
    if (nq() == 0) {  // a rigid chain: nothing to eliminate, the lengths alone
      so.linear_solver_type = ceres::DENSE_QR;
      so.linear_solver_ordering = nullptr;
    }
    so.max_num_iterations = o_.max_iterations;
    so.function_tolerance = o_.function_tolerance;
    so.gradient_tolerance = o_.gradient_tolerance;
    so.parameter_tolerance = o_.parameter_tolerance;
    so.num_threads = o_.threads;
    so.logging_type = ceres::SILENT;
    return so;
  }

  // One round's Levenberg-Marquardt; false if Ceres failed.
  bool minimize(bool binding, JointSolution& out) {
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem cp(po);
    build(cp, binding);
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options(), &cp, &summary);
    out.iterations += static_cast<int>(summary.iterations.size());
    if (summary.termination_type == ceres::FAILURE) {
      out.status = JointStatus::kFailed;
      return false;
    }
    out.status = summary.termination_type == ceres::CONVERGENCE ? JointStatus::kSolved : JointStatus::kIterationLimit;
    return true;
  }

  // The objective's gradient in L and in every x_t at the current point.
  void gradients() {
    g_L_ = Eigen::VectorXd::Zero(M());
    g_x_.resize(T());
    Eigen::Matrix<double, 6, 1> r;
    Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor> JL(6, M()), Jx(6, nq());
    for (std::size_t t = 0; t < T(); ++t) {
      const double* params[] = {L_.data(), x(t)};
      double* jacobians[] = {JL.data(), Jx.data()};
      residuals_[t]->Evaluate(params, r.data(), jacobians);
      g_L_ += JL.transpose() * r;
      g_x_[t] = Jx.transpose() * r;
    }
  }

  // The budget's multiplier mu from the stationarity g + mu c = 0 of the
  // lengths that are free, unheld and off their bounds (least squares); 0 if
  // there are none.
  double multiplier() const {
    double cg = 0, cc = 0;
    for (int m = 0; m < M(); ++m) {
      const model::Interval& b = p_.length_bounds[m];
      if (held_L_[m] || on_a_bound(L_[m], b)) continue;
      cg += c_[m] * g_L_[m], cc += c_[m] * c_[m];
    }
    return cc > 0 ? -cg / cc : 0.0;
  }

  // The active sets: a variable at or near a bound (within kNear of its
  // range: a projected step stalls short of it) is held on it if the
  // Lagrangian's gradient (the objective's, plus mu c for the lengths) pushes
  // it outwards, released if it pulls it inwards. True if either set changed.
  bool update_holds(double mu) {
    constexpr double kNear = 1e-6;
    bool changed = false;
    const auto update = [&changed](char& held, double& v, const model::Interval& b, double pull) {
      const double near = kNear * (b.upper - b.lower);
      const bool lower = v <= b.lower + near && pull >= 0, upper = v >= b.upper - near && pull <= 0;
      const char next = lower || upper;
      if (next) v = lower ? b.lower : b.upper;
      changed |= next != held;
      held = next;
    };
    for (int m = 0; m < M(); ++m) {
      if (p_.length_bounds[m].lower < p_.length_bounds[m].upper) {
        update(held_L_[m], L_[m], p_.length_bounds[m], g_L_[m] + mu * c_[m]);
      }
    }
    for (std::size_t t = 0; t < T(); ++t) {
      for (int j = 0; j < nq(); ++j) update(held_x_[t][j], x(t)[j], box_[j], g_x_[t][j]);
    }
    return changed;
  }

  Variables& v_;
  const JointProblem& p_;
  const JointStart& start_;
  const CeresSparseOptions& o_;
  const model::Chain& chain_;
  const std::vector<double>& c_;
  std::vector<double>& L_;
  const std::vector<model::Interval>& box_;
  const std::vector<std::unique_ptr<TargetResidual>>& residuals_;
  std::unique_ptr<BudgetManifold> budget_;
  std::vector<std::unique_ptr<ceres::Manifold>> manifolds_;  // this round's subset manifolds
  std::vector<char> held_L_;                                 // the active sets
  std::vector<std::vector<char>> held_x_;
  Eigen::VectorXd g_L_;  // the objective's gradient
  std::vector<Eigen::VectorXd> g_x_;
  std::shared_ptr<ceres::ParameterBlockOrdering> ordering_;
};

}  // namespace

JointSolution solve_joint_sparse_ceres(const JointProblem& problem, const JointStart& start,
                                       const CeresSparseOptions& o) {
  sparse::check_sizes(problem, start);
  Variables v(problem, start);
  JointSolution out;
  CeresRounds(v, o).run(out);
  v.solution(out);
  return out;
}

}  // namespace rdopt::solver::testing_reference
