#include "rdopt/solver/inner/joint_tnlp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/joint_constraints.hpp"

namespace rdopt::solver {

using Ipopt::Index;
using Ipopt::Number;

model::Interval joint_box(const model::Chain& chain, const std::vector<model::Interval>& length_bounds, int j) {
  if (!chain.is_proportional(j)) return {chain.q_lower()[j], chain.q_upper()[j]};
  const model::Interval f = chain.proportional_range(j), L = length_bounds[chain.joint_module(j)];
  return {std::min(f.lower * L.lower, f.lower * L.upper), std::max(f.upper * L.lower, f.upper * L.upper)};
}

model::Interval joint_limits_at(const model::Chain& chain, const std::vector<model::Interval>& length_bounds, int j,
                                double length) {
  if (!chain.is_proportional(j)) return joint_box(chain, length_bounds, j);
  const model::Interval f = chain.proportional_range(j);
  return {f.lower * length, f.upper * length};
}

namespace {

constexpr double kInf = 2e19;  // Ipopt's infinity is >= 1e19

// B independent blocks; block b holds x = [L (M); q_1 (nq); ...; q_T (nq)].
class JointTnlp final : public Ipopt::TNLP {
 public:
  JointTnlp(const JointProblem& p, const std::vector<JointStart>& starts, const JointNlpOptions& o)
      : p_(p),
        o_(o),
        chain_(*p.chain),
        M_(chain_.num_modules()),
        nq_(chain_.num_joints()),
        T_(static_cast<int>(p.targets.size())),
        B_(static_cast<int>(starts.size())),
        starts_(starts),
        kd_(chain_),
        lim_(p.limits, B_, p.length_bounds) {
    // A range proportional to L: q <= b L (and a L <= q unless a = 0), constraints on q and L.
    for (int j = 0; j < nq_; ++j) {
      if (!chain_.is_proportional(j)) continue;
      const model::Interval f = chain_.proportional_range(j);
      slides_.push_back({j, chain_.joint_module(j), f.upper, 1.0});
      if (f.lower != 0.0) slides_.push_back({j, chain_.joint_module(j), f.lower, -1.0});
    }
    e_.resize(B_ * T_);
    A_.assign(B_ * T_, model::Matrix6Xd(6, M_));
    Jq_.assign(B_ * T_, model::Matrix6Xd(6, nq_));
    for (const JointStart& s : starts) w_.push_back(s.weights.empty() ? std::vector<double>(T_, 1.0) : s.weights);
    c_ = p.length_costs.empty() ? std::vector<double>(M_, 1.0) : p.length_costs;
    // Until Ipopt reports an iterate, the best known point is the start.
    x_best_.resize(n());
    for (int b = 0; b < B_; ++b) {
      for (int m = 0; m < M_; ++m) x_best_[li(b, m)] = starts[b].lengths[m];
      for (int t = 0; t < T_; ++t) {
        for (int j = 0; j < nq_; ++j) x_best_[qi(b, t, j)] = starts[b].q[t][j];
      }
    }
  }

