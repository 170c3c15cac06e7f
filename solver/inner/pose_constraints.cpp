#include "rdopt/solver/inner/pose_constraints.hpp"

#include <algorithm>
#include <limits>

namespace rdopt::solver {

std::optional<PoseConstraints> PoseConstraints::of(const problems::Problem& problem, const model::Chain& chain,
                                                   std::vector<int> run_length,
                                                   std::shared_ptr<const ObstacleGeometry> geometry) {
  std::optional<TorqueLimits> t = TorqueLimits::of(problem, chain, run_length);
  std::optional<Clearances> c = Clearances::of(problem, chain, std::move(run_length), std::move(geometry));
  if (!t && !c) return std::nullopt;
  return PoseConstraints(std::move(t), std::move(c));
}

void PoseConstraints::evaluate(const Eigen::VectorXd& q, Eigen::VectorXd& c, Eigen::MatrixXd* d_q,
                               Eigen::MatrixXd* d_L) const {
  if (!clearances_) return torques_->evaluate(q, c, d_q, d_L);
  if (!torques_) return clearances_->evaluate(q, c, d_q, d_L);
  Eigen::VectorXd ct, cc;
  Eigen::MatrixXd qt, qc, lt, lc;
  torques_->evaluate(q, ct, d_q ? &qt : nullptr, d_L ? &lt : nullptr);
  clearances_->evaluate(q, cc, d_q ? &qc : nullptr, d_L ? &lc : nullptr);
  c.resize(ct.size() + cc.size());
  c << ct, cc;
  if (d_q != nullptr) {
    d_q->resize(c.size(), q.size());
    *d_q << qt, qc;
  }
  if (d_L != nullptr) {
    d_L->resize(c.size(), lt.cols());
    *d_L << lt, lc;
  }
}

Eigen::VectorXd PoseConstraints::values(const Eigen::VectorXd& q) const {
  Eigen::VectorXd c;
  evaluate(q, c, nullptr, nullptr);
  return c;
}

double PoseConstraints::violation(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd c = values(q);
  double v = 0;
  for (int i = 0; i < c.size(); ++i) v = std::max({v, c[i] - upper(i), lower(i) - c[i]});
  return v;
}

PoseConstraintModel PoseConstraintModel::of(const problems::Problem& problem, const model::Structure& types,
                                            std::vector<int> run_length,
                                            std::shared_ptr<const ObstacleGeometry> geometry) {
  if (!geometry && !problem.workcell.empty()) geometry = obstacle_geometry(problem.workcell);
  return {TorqueLimitModel{&problem, types, run_length},
          ClearanceModel{&problem, types, run_length, geometry, std::nullopt}};
}

std::optional<PoseConstraints> PoseConstraintModel::at(const std::vector<double>& L) const {
  std::optional<TorqueLimits> t = torques.at(L);
  std::optional<Clearances> c = clearances.at(L);
  if (!t && !c) return std::nullopt;
  return PoseConstraints(std::move(t), std::move(c));
}

int PoseConstraintModel::size() const { return torques.size() + clearances.size(); }

}  // namespace rdopt::solver
