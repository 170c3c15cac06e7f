#include "rdopt/solver/inner/torque_limits.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "rdopt/model/statics.hpp"

namespace rdopt::solver {

std::optional<TorqueLimits> TorqueLimits::of(const problems::Problem& problem, const model::Chain& chain,
                                             std::vector<int> run_length) {
  std::vector<int> joints;
  std::vector<double> efforts;
  for (int j = 0; j < chain.num_joints(); ++j) {
    const int m = chain.joint_module(j);
    const model::ModuleSpec& spec = chain.module(m);
    const model::Step& step = spec.steps[spec.joint_steps()[j - chain.first_joint(m)]];
    if (!step.effort) continue;
    joints.push_back(j);
    efforts.push_back(*step.effort);
  }
  if (joints.empty()) return std::nullopt;
  if (run_length.empty()) run_length.assign(static_cast<std::size_t>(chain.num_modules()), 1);
  return TorqueLimits(model::robot_model(chain, problem.robot_options()), problem.gravity, std::move(joints),
                      std::move(efforts), std::move(run_length));
}

void TorqueLimits::evaluate(const Eigen::VectorXd& q, Eigen::VectorXd& rho, Eigen::MatrixXd* d_q,
                            Eigen::MatrixXd* d_L) const {
  const int modules = std::accumulate(run_length_.begin(), run_length_.end(), 0);
  thread_local model::StaticTorques s;
  model::static_torques_into(robot_, q, gravity_, {.d_q = d_q != nullptr, .d_L_modules = d_L ? modules : 0}, s);
  rho.resize(size());
  for (int i = 0; i < size(); ++i) rho[i] = s.tau[joints_[i]] / efforts_[i];
  if (d_q != nullptr) {
    d_q->resize(size(), q.size());
    for (int i = 0; i < size(); ++i) d_q->row(i) = s.d_q.row(joints_[i]) / efforts_[i];
  }
  if (d_L == nullptr) return;
  // A run's length moves each of its modules by 1 / run_length.
  d_L->setZero(size(), static_cast<Eigen::Index>(run_length_.size()));
  int m = 0;
  for (std::size_t r = 0; r < run_length_.size(); ++r) {
    for (int k = 0; k < run_length_[r]; ++k, ++m) {
      for (int i = 0; i < size(); ++i)
        (*d_L)(i, static_cast<Eigen::Index>(r)) += s.d_L(joints_[i], m) / (run_length_[r] * efforts_[i]);
    }
  }
}

Eigen::VectorXd TorqueLimits::ratios(const Eigen::VectorXd& q) const {
  Eigen::VectorXd rho;
  evaluate(q, rho, nullptr, nullptr);
  return rho;
}

Eigen::MatrixXd TorqueLimits::ratio_jacobian(const Eigen::VectorXd& q) const {
  Eigen::VectorXd rho;
  Eigen::MatrixXd d_q;
  evaluate(q, rho, &d_q, nullptr);
  return d_q;
}

Eigen::MatrixXd TorqueLimits::ratio_length_jacobian(const Eigen::VectorXd& q) const {
  Eigen::VectorXd rho;
  Eigen::MatrixXd d_L;
  evaluate(q, rho, nullptr, &d_L);
  return d_L;
}

double TorqueLimits::violation(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd rho = ratios(q);
  return size() == 0 ? 0.0 : std::max(0.0, rho.cwiseAbs().maxCoeff() - 1.0);
}

model::Design design_at(const problems::Problem& problem, const model::Structure& types,
                        const std::vector<int>& run_length, const std::vector<double>& L) {
  model::Design d{types, {}};
  for (std::size_t r = 0; r < run_length.size(); ++r) {
    for (int k = 0; k < run_length[r]; ++k) {
      const model::Interval b = (*problem.catalog)[types[d.lengths.size()]].length;
      d.lengths.push_back(std::clamp(L[r] / run_length[r], b.lower, b.upper));
    }
  }
  return d;
}

std::optional<TorqueLimits> TorqueLimitModel::at(const std::vector<double>& L) const {
  return TorqueLimits::of(*problem, problem->make_chain(design_at(*problem, types, run_length, L)), run_length);
}

int TorqueLimitModel::size() const {
  int n = 0;
  for (model::ModuleType t : types)
    for (const model::Step& s : (*problem->catalog)[t].steps) n += s.is_joint() && s.effort ? 1 : 0;
  return n;
}

}  // namespace rdopt::solver
