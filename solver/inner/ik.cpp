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

IkSolver::IkSolver(const model::Chain& chain, IkOptions options)
    : chain_(chain), options_(options), ws_(std::make_unique<Workspace>(chain_)) {
  options_.validate();
  if (options_.backend == IkBackend::kCeres) ceres_ = std::make_unique<CeresBackend>(chain_);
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
  return solve_local_lm(X_WT, q0);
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
                           LmState& st) {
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
    const double new_cost = 0.5 * w.trial.e.squaredNorm();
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
IkLocalResult IkSolver::solve_local_lm(const model::Target& X_WT, const Eigen::VectorXd& q0) {
  Workspace& w = *ws_;
  const double tol2 = 0.5 * options_.tolerance * options_.tolerance;
  w.q = q0.cwiseMax(chain_.q_lower()).cwiseMin(chain_.q_upper());
  model::compute_pose_error_derivatives(chain_, w.q, X_WT, w.kd);
  LmState st;
  st.cost = 0.5 * w.kd.e.squaredNorm();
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
    const auto [nf, gmax] = free_variables(w, chain_.q_lower(), chain_.q_upper());
    if (nf == 0 || gmax < 1e-14) {
      result.status = IkStatus::kLocalMinimum;
      break;
    }
    const StepOutcome step = lm_step(chain_, X_WT, w, nf, st);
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
  result.error = std::sqrt(2.0 * st.cost);
  result.iterations = it;
  return result;
}

IkResult IkSolver::solve_pose(const model::Target& X_WT, std::span<const Eigen::VectorXd> seeds, std::uint64_t stream) {
  const auto start_time = Clock::now();
  const int n = chain_.num_joints();
  IkResult best;
  best.error = std::numeric_limits<double>::infinity();
  auto run = [&](const Eigen::VectorXd& q0) {
    const IkLocalResult r = solve_local(X_WT, q0);
    best.iterations += r.iterations;
    if (r.error < best.error || best.starts == 0) {  // the first start even if its error is not finite
      best.q = r.q;
      best.error = r.error;
      best.best_start = best.starts;
    }
    ++best.starts;
    best.converged = best.error < options_.tolerance;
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
        if (r.error < f.error) f = r;
        break;
      }
    }
    if (!duplicate) found.push_back(std::move(r));
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const IkLocalResult& a, const IkLocalResult& b) { return a.error < b.error; });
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

std::optional<DesignResult> evaluate_design_until(const problems::Problem& problem, const model::Design& design,
                                                  const IkOptions& options, std::optional<Clock::time_point> deadline) {
  const model::Chain chain = problem.make_chain(design);
  const TaskSolution s = solve_task(chain, problem.target_poses(), options, deadline);
  if (!s.complete) return std::nullopt;
  return recompute(problem, design, s.q);
}

}  // namespace rdopt::solver
