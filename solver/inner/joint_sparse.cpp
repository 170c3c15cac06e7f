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
    if (chain.num_joints() > 0) mutable_parameter_block_sizes()->push_back(chain.num_joints());  // none: a rigid chain
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int M = chain_.num_modules(), nq = chain_.num_joints();
    const double* L = parameters[0];
    const double* x = nq > 0 ? parameters[1] : nullptr;
    const JointParametrisation p{chain_};
    for (int j = 0; j < nq; ++j) q_[j] = p.q(j, L, x);
    const std::span<const double> lengths(L, static_cast<std::size_t>(M));
    const bool derivatives = jacobians != nullptr && (jacobians[0] != nullptr || (nq > 0 && jacobians[1] != nullptr));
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
    if (nq > 0 && jacobians[1] != nullptr) {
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
      : bounds_(bounds), c_(costs), budget_(budget) {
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
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobian, TangentSize(),
                                                                                          AmbientSize()) =
        basis_.transpose();
    return true;
  }

  /// y's free lengths moved along c onto the budget within their bounds: the
  /// exact root of the piecewise-linear sum c clamp(y - lambda c) = budget (all
  /// at a bound if the budget lies outside the bounds' range).
  void project(double* y) const {
    double target = budget_;
    for (int m = 0; m < AmbientSize(); ++m) {
      if (std::find(free_.begin(), free_.end(), m) == free_.end()) target -= c_[m] * y[m];
    }
    const auto spent = [&](double lambda) {
      double sum = 0;
      for (int m : free_) sum += c_[m] * std::clamp(y[m] - lambda * c_[m], bounds_[m].lower, bounds_[m].upper);
      return sum;
    };
    std::vector<double> breaks;
    for (int m : free_) {
      if (c_[m] == 0) continue;
      breaks.push_back((y[m] - bounds_[m].upper) / c_[m]);
      breaks.push_back((y[m] - bounds_[m].lower) / c_[m]);
    }
    double lambda = 0;
    if (!breaks.empty()) {
      std::sort(breaks.begin(), breaks.end());  // spent() falls from its top (first) to its bottom (last)
      if (target >= spent(breaks.front())) {
        lambda = breaks.front();
      } else if (target <= spent(breaks.back())) {
        lambda = breaks.back();
      } else {
        std::size_t k = 1;
        while (spent(breaks[k]) > target) ++k;  // target within [spent(breaks[k]), spent(breaks[k - 1]))
        const double a = breaks[k - 1], b = breaks[k], sa = spent(a), sb = spent(b);
        lambda = sa == sb ? a : a + (sa - target) / (sa - sb) * (b - a);
      }
    }
    for (int m : free_) y[m] = std::clamp(y[m] - lambda * c_[m], bounds_[m].lower, bounds_[m].upper);
  }

 private:
  const std::vector<model::Interval>& bounds_;
  const std::vector<double>& c_;
  double budget_;
  std::vector<int> free_;
  Eigen::MatrixXd basis_;
};

ceres::LinearSolverType linear_solver(SchurSolver s) {
  switch (s) {
    case SchurSolver::kDense: return ceres::DENSE_SCHUR;
    case SchurSolver::kIterative: return ceres::ITERATIVE_SCHUR;
    case SchurSolver::kSparse: break;
  }
  return ceres::SPARSE_SCHUR;
}

// One solve: the variables, a Ceres problem over them per round, and the
// rounds on the budget. A budget that binds is a manifold of the lengths
// (BudgetManifold), one that does not is dropped (the lengths keep their
// boxes); a round ends by checking which was right: a binding budget whose
// multiplier comes out negative (the objective wants a shorter design) is
// dropped, a dropped one that the lengths exceed binds.
class SparseJointSolve {
 public:
  SparseJointSolve(const JointProblem& problem, const JointStart& start, const SparseJointOptions& o)
      : p_(problem), start_(start), o_(o), chain_(*problem.chain), param_{chain_},
        c_(problem.length_costs.empty() ? std::vector<double>(chain_.num_modules(), 1.0) : problem.length_costs) {}

