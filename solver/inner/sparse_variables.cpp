#include "rdopt/solver/inner/sparse_variables.hpp"

#include <algorithm>

#include "rdopt/solver/inner/joint_tnlp.hpp"

namespace rdopt::solver::sparse {

TargetResidual::TargetResidual(const model::Chain& chain, const model::Target& target, double weight)
    : chain_(chain), target_(target), scale_(std::sqrt(weight)), kd_(chain), q_(chain.num_joints()) {
  set_num_residuals(6);
  mutable_parameter_block_sizes()->push_back(chain.num_modules());
  if (chain.num_joints() > 0) mutable_parameter_block_sizes()->push_back(chain.num_joints());  // none: a rigid chain
}

bool TargetResidual::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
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

void project_onto_budget(const std::vector<model::Interval>& bounds, const std::vector<double>& costs, double budget,
                         const std::vector<char>& held, double* y) {
  const int M = static_cast<int>(bounds.size());
  std::vector<int> free;
  for (int m = 0; m < M; ++m) {
    if (bounds[m].lower < bounds[m].upper && !held[m]) free.push_back(m);
  }
  double target = budget;
  for (int m = 0; m < M; ++m) {
    if (std::find(free.begin(), free.end(), m) == free.end()) target -= costs[m] * y[m];
  }
  const auto spent = [&](double lambda) {
    double sum = 0;
    for (int m : free) sum += costs[m] * std::clamp(y[m] - lambda * costs[m], bounds[m].lower, bounds[m].upper);
    return sum;
  };
  std::vector<double> breaks;
  for (int m : free) {
    if (costs[m] == 0) continue;
    breaks.push_back((y[m] - bounds[m].upper) / costs[m]);
    breaks.push_back((y[m] - bounds[m].lower) / costs[m]);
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
  for (int m : free) y[m] = std::clamp(y[m] - lambda * costs[m], bounds[m].lower, bounds[m].upper);
}

Variables::Variables(const JointProblem& problem, const JointStart& s)
    : p(problem),
      start(s),
      chain(*problem.chain),
      param{chain},
      c(problem.length_costs.empty() ? std::vector<double>(chain.num_modules(), 1.0) : problem.length_costs) {
  L.resize(M());
  for (int m = 0; m < M(); ++m) L[m] = std::clamp(start.lengths[m], p.length_bounds[m].lower, p.length_bounds[m].upper);
  scale_onto_budget(p.length_bounds, c, start.length_budget, L);
  box.resize(nq());
  for (int j = 0; j < nq(); ++j) {
    box[j] = param.proportional(j) ? chain.proportional_range(j) : joint_box(chain, p.length_bounds, j);
  }
  xs.assign(p.targets.size() * static_cast<std::size_t>(nq()), 0.0);
  for (std::size_t t = 0; t < T(); ++t) {
    for (int j = 0; j < nq(); ++j) {
      const double v = param.proportional(j) ? start.q[t][j] / L[chain.joint_module(j)] : start.q[t][j];
      x(t)[j] = std::clamp(v, box[j].lower, box[j].upper);
    }
  }
  for (std::size_t t = 0; t < T(); ++t)
    residuals.push_back(std::make_unique<TargetResidual>(chain, p.targets[t], weight(t)));
}

double Variables::cost(const std::vector<double>& lengths) const {
  double sum = 0;
  for (int m = 0; m < M(); ++m) sum += c[m] * lengths[m];
  return sum;
}

void Variables::solution(JointSolution& out) {
  scale_onto_budget(p.length_bounds, c, start.length_budget, L);
  out.lengths = L;
  out.objective = 0;
  model::KinematicsData kd(chain);
  for (std::size_t t = 0; t < T(); ++t) {
    Eigen::VectorXd q(nq());
    for (int j = 0; j < nq(); ++j) {
      const model::Interval lim = joint_limits_at(chain, p.length_bounds, j, L[chain.joint_module(j)]);
      q[j] = std::clamp(param.q(j, L.data(), x(t)), lim.lower, lim.upper);
    }
    model::compute_pose_error(chain, std::span<const double>(L), q, p.targets[t], kd);
    out.objective += 0.5 * weight(t) * kd.e.squaredNorm();
    out.q.push_back(std::move(q));
  }
}

}  // namespace rdopt::solver::sparse
