// rdopt's projected Levenberg-Marquardt for the sparse joint least squares
// (joint_sparse.hpp). Each iteration: the gradient; the active sets, as in
// Bertsekas's projected Newton method (a variable on a bound - within 1e-6 of
// its range, or of the projected gradient's size if that is smaller - that
// the gradient pushes outwards leaves the step; the budget binds while the
// lengths sit on it and its multiplier is not negative); the damped
// Gauss-Newton system over the free variables with every target's joint
// block eliminated onto the lengths (a Schur complement of M x M, with the
// budget as an equality where it binds); the step projected onto the boxes
// and the budget, taken if the decrease is at least 1e-3 of the model's
// (Nielsen's damping update).
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "rdopt/solver/inner/sparse_variables.hpp"

namespace rdopt::solver::sparse {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstMap = Eigen::Map<const RowMajor>;

// Residuals and Jacobians of every target at (L, xs), in target order:
// r_t (6), dr_t/dL (6 x M) and dr_t/dx_t (6 x nq), row-major; f = 1/2 sum |r_t|^2.
struct Evaluation {
  std::vector<double> r, JL, Jx;
  double f = 0;
};

class ProjectedLm {
 public:
  ProjectedLm(Variables& v, const SparseJointOptions& o)
      : v_(v),
        o_(o),
        M_(v.M()),
        n_(v.nq()),
        Ms_(static_cast<std::size_t>(M_)),
        ns_(static_cast<std::size_t>(n_)),
        eps_(v.start.length_budget),
        gL_(M_),
        bL_(M_),
        dL_(M_),
        diagL_(M_),
        S_(M_, M_),
        A_(n_, n_),
        gx_(ns_ * v.T()),
        dx_(ns_ * v.T()),
        Lt_(Ms_),
        xt_(ns_ * v.T()),
        fixL_(Ms_),
        fixX_(ns_ * v.T()),
        blocks_(v.T()),
        coupling_(v.T()) {}

  void run(JointSolution& out) {
    out.status = JointStatus::kIterationLimit;
    if (!evaluate(v_.L, v_.xs, cur_)) {
      out.status = JointStatus::kFailed;
      return;
    }
    for (int it = 0; it < o_.max_iterations; ++it) {
      if (past_deadline()) {
        out.status = JointStatus::kTimeLimit;
        return;
      }
      ++out.iterations;
      gradient();
      const double w = projected_gradient();
      if (gradient_converged(w)) {
        out.status = JointStatus::kSolved;
        return;
      }
      if (active_sets(w)) {  // variables were put on their bounds: the gradient anew there
        if (!restart_on_bounds()) {
          out.status = JointStatus::kFailed;
          return;
        }
        continue;
      }
      if (!eliminate() || !solve_lengths()) {
        if (!reject()) break;
        continue;
      }
      const Step step = trial();
      if (!successful(step)) {
        if (!reject()) break;
        continue;
      }
      accept(step);
      if (step_converged(step)) {
        out.status = JointStatus::kSolved;
        return;
      }
    }
    if (lambda_ > kLargest) out.status = JointStatus::kSolved;  // no step decreases f: a minimum to rounding
  }

 private:
  // A trial step from the current point: its length and the current point's
  // size (for the parameter test), the model's predicted decrease and f's.
  struct Step {
    double length = 0, size = 0;
    double predicted = 0;
    bool evaluated = false;
    double before = 0, decrease = 0;
  };

  bool past_deadline() const { return o_.deadline && Clock::now() > *o_.deadline; }

  // Converged: the projected gradient's largest entry within the tolerance.
  bool gradient_converged(double w) const { return w <= o_.gradient_tolerance; }

  // After the active sets put variables on their bounds: back onto the budget
  // if the lengths left it, and f there; false if it cannot be evaluated.
  bool restart_on_bounds() {
    if (v_.budgeted() && v_.cost(v_.L) > eps_) project_onto_budget(v_.p.length_bounds, v_.c, eps_, fixL_, v_.L.data());
    return evaluate(v_.L, v_.xs, cur_);
  }