  JointSolution run() {
    start_variables();
    for (std::size_t t = 0; t < p_.targets.size(); ++t) {
      residuals_.push_back(std::make_unique<TargetResidual>(chain_, p_.targets[t], weight(t)));
    }
    held_L_.assign(static_cast<std::size_t>(M()), 0);
    held_x_.assign(T(), std::vector<char>(static_cast<std::size_t>(nq()), 0));
    JointSolution out;
    if (o_.algorithm == SparseAlgorithm::kProjectedLm) {
      projected_lm(out);
      solution(out);
      return out;
    }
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
    solution(out);
    return out;
  }

 private:
  int M() const { return chain_.num_modules(); }
  int nq() const { return chain_.num_joints(); }
  std::size_t T() const { return p_.targets.size(); }
  double* x(std::size_t t) { return xs_.data() + t * static_cast<std::size_t>(nq()); }
  const double* x(std::size_t t) const { return xs_.data() + t * static_cast<std::size_t>(nq()); }
  double weight(std::size_t t) const { return start_.weights.empty() ? 1.0 : start_.weights[t]; }
  bool budgeted() const { return std::isfinite(start_.length_budget); }
  double cost(const std::vector<double>& L) const {
    double sum = 0;
    for (int m = 0; m < M(); ++m) sum += c_[m] * L[m];
    return sum;
  }

  // Residuals and Jacobians of every target at (L, xs), in target order:
  // r_t (6), dr_t/dL (6 x M) and dr_t/dx_t (6 x nq), row-major; f = 1/2 sum |r_t|^2.
  struct Evaluation {
    std::vector<double> r, JL, Jx;
    double f = 0;
  };
  bool evaluate(const std::vector<double>& L, const std::vector<double>& xs, Evaluation& e) const {
    const std::size_t m = static_cast<std::size_t>(M()), n = static_cast<std::size_t>(nq());
    e.r.resize(6 * T());
    e.JL.resize(6 * m * T());
    e.Jx.resize(6 * n * T());
    e.f = 0;
    for (std::size_t t = 0; t < T(); ++t) {
      const double* params[] = {L.data(), xs.data() + t * n};
      double* jacobians[] = {e.JL.data() + 6 * m * t, e.Jx.data() + 6 * n * t};
      if (!residuals_[t]->Evaluate(params, e.r.data() + 6 * t, jacobians)) return false;
      e.f += 0.5 * Eigen::Map<const model::Vector6d>(e.r.data() + 6 * t).squaredNorm();
    }
    return std::isfinite(e.f);
  }

