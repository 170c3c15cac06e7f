#include "rdopt/solver/inner/ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/ik_ceres.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {

using model::KinematicsData;

struct IkSolverWorkspace {
  explicit IkSolverWorkspace(const model::Chain& chain) : kd(chain), trial(chain), n(chain.num_joints()) {
    q.resize(n);
    q_trial.resize(n);
    g.resize(n);
    H.resize(n, n);
    A.resize(n, n);
    rhs.resize(n);
    step.resize(n);
    free_index.resize(n);
  }
  KinematicsData kd;     // at the current iterate
  KinematicsData trial;  // at the trial point
  int n;
  Eigen::VectorXd q, q_trial, g, rhs, step;
  Eigen::MatrixXd H, A;
  std::vector<int> free_index;
  Eigen::LLT<Eigen::MatrixXd> llt;
};

namespace {

// A local result (error, load violation) better than another: one that holds
// the pose constraints beats one that does not, then the smaller error.
bool better(double error, double violation, double than_error, double than_violation) {
  const bool holds = violation <= kConstraintTolerance, than_holds = than_violation <= kConstraintTolerance;
  if (holds != than_holds) return holds;
  return holds ? error < than_error : violation < than_violation || (violation == than_violation && error < than_error);
}

}  // namespace

struct IkSolver::CeresBackend {
  explicit CeresBackend(const model::Chain& chain) : solver(chain) {}
  CeresLocalIk solver;
};

void IkOptions::validate() const {
  if (!(tolerance > 0)) throw std::invalid_argument("IkOptions: tolerance must be > 0");
  if (max_iterations < 1) throw std::invalid_argument("IkOptions: max_iterations must be at least 1");
  if (max_starts < 1) throw std::invalid_argument("IkOptions: max_starts must be at least 1");
  if (time_budget && time_budget->count() < 0)
    throw std::invalid_argument("IkOptions: time_budget must not be negative");
}

IkSolver::IkSolver(const model::Chain& chain, IkOptions options, std::optional<PoseConstraints> limits)
    : chain_(chain), options_(options), limits_(std::move(limits)), ws_(std::make_unique<Workspace>(chain_)) {
  options_.validate();
  if (options_.backend == IkBackend::kCeres) {
    if (limits_) throw std::invalid_argument("IkSolver: the Ceres backend holds no torque limits and no clearances");
    ceres_ = std::make_unique<CeresBackend>(chain_);
  }
}

IkSolver::~IkSolver() = default;

IkLocalResult IkSolver::solve_local(const model::Target& X_WT, const Eigen::VectorXd& q0) {
  if (q0.size() != chain_.num_joints()) {
    throw std::invalid_argument("solve_local: q0 has " + std::to_string(q0.size()) + " entries, the chain has " +
                                std::to_string(chain_.num_joints()) + " joints");
  }
  if (options_.backend == IkBackend::kCeres) {
    return ceres_->solver.solve(X_WT, chain_.clamp(q0), options_.tolerance, options_.max_iterations);
  }
  if (limits_) return solve_local_constrained(X_WT, q0);
  return solve_local_lm(X_WT, q0, nullptr);
}

// Bound-constrained Levenberg-Marquardt on 1/2 ||e||^2.
//
// Each iteration fixes the variables that sit on a bound with the gradient
// pointing out of the box (the active set), solves the damped Gauss-Newton
// system (J^T J + lambda D) dx = -J^T e on the free ones, and projects the
// trial point back into the box. Damping follows Nielsen (1999): on success
// lambda *= max(1/3, 1 - (2 rho - 1)^3), on failure lambda *= nu, nu *= 2.
// Derivatives are computed at every trial point, since most trials are
// accepted and a rejected trial's Jacobian costs little more than its FK.
namespace {

// Levenberg-Marquardt's damping state and cost at the current iterate.
struct LmState {
  double cost = 0;
  double lambda = 1e-3;
  double nu = 2.0;
};

enum class StepOutcome { kAccepted, kStalled, kGaveUp };

}  // namespace

// The augmented Lagrangian term of the pose constraints (pose_constraints.hpp):
// with c = (v - upper, lower - v) <= 0 per row (an infinite bound: never
// active) and multipliers lambda,
// P(q) = mu/2 sum max(0, c + lambda / mu)^2, added to 1/2 ||e||^2 with its
// gradient and Gauss-Newton Hessian (Nocedal & Wright, 17.4).
class ConstraintPenalty {
 public:
  explicit ConstraintPenalty(const PoseConstraints& l) : limits(&l), lambda(Eigen::VectorXd::Zero(2 * l.size())) {}