  Step trial() {
    Step s;
    s.predicted = trial_step(s.length, s.size);
    s.evaluated = evaluate(Lt_, xt_, trial_);
    s.before = cur_.f;
    s.decrease = cur_.f - trial_.f;
    return s;
  }

  // A step is taken if f decreases by more than 1e-3 of the model's prediction.
  static bool successful(const Step& s) { return s.evaluated && s.predicted > 0 && s.decrease > 1e-3 * s.predicted; }

  // The trial point becomes the current one; Nielsen's damping update.
  void accept(const Step& s) {
    const double rho = s.decrease / s.predicted;
    lambda_ *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
    nu_ = 2;
    std::swap(cur_, trial_);
    v_.L = Lt_;
    v_.xs = xt_;
  }

  // Converged: a step that gains at most decrease_tolerance of f, or moves
  // at most parameter_tolerance relative to the point.
  bool step_converged(const Step& s) const {
    return s.decrease <= o_.decrease_tolerance * s.before ||
           s.length <= o_.parameter_tolerance * (s.size + o_.parameter_tolerance);
  }

  static constexpr double kNear = 1e-6;  // of a variable's range: on its bound
  static constexpr double kLargest = 1e32;

  static double damping(double diagonal) { return std::clamp(diagonal, 1e-6, 1e32); }

  // A failed step: more damping; false once there is no point in more.
  bool reject() {
    lambda_ *= nu_, nu_ *= 2;
    return lambda_ <= kLargest;
  }

  bool evaluate(const std::vector<double>& L, const std::vector<double>& xs, Evaluation& e) const {
    e.r.resize(6 * v_.T());
    e.JL.resize(6 * Ms_ * v_.T());
    e.Jx.resize(6 * ns_ * v_.T());
    e.f = 0;
    for (std::size_t t = 0; t < v_.T(); ++t) {
      const double* params[] = {L.data(), xs.data() + t * ns_};
      double* jacobians[] = {e.JL.data() + 6 * Ms_ * t, e.Jx.data() + 6 * ns_ * t};
      if (!v_.residuals[t]->Evaluate(params, e.r.data() + 6 * t, jacobians)) return false;
      e.f += 0.5 * Eigen::Map<const model::Vector6d>(e.r.data() + 6 * t).squaredNorm();
    }
    return std::isfinite(e.f);
  }
  ConstMap JL(const Evaluation& e, std::size_t t) const { return ConstMap(e.JL.data() + 6 * Ms_ * t, 6, M_); }
  ConstMap Jx(const Evaluation& e, std::size_t t) const { return ConstMap(e.Jx.data() + 6 * ns_ * t, 6, n_); }

  // The gradient at the current point, and the budget's multiplier from
  // g + mu c = 0 over the lengths off their bounds (0 off the budget).
  void gradient() {
    gL_.setZero();
    for (std::size_t t = 0; t < v_.T(); ++t) {
      const Eigen::Map<const model::Vector6d> r(cur_.r.data() + 6 * t);
      gL_.noalias() += JL(cur_, t).transpose() * r;
      Eigen::Map<Eigen::VectorXd>(gx_.data() + ns_ * t, n_).noalias() = Jx(cur_, t).transpose() * r;
    }
    on_budget_ = v_.budgeted() && v_.cost(v_.L) >= eps_ - o_.budget_tolerance;
    mu_ = 0;
    if (!on_budget_) return;
    double cg = 0, cc = 0;
    for (int m = 0; m < M_; ++m) {
      if (on_a_bound(v_.L[m], v_.p.length_bounds[m])) continue;
      cg += v_.c[m] * gL_[m], cc += v_.c[m] * v_.c[m];
    }
    mu_ = cc > 0 ? std::max(0.0, -cg / cc) : 0.0;
  }