  int block() const { return M_ + T_ * nq_; }
  int n() const { return B_ * block(); }
  bool least_squares() const { return o_.objective == JointObjective::kLeastSquares; }
  int n_slides() const { return static_cast<int>(slides_.size()); }
  int cons_per_block() const { return (least_squares() ? 1 : 6 * T_) + T_ * n_slides() + T_ * lim_.size(); }
  // Block b's first torque-limit constraint.
  int first_limit(int b) const { return b * cons_per_block() + cons_per_block() - T_ * lim_.size(); }
  int li(int b, int m) const { return b * block() + m; }
  int qi(int b, int t, int j) const { return b * block() + M_ + t * nq_ + j; }
  // sum_m c_m L_m of instance b.
  double length_cost(const Number* x, int b) const {
    double sum = 0.0;
    for (int m = 0; m < M_; ++m) sum += c_[m] * x[li(b, m)];
    return sum;
  }
  int hess_per_block() const { return M_ * (M_ + 1) / 2 + T_ * (nq_ * M_ + nq_ * (nq_ + 1) / 2); }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = this->n();
    m = B_ * cons_per_block();
    nnz_jac_g =
        B_ * ((least_squares() ? M_ : 6 * T_ * (M_ + nq_)) + 2 * T_ * n_slides() + T_ * lim_.size() * (M_ + nq_));
    nnz_h_lag = least_squares() ? B_ * hess_per_block() : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    int k = 0;
    for (int b = 0; b < B_; ++b) {
      for (int m = 0; m < M_; ++m) {
        x_l[li(b, m)] = p_.length_bounds[m].lower;
        x_u[li(b, m)] = p_.length_bounds[m].upper;
      }
      for (int t = 0; t < T_; ++t) {
        for (int j = 0; j < nq_; ++j) {
          const model::Interval box = joint_box(chain_, p_.length_bounds, j);
          x_l[qi(b, t, j)] = box.lower;
          x_u[qi(b, t, j)] = box.upper;
        }
      }
      if (least_squares()) {
        g_l[k] = -kInf;
        g_u[k] = std::isfinite(starts_[b].length_budget) ? starts_[b].length_budget : kInf;
        ++k;
      } else {
        for (int r = 0; r < 6 * T_; ++r, ++k) g_l[k] = g_u[k] = 0.0;
      }
      for (int c = 0; c < T_ * n_slides(); ++c, ++k) {
        g_l[k] = -kInf;
        g_u[k] = 0.0;
      }
      for (int c = 0; c < T_ * lim_.size(); ++c, ++k) {
        g_l[k] = lim_.lower(c % lim_.size());
        g_u[k] = std::isfinite(lim_.upper(c % lim_.size())) ? lim_.upper(c % lim_.size()) : kInf;
      }
    }
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    std::copy(x_best_.begin(), x_best_.end(), x);
    return true;
  }

  // Kinematics of every target at x, cached per x. Ipopt's new_x flag is not
  // enough: it is cleared by whichever evaluation sees the new x first, which
  // may be one that does not need the kinematics (the linear constraints).
  void update(const Number* x) {
    if (have_ && std::equal(x, x + n(), x_cached_.begin())) return;
    x_cached_.assign(x, x + n());
    for (int b = 0; b < B_; ++b) {
      const std::span<const double> L(x + li(b, 0), static_cast<std::size_t>(M_));
      for (int t = 0; t < T_; ++t) {
        const Eigen::Map<const Eigen::VectorXd> q(x + qi(b, t, 0), nq_);
        model::compute_pose_error_derivatives(chain_, L, q, p_.targets[t], kd_);
        e_[b * T_ + t] = kd_.e;
        A_[b * T_ + t] = kd_.de_dL;
        Jq_[b * T_ + t] = kd_.de_dq;
      }
    }
    have_ = true;
  }