  const PoseConstraints* limits;
  Eigen::VectorXd lambda;  // per row: its upper, then its lower bound's
  double mu = 10.0;

  double shifted(double c, double l) const { return std::max(0.0, c + l / mu); }
  double value(const Eigen::VectorXd& q) const {
    at(q);
    double p = 0;
    for (int i = 0; i < rho_.size(); ++i) {
      const double up = shifted(rho_[i] - limits->upper(i), lambda[2 * i]),
                   low = shifted(limits->lower(i) - rho_[i], lambda[2 * i + 1]);
      p += 0.5 * mu * (up * up + low * low);
    }
    return p;
  }
  void add_derivatives(const Eigen::VectorXd& q, Eigen::VectorXd& g, Eigen::MatrixXd& H) const {
    at(q);
    for (int i = 0; i < rho_.size(); ++i) {
      const double up = shifted(rho_[i] - limits->upper(i), lambda[2 * i]),
                   low = shifted(limits->lower(i) - rho_[i], lambda[2 * i + 1]);
      const int active = (up > 0) + (low > 0);
      if (active == 0) continue;
      g.noalias() += mu * (up - low) * D_.row(i).transpose();
      H.noalias() += active * mu * D_.row(i).transpose() * D_.row(i);
    }
  }
  // The first-order multiplier update.
  void update(const Eigen::VectorXd& q) {
    at(q);
    for (int i = 0; i < rho_.size(); ++i) {
      lambda[2 * i] = std::max(0.0, lambda[2 * i] + mu * (rho_[i] - limits->upper(i)));
      lambda[2 * i + 1] = std::max(0.0, lambda[2 * i + 1] + mu * (limits->lower(i) - rho_[i]));
    }
  }

 private:
  // The rows and their Jacobian at the last q asked for: a trial point's, which
  // the next iteration's derivatives ask for again once it is accepted.
  void at(const Eigen::VectorXd& q) const {
    if (q_.size() == q.size() && q_ == q) return;
    limits->evaluate(q, rho_, &D_, nullptr);
    q_ = q;
  }
  mutable Eigen::VectorXd q_, rho_;
  mutable Eigen::MatrixXd D_;
};

// The free variables at the current iterate (those not on a bound with the
// descent direction -g pointing outward) into w.free_index; returns their
// number and the largest |g| among them.
static std::pair<int, double> free_variables(IkSolverWorkspace& w, const Eigen::VectorXd& lo,
                                             const Eigen::VectorXd& hi) {
  int nf = 0;
  double gmax = 0;
  for (int j = 0; j < w.n; ++j) {
    const bool at_lo = w.q[j] <= lo[j] && w.g[j] > 0;
    const bool at_hi = w.q[j] >= hi[j] && w.g[j] < 0;
    if (!at_lo && !at_hi) {
      w.free_index[nf++] = j;
      gmax = std::max(gmax, std::abs(w.g[j]));
    }
  }
  return {nf, gmax};
}

// Damped Gauss-Newton steps on the nf free variables, the damping raised
// after each rejected trial, until one decreases the cost (accepted; stalled
// if it barely moved) or the damping gives up.
static StepOutcome lm_step(const model::Chain& chain, const model::Target& X_WT, IkSolverWorkspace& w, int nf,
                           LmState& st, const ConstraintPenalty* penalty) {
  const Eigen::VectorXd& lo = chain.q_lower();
  const Eigen::VectorXd& hi = chain.q_upper();
  while (true) {
    auto A = w.A.topLeftCorner(nf, nf);
    for (int a = 0; a < nf; ++a) {
      const int ja = w.free_index[a];
      for (int b = 0; b < nf; ++b) A(a, b) = w.H(ja, w.free_index[b]);
      A(a, a) += st.lambda * std::max(w.H(ja, ja), 1e-9);
      w.rhs[a] = -w.g[ja];
    }
    w.llt.compute(A);
    w.step.setZero();
    if (w.llt.info() == Eigen::Success) {
      const Eigen::VectorXd dx = w.llt.solve(w.rhs.head(nf));
      for (int a = 0; a < nf; ++a) w.step[w.free_index[a]] = dx[a];
    }
    w.q_trial = (w.q + w.step).cwiseMax(lo).cwiseMin(hi);
    w.step = w.q_trial - w.q;  // the projected step actually taken
    const double predicted = -(w.g.dot(w.step) + 0.5 * w.step.dot(w.H * w.step));
    model::compute_pose_error_derivatives(chain, w.q_trial, X_WT, w.trial);
    double new_cost = 0.5 * w.trial.e.squaredNorm();
    if (penalty != nullptr) new_cost += penalty->value(w.q_trial);
    if (new_cost < st.cost && predicted > 0) {
      const double rho = (st.cost - new_cost) / predicted;
      st.lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      st.lambda = std::max(st.lambda, 1e-12);
      st.nu = 2.0;
      const double decrease = st.cost - new_cost;
      std::swap(w.q, w.q_trial);
      std::swap(w.kd, w.trial);
      st.cost = new_cost;
      // Stalled far from the target: a local minimum of the pose error.
      const bool stalled = decrease < 1e-9 * st.cost && w.step.lpNorm<Eigen::Infinity>() < 1e-7;
      return stalled ? StepOutcome::kStalled : StepOutcome::kAccepted;
    }
    st.lambda *= st.nu;
    st.nu *= 2.0;
    if (st.lambda > 1e12 || w.step.lpNorm<Eigen::Infinity>() < 1e-15) return StepOutcome::kGaveUp;
  }
}