  // The largest |v - clamp(v - g)| over the free variables (g + mu c for the
  // lengths): zero at a stationary point.
  double projected_gradient() const {
    double w = 0;
    for (int m = 0; m < M_; ++m) {
      const model::Interval& b = v_.p.length_bounds[m];
      const double L = v_.L[m];
      if (b.lower < b.upper) w = std::max(w, std::abs(L - std::clamp(L - gL_[m] - mu_ * v_.c[m], b.lower, b.upper)));
    }
    for (std::size_t t = 0; t < v_.T(); ++t) {
      for (int j = 0; j < n_; ++j) {
        const double x = v_.x(t)[j];
        w = std::max(w, std::abs(x - std::clamp(x - gx_[ns_ * t + j], v_.box[j].lower, v_.box[j].upper)));
      }
    }
    return w;
  }

  // Which variables leave the step: those on a bound (within `near` of it,
  // then put on it) that the gradient pushes outwards, and the fixed
  // lengths. True if a variable was moved onto its bound.
  bool active_sets(double w) {
    bool moved = false;
    const auto hold = [&moved, w](double& value, const model::Interval& b, double pull) -> char {
      const double near = std::min(kNear * (b.upper - b.lower), w);
      const bool lower = value <= b.lower + near && pull >= 0, upper = value >= b.upper - near && pull <= 0;
      if (!lower && !upper) return 0;
      const double bound = lower ? b.lower : b.upper;
      moved |= value != bound;
      value = bound;
      return 1;
    };
    for (int m = 0; m < M_; ++m) {
      const model::Interval& b = v_.p.length_bounds[m];
      fixL_[m] = b.lower < b.upper ? hold(v_.L[m], b, gL_[m] + mu_ * v_.c[m]) : 1;
    }
    for (std::size_t t = 0; t < v_.T(); ++t) {
      for (int j = 0; j < n_; ++j) fixX_[ns_ * t + j] = hold(v_.x(t)[j], v_.box[j], gx_[ns_ * t + j]);
    }
    return moved;
  }

  // S = sum_t (JL^T JL - B_t A_t^-1 B_t^T) and b = -g_L + sum_t B_t A_t^-1 g_t
  // with A_t = Jx^T Jx + lambda D (the held joints' rows and columns taken
  // out), B_t = JL^T Jx. False if a block is not positive definite.
  bool eliminate() {
    S_.setZero();
    bL_ = -gL_;
    diagL_.setZero();
    for (std::size_t t = 0; t < v_.T(); ++t) {
      S_.noalias() += JL(cur_, t).transpose() * JL(cur_, t);
      diagL_ += JL(cur_, t).colwise().squaredNorm().transpose();
      if (n_ == 0) continue;
      A_.noalias() = Jx(cur_, t).transpose() * Jx(cur_, t);
      Eigen::MatrixXd& B = coupling_[t];
      B.noalias() = JL(cur_, t).transpose() * Jx(cur_, t);
      Eigen::Map<Eigen::VectorXd> g(gx_.data() + ns_ * t, n_);
      for (int j = 0; j < n_; ++j) {
        if (fixX_[ns_ * t + j]) {
          A_.row(j).setZero();
          A_.col(j).setZero();
          A_(j, j) = 1;
          B.col(j).setZero();
          g[j] = 0;  // the held joint's step is 0 (and so is its share of the model)
        } else {
          A_(j, j) += lambda_ * damping(A_(j, j));
        }
      }
      blocks_[t].compute(A_);
      if (blocks_[t].info() != Eigen::Success) return false;
      const Eigen::MatrixXd K = blocks_[t].solve(B.transpose());
      S_.noalias() -= B * K;
      bL_.noalias() += K.transpose() * g;
    }
    return true;
  }

