#include "rdopt/solver/inner/joint_constraints.hpp"

#include <algorithm>
#include <cmath>

namespace rdopt::solver {

namespace {

Eigen::MatrixXd jacobian_of(const PoseConstraints& limits, const Eigen::VectorXd& q) {
  Eigen::VectorXd rho;
  Eigen::MatrixXd DL, Dq;
  limits.evaluate(q, rho, &Dq, &DL);
  Eigen::MatrixXd J(limits.size(), DL.cols() + q.size());
  J << DL, Dq;
  return J;
}

}  // namespace

JointConstraintTerms::JointConstraintTerms(const PoseConstraintModel* model, int blocks,
                                           std::vector<model::Interval> bounds)
    : model_(model),
      bounds_(std::move(bounds)),
      lengths_(static_cast<int>(bounds_.size())),
      size_(model == nullptr ? 0 : model->size()),
      torque_rows_(model == nullptr ? 0 : model->torques.size()),
      at_(static_cast<std::size_t>(blocks)) {}

void JointConstraintTerms::set_lengths(int b, const std::vector<double>& L) { at_[b] = model_->at(L); }

Eigen::MatrixXd JointConstraintTerms::jacobian(int b, const Eigen::VectorXd& q) const {
  return jacobian_of(*at_[b], q);
}

std::vector<Eigen::MatrixXd> JointConstraintTerms::weighted_hessians(int b, const std::vector<double>& L,
                                                                     const std::vector<Eigen::VectorXd>& q,
                                                                     const double* lambda) const {
  const int nq = q.empty() ? 0 : static_cast<int>(q.front().size()), d = lengths_ + nq;
  std::vector<Eigen::MatrixXd> H(q.size(), Eigen::MatrixXd::Zero(d, d));
  const auto weights = [&](std::size_t t) { return Eigen::Map<const Eigen::VectorXd>(lambda + t * size_, size_); };
  // A pose whose constraints are all inactive has multipliers near 0 (the
  // barrier's mu / slack): its term is negligible and is not differenced.
  std::vector<std::size_t> held;
  for (std::size_t t = 0; t < q.size(); ++t) {
    if (size_ > 0 && weights(t).cwiseAbs().maxCoeff() > kNegligibleMultiplier) held.push_back(t);
  }
  if (held.empty()) return H;
  for (int c = 0; c < lengths_; ++c) {
    std::vector<double> Lp = L, Lm = L;
    const double v = L[c], h = 1e-6 * std::max(1.0, std::abs(v));
    if (v + h <= bounds_[c].upper) Lp[c] = v + h;  // a length at its bound: differenced on the inside only
    if (v - h >= bounds_[c].lower) Lm[c] = v - h;
    const std::optional<PoseConstraints> plus = model_->at(Lp), minus = model_->at(Lm);
    for (std::size_t t : held) {
      H[t].col(c) = (jacobian_of(*plus, q[t]) - jacobian_of(*minus, q[t])).transpose() * weights(t) / (Lp[c] - Lm[c]);
    }
  }
  for (std::size_t t : held) {
    for (int j = 0; j < nq; ++j) {
      Eigen::VectorXd qp = q[t], qm = q[t];
      const double h = 1e-6 * std::max(1.0, std::abs(q[t][j]));
      qp[j] += h;
      qm[j] -= h;
      H[t].col(lengths_ + j) = (jacobian(b, qp) - jacobian(b, qm)).transpose() * weights(t) / (2 * h);
    }
    H[t] = (0.5 * (H[t] + H[t].transpose())).eval();
  }
  return H;
}

}  // namespace rdopt::solver