  // The pose constraints of every block at its lengths in x, cached per x.
  void update_limits(const Number* x) {
    if (lim_.size() == 0 || (have_limits_ && std::equal(x, x + n(), x_limits_.begin()))) return;
    x_limits_.assign(x, x + n());
    for (int b = 0; b < B_; ++b) lim_.set_lengths(b, std::vector<double>(x + li(b, 0), x + li(b, 0) + M_));
    have_limits_ = true;
  }
  Eigen::VectorXd pose(const Number* x, int b, int t) const {
    return Eigen::Map<const Eigen::VectorXd>(x + qi(b, t, 0), nq_);
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0;
    if (!least_squares()) {
      for (int b = 0; b < B_; ++b) f += length_cost(x, b);
      return true;
    }
    update(x);
    for (int b = 0; b < B_; ++b) {
      for (int t = 0; t < T_; ++t) f += 0.5 * w_[b][t] * e_[b * T_ + t].squaredNorm();
    }
    return std::isfinite(f);
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    std::fill(g, g + n, 0.0);
    if (!least_squares()) {
      for (int b = 0; b < B_; ++b) std::copy(c_.begin(), c_.end(), g + li(b, 0));
      return true;
    }
    update(x);
    for (int b = 0; b < B_; ++b) {
      Eigen::Map<Eigen::VectorXd> gL(g + li(b, 0), M_);
      for (int t = 0; t < T_; ++t) {
        const int k = b * T_ + t;
        gL.noalias() += w_[b][t] * A_[k].transpose() * e_[k];
        Eigen::Map<Eigen::VectorXd>(g + qi(b, t, 0), nq_).noalias() = w_[b][t] * Jq_[k].transpose() * e_[k];
      }
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    int k = 0;
    if (!least_squares()) update(x);
    for (int b = 0; b < B_; ++b) {
      if (least_squares()) {
        g[k++] = length_cost(x, b);
      } else {
        for (int t = 0; t < T_; ++t) {
          for (int r = 0; r < 6; ++r) g[k++] = e_[b * T_ + t][r];
        }
      }
      for (int t = 0; t < T_; ++t) {
        for (const auto& c : slides_) g[k++] = c.sign * (x[qi(b, t, c.j)] - c.fraction * x[li(b, c.m)]);
      }
      update_limits(x);
      for (int t = 0; t < T_ && lim_.size() > 0; ++t) {
        const Eigen::VectorXd rho = lim_.values(b, pose(x, b, t));
        for (int i = 0; i < lim_.size(); ++i) g[k++] = rho[i];
      }
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    int k = 0, row = 0;
    if (values == nullptr) {
      for (int b = 0; b < B_; ++b) {
        if (least_squares()) {
          for (int m = 0; m < M_; ++m, ++k) iRow[k] = row, jCol[k] = li(b, m);
          ++row;
        } else {
          for (int t = 0; t < T_; ++t) {
            for (int r = 0; r < 6; ++r, ++row) {
              for (int m = 0; m < M_; ++m, ++k) iRow[k] = row, jCol[k] = li(b, m);
              for (int j = 0; j < nq_; ++j, ++k) iRow[k] = row, jCol[k] = qi(b, t, j);
            }
          }
        }
        for (int t = 0; t < T_; ++t) {
          for (const auto& c : slides_) {
            iRow[k] = row, jCol[k] = qi(b, t, c.j), ++k;
            iRow[k] = row, jCol[k] = li(b, c.m), ++k;
            ++row;
          }
        }
        for (int t = 0; t < T_; ++t) {
          for (int i = 0; i < lim_.size(); ++i, ++row) {
            for (int m = 0; m < M_; ++m, ++k) iRow[k] = row, jCol[k] = li(b, m);
            for (int j = 0; j < nq_; ++j, ++k) iRow[k] = row, jCol[k] = qi(b, t, j);
          }
        }
      }
      return true;
    }
    if (!least_squares()) update(x);
    for (int b = 0; b < B_; ++b) {
      if (least_squares()) {
        for (int m = 0; m < M_; ++m) values[k++] = c_[m];
      } else {
        for (int t = 0; t < T_; ++t) {
          for (int r = 0; r < 6; ++r) {
            for (int m = 0; m < M_; ++m) values[k++] = A_[b * T_ + t](r, m);
            for (int j = 0; j < nq_; ++j) values[k++] = Jq_[b * T_ + t](r, j);
          }
        }
      }
      for (int t = 0; t < T_; ++t) {
        for (const auto& c : slides_) {
          values[k++] = c.sign;
          values[k++] = -c.sign * c.fraction;
        }
      }
      update_limits(x);
      for (int t = 0; t < T_ && lim_.size() > 0; ++t) {
        const Eigen::MatrixXd D = lim_.jacobian(b, pose(x, b, t));
        for (int i = 0; i < lim_.size(); ++i) {
          for (int c = 0; c < M_ + nq_; ++c) values[k++] = D(i, c);
        }
      }
    }
    return true;
  }

  // Gradient of target t's term 1/2 w ||e_t||^2 over [L; q_t] at (L, q_t).
  void target_gradient(int b, int t, const double* L, const Eigen::VectorXd& q, Eigen::VectorXd& g) {
    model::compute_pose_error_derivatives(chain_, std::span<const double>(L, static_cast<std::size_t>(M_)), q,
                                          p_.targets[t], kd_);
    g.resize(M_ + nq_);
    g.head(M_).noalias() = w_[b][t] * kd_.de_dL.transpose() * kd_.e;
    g.tail(nq_).noalias() = w_[b][t] * kd_.de_dq.transpose() * kd_.e;
  }

  // Full Hessian of block b's least squares by central differences of the
  // analytic gradient, target by target: H = sum_t H_t with H_t over [L; q_t].
  void fd_hessian(int b, const Number* x, Eigen::MatrixXd& HLL, std::vector<Eigen::MatrixXd>& HqL,
                  std::vector<Eigen::MatrixXd>& Hqq) {
    const int d = M_ + nq_;
    HLL.setZero();
    std::vector<double> L(x + li(b, 0), x + li(b, 0) + M_);
    Eigen::MatrixXd Ht(d, d);
    Eigen::VectorXd gp, gm;
    for (int t = 0; t < T_; ++t) {
      Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x + qi(b, t, 0), nq_);
      for (int c = 0; c < d; ++c) {
        double& v = c < M_ ? L[c] : q[c - M_];
        const double x0 = v, h = 1e-6 * std::max(1.0, std::abs(x0));
        v = x0 + h;
        target_gradient(b, t, L.data(), q, gp);
        v = x0 - h;
        target_gradient(b, t, L.data(), q, gm);
        v = x0;
        Ht.col(c) = (gp - gm) / (2 * h);
      }
      Ht = 0.5 * (Ht + Ht.transpose()).eval();
      HLL += Ht.topLeftCorner(M_, M_);
      HqL[t] = Ht.bottomLeftCorner(nq_, M_);
      Hqq[t] = Ht.bottomRightCorner(nq_, nq_);
    }
  }

  // obj_factor * (H + damping I), lower triangle, block by block, with H the
  // full Hessian (fd_hessian) or Gauss-Newton's sum_t w_t J_t^T J_t; the
  // constraints are linear.
  // Adds the torque limits' term sum lambda d^2 rho of block b to its
  // Hessian blocks (already scaled by obj_factor).
  void add_limits_hessian(int b, const Number* x, const Number* lambda, Eigen::MatrixXd& HLL,
                          std::vector<Eigen::MatrixXd>& HqL, std::vector<Eigen::MatrixXd>& Hqq) {
    update_limits(x);
    std::vector<Eigen::VectorXd> q;
    for (int t = 0; t < T_; ++t) q.push_back(pose(x, b, t));
    const std::vector<double> L(x + li(b, 0), x + li(b, 0) + M_);
    const std::vector<Eigen::MatrixXd> C = lim_.weighted_hessians(b, L, q, lambda + first_limit(b));
    for (int t = 0; t < T_; ++t) {
      HLL += C[t].topLeftCorner(M_, M_);
      HqL[t] += C[t].bottomLeftCorner(nq_, M_);
      Hqq[t] += C[t].bottomRightCorner(nq_, nq_);
    }
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    int k = 0;
    if (values == nullptr) {
      for (int b = 0; b < B_; ++b) {
        for (int a = 0; a < M_; ++a) {
          for (int c = 0; c <= a; ++c, ++k) iRow[k] = li(b, a), jCol[k] = li(b, c);
        }
        for (int t = 0; t < T_; ++t) {
          for (int j = 0; j < nq_; ++j) {
            for (int m = 0; m < M_; ++m, ++k) iRow[k] = qi(b, t, j), jCol[k] = li(b, m);
            for (int i = 0; i <= j; ++i, ++k) iRow[k] = qi(b, t, j), jCol[k] = qi(b, t, i);
          }
        }
      }
      return true;
    }
    update(x);
    Eigen::MatrixXd HLL(M_, M_);
    std::vector<Eigen::MatrixXd> HqL(T_, Eigen::MatrixXd(nq_, M_)), Hqq(T_, Eigen::MatrixXd(nq_, nq_));
    for (int b = 0; b < B_; ++b) {
      if (o_.gauss_newton) {
        HLL.setZero();
        for (int t = 0; t < T_; ++t) {
          const int q = b * T_ + t;
          HLL.noalias() += w_[b][t] * A_[q].transpose() * A_[q];
          HqL[t].noalias() = w_[b][t] * Jq_[q].transpose() * A_[q];
          Hqq[t].noalias() = w_[b][t] * Jq_[q].transpose() * Jq_[q];
        }
      } else {
        fd_hessian(b, x, HLL, HqL, Hqq);
      }
      HLL.diagonal().array() += o_.hessian_damping;
      for (int t = 0; t < T_; ++t) Hqq[t].diagonal().array() += o_.hessian_damping;
      double factor = obj_factor;
      if (lim_.size() > 0) {  // the constraints' term, on the scaled objective's
        HLL *= obj_factor;
        for (int t = 0; t < T_; ++t) HqL[t] *= obj_factor, Hqq[t] *= obj_factor;
        add_limits_hessian(b, x, lambda, HLL, HqL, Hqq);
        factor = 1.0;
      }
      for (int a = 0; a < M_; ++a) {
        for (int c = 0; c <= a; ++c) values[k++] = factor * HLL(a, c);
      }
      for (int t = 0; t < T_; ++t) {
        for (int j = 0; j < nq_; ++j) {
          for (int m = 0; m < M_; ++m) values[k++] = factor * HqL[t](j, m);
          for (int i = 0; i <= j; ++i) values[k++] = factor * Hqq[t](j, i);
        }
      }
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj, Number inf_pr, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (least_squares() && mode == Ipopt::RegularMode && obj < o_.objective_target * B_ && inf_pr < 1e-9) {
      reached_target_ = true;
      return false;
    }
    if (o_.deadline && Clock::now() > *o_.deadline) {
      timed_out_ = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    std::copy(x, x + n, x_best_.begin());
    objective_ = obj_value;
  }

  std::vector<JointSolution> solutions(JointStatus status) const {
    std::vector<JointSolution> out;
    for (int b = 0; b < B_; ++b) {
      JointSolution s;
      s.status = reached_target_ ? JointStatus::kReachedTarget : timed_out_ ? JointStatus::kTimeLimit : status;
      s.iterations = iterations_;
      s.objective = B_ == 1 ? objective_ : 0.0;
      for (int m = 0; m < M_; ++m) {
        s.lengths.push_back(std::clamp(x_best_[li(b, m)], p_.length_bounds[m].lower, p_.length_bounds[m].upper));
      }
      for (int t = 0; t < T_; ++t) {
        Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x_best_.data() + qi(b, t, 0), nq_);
        for (int j = 0; j < nq_; ++j) {
          const model::Interval box = joint_limits_at(chain_, p_.length_bounds, j, s.lengths[chain_.joint_module(j)]);
          q[j] = std::clamp(q[j], box.lower, box.upper);
        }
        s.q.push_back(std::move(q));
      }
      out.push_back(std::move(s));
    }
    return out;
  }

 private:
  const JointProblem& p_;
  const JointNlpOptions& o_;
  const model::Chain& chain_;
  int M_, nq_, T_, B_;
  const std::vector<JointStart>& starts_;
  // q - fraction L <= 0 (sign +1) or fraction L - q <= 0 (sign -1) for joint j of module m.
  struct LengthLinkedLimit {
    int j, m;
    double fraction, sign;
  };
  std::vector<LengthLinkedLimit> slides_;
  model::KinematicsData kd_;
  JointConstraintTerms lim_;
  bool have_limits_ = false;
  std::vector<double> x_limits_;
  std::vector<model::Vector6d> e_;
  std::vector<model::Matrix6Xd> A_, Jq_;
  std::vector<std::vector<double>> w_;
  std::vector<double> c_;  // length costs per module
  bool have_ = false;
  std::vector<double> x_cached_;
  std::vector<double> x_best_;
  double objective_ = 0;
  int iterations_ = 0;
  bool timed_out_ = false;
  bool reached_target_ = false;
};

}  // namespace

std::vector<JointSolution> optimize_joint_tnlp(Ipopt::IpoptApplication& app, const JointProblem& problem,
                                               const std::vector<JointStart>& feasible_starts,
                                               const JointNlpOptions& options) {
  Ipopt::SmartPtr<JointTnlp> nlp = new JointTnlp(problem, feasible_starts, options);
  const Ipopt::ApplicationReturnStatus r = app.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  JointStatus status = JointStatus::kFailed;
  switch (r) {
    case Ipopt::Solve_Succeeded:
      status = JointStatus::kSolved;
      break;
    case Ipopt::Solved_To_Acceptable_Level:
      status = JointStatus::kAcceptable;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      status = JointStatus::kIterationLimit;
      break;
    case Ipopt::User_Requested_Stop:
      status = JointStatus::kTimeLimit;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      status = JointStatus::kInfeasible;
      break;
    default:
      status = JointStatus::kFailed;
      break;
  }
  return nlp->solutions(status);
}

}  // namespace rdopt::solver