  // The lengths' step from S dL = b over the free lengths, with c . dL = eps -
  // c . L where the budget binds (released if its multiplier comes out
  // negative). False if the system is singular.
  bool solve_lengths() {
    dL_.setZero();
    std::vector<int> free;
    for (int m = 0; m < M_; ++m) {
      if (!fixL_[m]) free.push_back(m);
    }
    const int F = static_cast<int>(free.size());
    if (F == 0) return true;
    Eigen::MatrixXd Sf(F, F);
    Eigen::VectorXd bf(F), cf(F), d;
    for (int i = 0; i < F; ++i) {
      for (int k = 0; k < F; ++k) Sf(i, k) = S_(free[i], free[k]);
      Sf(i, i) += lambda_ * damping(diagL_[free[i]]);
      bf[i] = bL_[free[i]];
      cf[i] = v_.c[free[i]];
    }
    bool solved = false;
    if (on_budget_) {
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(F + 1, F + 1);
      K.topLeftCorner(F, F) = Sf;
      K.topRightCorner(F, 1) = cf;
      K.bottomLeftCorner(1, F) = cf.transpose();
      Eigen::VectorXd rhs(F + 1);
      rhs << bf, eps_ - v_.cost(v_.L);
      const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
      if (sol.allFinite() && sol[F] >= 0) d = sol.head(F), solved = true;
    }
    if (!solved) {
      const Eigen::LLT<Eigen::MatrixXd> llt(Sf);
      if (llt.info() != Eigen::Success) return false;
      d = llt.solve(bf);
    }
    for (int i = 0; i < F; ++i) dL_[free[i]] = d[i];
    return dL_.allFinite();
  }

  // The trial point: the step back-substituted for the joints and projected
  // onto the boxes and the budget. Returns the model's decrease along the
  // projected step; `step` and `size` are its norm and the point's.
  double trial_step(double& step, double& size) {
    for (int m = 0; m < M_; ++m) {
      Lt_[m] = std::clamp(v_.L[m] + dL_[m], v_.p.length_bounds[m].lower, v_.p.length_bounds[m].upper);
    }
    if (v_.budgeted() && v_.cost(Lt_) > eps_) project_onto_budget(v_.p.length_bounds, v_.c, eps_, fixL_, Lt_.data());
    for (int m = 0; m < M_; ++m) dL_[m] = Lt_[m] - v_.L[m];
    double predicted = -gL_.dot(dL_), step2 = dL_.squaredNorm(), size2 = 0;
    for (double L : v_.L) size2 += L * L;
    for (std::size_t t = 0; t < v_.T(); ++t) {
      Eigen::Map<Eigen::VectorXd> d(dx_.data() + ns_ * t, n_);
      const Eigen::Map<const Eigen::VectorXd> g(gx_.data() + ns_ * t, n_);
      if (n_ > 0) d = -blocks_[t].solve(g + coupling_[t].transpose() * dL_);
      for (int j = 0; j < n_; ++j) {
        const std::size_t i = ns_ * t + j;
        const double x = v_.x(t)[j];
        xt_[i] = fixX_[i] ? x : std::clamp(x + d[j], v_.box[j].lower, v_.box[j].upper);
        d[j] = xt_[i] - x;
        step2 += d[j] * d[j];
        size2 += x * x;
      }
      predicted -= g.dot(d);
      const model::Vector6d Jd = JL(cur_, t) * dL_ + Jx(cur_, t) * d;
      predicted -= 0.5 * Jd.squaredNorm();
    }
    step = std::sqrt(step2);
    size = std::sqrt(size2);
    return predicted;
  }

  Variables& v_;
  const SparseJointOptions& o_;
  const int M_, n_;
  const std::size_t Ms_, ns_;
  const double eps_;
  Evaluation cur_, trial_;
  double lambda_ = 1e-4, nu_ = 2;  // Ceres's first trust region, radius 1e4
  bool on_budget_ = false;
  double mu_ = 0;
  Eigen::VectorXd gL_, bL_, dL_, diagL_;
  Eigen::MatrixXd S_, A_;
  std::vector<double> gx_, dx_, Lt_, xt_;
  std::vector<char> fixL_, fixX_;
  std::vector<Eigen::LLT<Eigen::MatrixXd>> blocks_;
  std::vector<Eigen::MatrixXd> coupling_;  // B_t, the held joints' columns zeroed
};

}  // namespace

void minimize_projected_lm(Variables& v, const SparseJointOptions& o, JointSolution& out) {
  ProjectedLm(v, o).run(out);
}

}  // namespace rdopt::solver::sparse