// Bound-constrained Levenberg-Marquardt on 1/2 ||e||^2.
//
// Each iteration fixes the variables that sit on a bound with the gradient
// pointing out of the box (the active set), solves the damped Gauss-Newton
// system (J^T J + lambda D) dx = -J^T e on the free ones, and projects the
// trial point back into the box. Damping follows Nielsen (1999): on success
// lambda *= max(1/3, 1 - (2 rho - 1)^3), on failure lambda *= nu, nu *= 2.
// Derivatives are computed at every trial point, since most trials are
// accepted and a rejected trial's Jacobian costs little more than its FK.
IkLocalResult IkSolver::solve_local_lm(const model::Target& X_WT, const Eigen::VectorXd& q0,
                                       const ConstraintPenalty* penalty) {
  Workspace& w = *ws_;
  const double tol2 = 0.5 * options_.tolerance * options_.tolerance;
  w.q = q0.cwiseMax(chain_.q_lower()).cwiseMin(chain_.q_upper());
  model::compute_pose_error_derivatives(chain_, w.q, X_WT, w.kd);
  LmState st;
  st.cost = 0.5 * w.kd.e.squaredNorm();
  if (penalty != nullptr) st.cost += penalty->value(w.q);
  IkLocalResult result;
  result.status = IkStatus::kMaxIterations;
  int it = 0;
  for (; it < options_.max_iterations; ++it) {
    if (st.cost < tol2) {
      result.status = IkStatus::kConverged;
      break;
    }
    w.g.noalias() = w.kd.de_dq.transpose() * w.kd.e;
    w.H.noalias() = w.kd.de_dq.transpose() * w.kd.de_dq;
    if (penalty != nullptr) penalty->add_derivatives(w.q, w.g, w.H);
    const auto [nf, gmax] = free_variables(w, chain_.q_lower(), chain_.q_upper());
    if (nf == 0 || gmax < 1e-14) {
      result.status = IkStatus::kLocalMinimum;
      break;
    }
    const StepOutcome step = lm_step(chain_, X_WT, w, nf, st, penalty);
    if (step == StepOutcome::kStalled) {
      result.status = st.cost < tol2 ? IkStatus::kConverged : IkStatus::kLocalMinimum;
      ++it;
      break;
    }
    if (step == StepOutcome::kGaveUp) {
      result.status = IkStatus::kLocalMinimum;
      break;
    }
  }
  if (st.cost < tol2) result.status = IkStatus::kConverged;
  result.q = w.q;
  result.error = penalty != nullptr ? w.kd.e.norm() : std::sqrt(2.0 * st.cost);
  result.iterations = it;
  return result;
}

// The pose error under the pose constraints. A start whose unconstrained local
// optimum holds them needs that one solve (the limits then have zero
// multipliers). Otherwise from the start again by the augmented Lagrangian
// (from that optimum instead it held the limits on fewer designs and
// reached less: bench/notebook/experiments.md):
// Levenberg-Marquardt on 1/2 ||e||^2 + P(q), the multipliers updated after
// each solve and the penalty raised tenfold while the violation does not
// fall to a quarter, until the limits hold to 1e-9.
IkLocalResult IkSolver::solve_local_constrained(const model::Target& X_WT, const Eigen::VectorXd& q0) {
  IkLocalResult r = solve_local_lm(X_WT, q0, nullptr);
  r.violation = limits_->violation(r.q);
  if (r.violation <= kConstraintTolerance) return r;
  const int unconstrained_iterations = r.iterations;
  ConstraintPenalty penalty(*limits_);
  r.q = q0;
  int iterations = 0;
  double last = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kLoadRounds; ++round) {
    r = solve_local_lm(X_WT, r.q, &penalty);
    iterations += r.iterations;
    r.violation = limits_->violation(r.q);
    if (r.violation <= 1e-9) break;
    penalty.update(r.q);
    if (r.violation > 0.25 * last) penalty.mu = std::min(10.0 * penalty.mu, 1e10);
    last = r.violation;
  }
  r.iterations = unconstrained_iterations + iterations;
  const bool holds = r.violation <= kConstraintTolerance;
  r.status = r.error < options_.tolerance && holds ? IkStatus::kConverged
             : r.status == IkStatus::kConverged    ? IkStatus::kLocalMinimum
                                                   : r.status;
  return r;
}