  // rdopt's projected Levenberg-Marquardt. Each iteration: the gradient; the
  // active sets, as in Bertsekas's projected Newton method (a variable within
  // `near` of a bound - the size of the projected gradient, so the sets
  // settle as it vanishes - that the gradient pushes outwards is put on the
  // bound and left out of the step; the budget binds while the lengths sit on
  // it and its multiplier is not negative); the damped Gauss-Newton system
  // over the free variables with every target's joint block eliminated onto
  // the lengths (a Schur complement of M x M, with the budget as an equality
  // where it binds); the step projected onto the boxes and the budget, taken
  // if the decrease is at least 1e-3 of the model's (Nielsen's damping).
  void projected_lm(JointSolution& out) {
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    using ConstMap = Eigen::Map<const RowMajor>;
    const int m_count = M(), n = nq();
    const std::size_t Ms = static_cast<std::size_t>(m_count), ns = static_cast<std::size_t>(n);
    const double eps = start_.length_budget;
    Evaluation cur, trial;
    if (!evaluate(L_, xs_, cur)) {
      out.status = JointStatus::kFailed;
      return;
    }
    Eigen::VectorXd gL(m_count), bL(m_count), dL(m_count), diagL(m_count);
    std::vector<double> gx(ns * T()), dx(ns * T()), Lt(Ms), xt(ns * T());
    std::vector<char> fixL(Ms), fixX(ns * T());
    std::vector<Eigen::LLT<Eigen::MatrixXd>> blocks(T(), Eigen::LLT<Eigen::MatrixXd>(n));
    std::vector<Eigen::MatrixXd> coupling(T());  // B_t = dr/dL^T dr/dx_t with the held columns zeroed
    Eigen::MatrixXd S(m_count, m_count), A(n, n);
    double lambda = 1e-4, nu = 2;  // Ceres's first trust region, radius 1e4
    constexpr double kNear = 1e-6;  // of a variable's range: on its bound (further, the step's projection moves it)
    out.status = JointStatus::kIterationLimit;
    const auto range = [](const model::Interval& b) { return b.upper - b.lower; };
    const auto at = [&](double v, const model::Interval& b, double pull, double near) {
      return (v <= b.lower + near && pull >= 0) ? -1 : (v >= b.upper - near && pull <= 0) ? 1 : 0;
    };
    for (int it = 0; it < o_.max_iterations; ++it) {
      ++out.iterations;
      gL.setZero();
      for (std::size_t t = 0; t < T(); ++t) {
        const Eigen::Map<const model::Vector6d> r(cur.r.data() + 6 * t);
        gL.noalias() += ConstMap(cur.JL.data() + 6 * Ms * t, 6, m_count).transpose() * r;
        Eigen::Map<Eigen::VectorXd>(gx.data() + ns * t, n).noalias() =
            ConstMap(cur.Jx.data() + 6 * ns * t, 6, n).transpose() * r;
      }
      const bool on_budget = budgeted() && cost(L_) >= eps - o_.budget_tolerance;
      double mu = 0;  // the budget's multiplier, from g + mu c = 0 over the lengths off their bounds
      if (on_budget) {
        double cg = 0, cc = 0;
        for (int m = 0; m < m_count; ++m) {
          const model::Interval& b = p_.length_bounds[m];
          if (at_lower(L_[m], b) || at_upper(L_[m], b)) continue;
          cg += c_[m] * gL[m], cc += c_[m] * c_[m];
        }
        mu = cc > 0 ? std::max(0.0, -cg / cc) : 0.0;
      }
      // The projected gradient's size: done once it vanishes; it also sets
      // how near a bound counts as on it.
      double w = 0;
      for (int m = 0; m < m_count; ++m) {
        const model::Interval& b = p_.length_bounds[m];
        if (b.lower < b.upper) w = std::max(w, std::abs(L_[m] - std::clamp(L_[m] - gL[m] - mu * c_[m], b.lower, b.upper)));
      }
      for (std::size_t t = 0; t < T(); ++t) {
        for (int j = 0; j < n; ++j) {
          const double v = x(t)[j];
          w = std::max(w, std::abs(v - std::clamp(v - gx[ns * t + j], box_[j].lower, box_[j].upper)));
        }
      }
      if (w <= o_.gradient_tolerance) {
        out.status = JointStatus::kSolved;
        break;
      }
      // The active sets; a variable near its bound is put on it (and the
      // point evaluated anew) before the step.
      bool snapped = false;
      for (int m = 0; m < m_count; ++m) {
        const model::Interval& b = p_.length_bounds[m];
        const int side = b.lower < b.upper ? at(L_[m], b, gL[m] + mu * c_[m], std::min(kNear * range(b), w)) : 2;
        fixL[m] = side != 0;
        if (side == -1 || side == 1) {
          const double bound = side < 0 ? b.lower : b.upper;
          snapped |= L_[m] != bound;
          L_[m] = bound;
        }
      }
      for (std::size_t t = 0; t < T(); ++t) {
        for (int j = 0; j < n; ++j) {
          const model::Interval& b = box_[j];
          const int side = at(x(t)[j], b, gx[ns * t + j], std::min(kNear * range(b), w));
          fixX[ns * t + j] = side != 0;
          if (side != 0) {
            const double bound = side < 0 ? b.lower : b.upper;
            snapped |= x(t)[j] != bound;
            x(t)[j] = bound;
          }
        }
      }
      if (snapped) {
        if (budgeted() && cost(L_) > eps) BudgetManifold(p_.length_bounds, c_, eps, fixL).project(L_.data());
        if (!evaluate(L_, xs_, cur)) {
          out.status = JointStatus::kFailed;
          return;
        }
        continue;  // the gradient anew at the snapped point (counted as an iteration)
      }
      // The damped system, every joint block eliminated onto the lengths.
      S.setZero();
      bL = -gL;
      diagL.setZero();
      bool factored = true;
      for (std::size_t t = 0; t < T() && factored; ++t) {
        const ConstMap JL(cur.JL.data() + 6 * Ms * t, 6, m_count);
        S.noalias() += JL.transpose() * JL;
        if (n == 0) continue;
        const ConstMap Jx(cur.Jx.data() + 6 * ns * t, 6, n);
        A.noalias() = Jx.transpose() * Jx;
        Eigen::MatrixXd& B = coupling[t];
        B.noalias() = JL.transpose() * Jx;
        Eigen::Map<Eigen::VectorXd> g(gx.data() + ns * t, n);
        for (int j = 0; j < n; ++j) {
          if (fixX[ns * t + j]) {
            A.row(j).setZero();
            A.col(j).setZero();
            A(j, j) = 1;
            B.col(j).setZero();
            g[j] = 0;
          } else {
            A(j, j) += lambda * std::clamp(A(j, j), 1e-6, 1e32);
          }
        }
        blocks[t].compute(A);
        if (blocks[t].info() != Eigen::Success) {
          factored = false;
          break;
        }
        const Eigen::MatrixXd K = blocks[t].solve(B.transpose());  // A^-1 B^T
        S.noalias() -= B * K;
        bL.noalias() += K.transpose() * g;
      }
      for (std::size_t t = 0; t < T() && factored; ++t) {
        const ConstMap JL(cur.JL.data() + 6 * Ms * t, 6, m_count);
        diagL += JL.colwise().squaredNorm().transpose();
      }
      std::vector<int> free;
      for (int m = 0; m < m_count; ++m) {
        if (!fixL[m]) free.push_back(m);
      }
      dL.setZero();
      if (factored && !free.empty()) {
        const int F = static_cast<int>(free.size());
        Eigen::MatrixXd Sf(F, F);
        Eigen::VectorXd bf(F), cf(F);
        for (int i = 0; i < F; ++i) {
          for (int k = 0; k < F; ++k) Sf(i, k) = S(free[i], free[k]);
          Sf(i, i) += lambda * std::clamp(diagL[free[i]], 1e-6, 1e32);
          bf[i] = bL[free[i]];
          cf[i] = c_[free[i]];
        }
        Eigen::VectorXd d;
        bool solved = false;
        if (on_budget) {  // the budget as an equality; released if its multiplier is negative
          Eigen::MatrixXd K = Eigen::MatrixXd::Zero(F + 1, F + 1);
          K.topLeftCorner(F, F) = Sf;
          K.topRightCorner(F, 1) = cf;
          K.bottomLeftCorner(1, F) = cf.transpose();
          Eigen::VectorXd rhs(F + 1);
          rhs << bf, eps - cost(L_);
          const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
          if (sol.allFinite() && sol[F] >= 0) {
            d = sol.head(F);
            solved = true;
          }
        }
        if (!solved) {
          const Eigen::LLT<Eigen::MatrixXd> llt(Sf);
          factored = llt.info() == Eigen::Success;
          if (factored) d = llt.solve(bf);
        }
        if (factored) {
          for (int i = 0; i < F; ++i) dL[free[i]] = d[i];
        }
      }
      if (!factored || !dL.allFinite()) {
        lambda *= nu, nu *= 2;
        if (lambda > 1e32) break;
        continue;
      }
      // The step, projected; the model's decrease along the projected step.
      for (int m = 0; m < m_count; ++m) {
        const model::Interval& b = p_.length_bounds[m];
        Lt[m] = std::clamp(L_[m] + dL[m], b.lower, b.upper);
      }
      if (budgeted() && cost(Lt) > eps) BudgetManifold(p_.length_bounds, c_, eps, fixL).project(Lt.data());
      for (int m = 0; m < m_count; ++m) dL[m] = Lt[m] - L_[m];
      double predicted = -gL.dot(dL), step2 = dL.squaredNorm(), norm2 = 0;
      for (double v : L_) norm2 += v * v;
      for (std::size_t t = 0; t < T(); ++t) {
        Eigen::Map<Eigen::VectorXd> d(dx.data() + ns * t, n);
        if (n > 0) {
          Eigen::VectorXd g = Eigen::Map<const Eigen::VectorXd>(gx.data() + ns * t, n);
          d = -blocks[t].solve(g + coupling[t].transpose() * dL);
        }
        for (int j = 0; j < n; ++j) {
          const std::size_t i = ns * t + j;
          const double v = x(t)[j];
          xt[i] = fixX[i] ? v : std::clamp(v + d[j], box_[j].lower, box_[j].upper);
          d[j] = xt[i] - v;
          step2 += d[j] * d[j];
          norm2 += v * v;
        }
        // gx is the full gradient here except at held joints, whose step is 0.
        predicted -= Eigen::Map<const Eigen::VectorXd>(gx.data() + ns * t, n).dot(d);
        const model::Vector6d Jd = ConstMap(cur.JL.data() + 6 * Ms * t, 6, m_count) * dL +
                                   ConstMap(cur.Jx.data() + 6 * ns * t, 6, n) * d;
        predicted -= 0.5 * Jd.squaredNorm();
      }
      const bool evaluated = evaluate(Lt, xt, trial);
      const double decrease = cur.f - trial.f;
      if (evaluated && predicted > 0 && decrease > 1e-3 * predicted) {
        const double rho = decrease / predicted;
        lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
        nu = 2;
        const double before = cur.f;
        std::swap(cur, trial);
        L_ = Lt;
        xs_ = xt;
        if (decrease <= o_.decrease_tolerance * before ||
            std::sqrt(step2) <= o_.parameter_tolerance * (std::sqrt(norm2) + o_.parameter_tolerance)) {
          out.status = JointStatus::kSolved;
          break;
        }
      } else {
        lambda *= nu, nu *= 2;
        if (lambda > 1e32) {
          out.status = JointStatus::kSolved;  // no step decreases f: a minimum to rounding
          break;
        }
      }
    }
  }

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
    xs_.assign(p_.targets.size() * static_cast<std::size_t>(nq()), 0.0);
    for (std::size_t t = 0; t < T(); ++t) {
      for (int j = 0; j < nq(); ++j) {
        const double v = param_.proportional(j) ? start_.q[t][j] / L_[chain_.joint_module(j)] : start_.q[t][j];
        x(t)[j] = std::clamp(v, box_[j].lower, box_[j].upper);
      }
    }
  }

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

  static bool at_lower(double v, const model::Interval& b) { return v <= b.lower + 1e-9 * (1.0 + b.upper - b.lower); }
  static bool at_upper(double v, const model::Interval& b) { return v >= b.upper - 1e-9 * (1.0 + b.upper - b.lower); }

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
      if (held_L_[m] || at_lower(L_[m], b) || at_upper(L_[m], b)) continue;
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

  // The lengths onto the budget, q from x within the limits at those lengths,
  // and the objective there.
  void solution(JointSolution& out) {
    scale_onto_budget(p_.length_bounds, c_, start_.length_budget, L_);
    out.lengths = L_;
    out.objective = 0;
    model::KinematicsData kd(chain_);
    for (std::size_t t = 0; t < T(); ++t) {
      Eigen::VectorXd q(nq());
      for (int j = 0; j < nq(); ++j) {
        const model::Interval lim = joint_limits_at(chain_, p_.length_bounds, j, L_[chain_.joint_module(j)]);
        q[j] = std::clamp(param_.q(j, L_.data(), x(t)), lim.lower, lim.upper);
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
  // Every target's x_t, in target order in one buffer: Ceres orders the
  // eliminated blocks by address, so this keeps its order (and the result's
  // last bits) independent of where the allocator puts them.
  std::vector<double> xs_;
  std::vector<model::Interval> box_;
  std::vector<std::unique_ptr<TargetResidual>> residuals_;
  std::unique_ptr<BudgetManifold> budget_;
  std::vector<std::unique_ptr<ceres::Manifold>> manifolds_;  // this round's subset manifolds
  std::vector<char> held_L_;                                 // the active sets
  std::vector<std::vector<char>> held_x_;
  Eigen::VectorXd g_L_;                                      // the objective's gradient
  std::vector<Eigen::VectorXd> g_x_;
  std::shared_ptr<ceres::ParameterBlockOrdering> ordering_;
};

}  // namespace

void SparseJointOptions::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("SparseJointOptions: " + what);
  };
  require(max_iterations >= 1, "max_iterations must be at least 1");
  require(decrease_tolerance >= 0 && function_tolerance >= 0 && gradient_tolerance >= 0 && parameter_tolerance >= 0,
          "the tolerances must not be negative");
  require(active_set_rounds >= 1, "active_set_rounds must be at least 1");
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
  SparseJointSolve solve(problem, start, o);
  return solve.run();
}

}  // namespace rdopt::solver