IkResult IkSolver::solve_pose(const model::Target& X_WT, std::span<const Eigen::VectorXd> seeds, std::uint64_t stream) {
  const auto start_time = Clock::now();
  const int n = chain_.num_joints();
  IkResult best;
  best.error = std::numeric_limits<double>::infinity();
  auto run = [&](const Eigen::VectorXd& q0) {
    const IkLocalResult r = solve_local(X_WT, q0);
    best.iterations += r.iterations;
    if (better(r.error, r.violation, best.error, best.violation) || best.starts == 0) {  // the first even if not finite
      best.q = r.q;
      best.error = r.error;
      best.violation = r.violation;
      best.best_start = best.starts;
    }
    ++best.starts;
    best.converged = best.error < options_.tolerance && best.violation <= kConstraintTolerance;
  };
  auto budget_left = [&] {
    if (best.converged || best.starts >= options_.max_starts) return false;
    return !options_.time_budget || Clock::now() - start_time < *options_.time_budget;
  };
  if (options_.start_from_zero) run(Eigen::VectorXd::Zero(n));
  for (const auto& s : seeds) {
    if (!budget_left()) break;
    if (s.size() == n) run(s);
  }
  Rng rng(mix_seed(options_.seed, stream));
  while (budget_left()) run(rng.uniform(chain_.q_lower(), chain_.q_upper()));
  return best;
}

std::vector<IkLocalResult> IkSolver::local_optima(const model::Target& X_WT, int starts, std::uint64_t stream,
                                                  double separation) {
  std::vector<IkLocalResult> found;
  Rng rng(mix_seed(options_.seed, stream ^ streams::kBranches));
  for (int k = 0; k <= starts; ++k) {
    const Eigen::VectorXd q0 =
        k == 0 ? Eigen::VectorXd::Zero(chain_.num_joints()) : rng.uniform(chain_.q_lower(), chain_.q_upper());
    IkLocalResult r = solve_local(X_WT, q0);
    bool duplicate = false;
    for (IkLocalResult& f : found) {
      if ((f.q - r.q).lpNorm<Eigen::Infinity>() < separation) {
        duplicate = true;
        if (better(r.error, r.violation, f.error, f.violation)) f = r;
        break;
      }
    }
    if (!duplicate) found.push_back(std::move(r));
  }
  std::stable_sort(found.begin(), found.end(), [](const IkLocalResult& a, const IkLocalResult& b) {
    return better(a.error, a.violation, b.error, b.violation);
  });
  return found;
}

TaskSolution solve_task(IkSolver& solver, std::span<const model::Target> targets,
                        std::optional<Clock::time_point> deadline) {
  TaskSolution out;
  out.q.reserve(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (deadline && Clock::now() > *deadline) {
      out.complete = false;
      break;
    }
    const IkResult r = solver.solve_pose(targets[i], out.q, i);
    out.q.push_back(r.q);
    out.errors.push_back(r.error);
    out.e_task += r.error;
    out.starts += r.starts;
    out.iterations += r.iterations;
  }
  return out;
}

TaskSolution solve_task(const model::Chain& chain, std::span<const model::Target> targets, const IkOptions& options,
                        std::optional<Clock::time_point> deadline) {
  IkSolver solver(chain, options);
  return solve_task(solver, targets, deadline);
}

DesignResult evaluate_design(const problems::Problem& problem, const model::Design& design, const IkOptions& options) {
  return *evaluate_design_until(problem, design, options, std::nullopt);
}

TaskSolution solve_task(const problems::Problem& problem, const model::Design& design, const IkOptions& options,
                        std::optional<Clock::time_point> deadline) {
  const model::Chain chain = problem.make_chain(design);
  IkSolver solver(chain, options, PoseConstraints::of(problem, chain));
  return solve_task(solver, problem.target_poses(), deadline);
}

std::optional<DesignResult> evaluate_design_until(const problems::Problem& problem, const model::Design& design,
                                                  const IkOptions& options, std::optional<Clock::time_point> deadline) {
  const TaskSolution s = solve_task(problem, design, options, deadline);
  if (!s.complete) return std::nullopt;
  return recompute(problem, design, s.q);
}

}  // namespace rdopt::solver
