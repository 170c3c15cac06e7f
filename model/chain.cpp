#include "model/chain.hpp"

#include <cmath>
#include <stdexcept>

namespace rdopt::model {

std::string to_string(ChainAxis axis) { return axis == ChainAxis::kPlusZ ? "+z" : "-z"; }

ChainAxis parse_chain_axis(std::string_view text) {
  if (text == "+z" || text == "z") return ChainAxis::kPlusZ;
  if (text == "-z") return ChainAxis::kMinusZ;
  throw std::invalid_argument("chain axis must be \"+z\" or \"-z\", got \"" + std::string(text) +
                              "\"");
}

Chain::Chain(Design design, const Eigen::Isometry3d& X_WB, ChainAxis axis)
    : design_(std::move(design)), X_WB_(X_WB), axis_(axis), sign_(axis_sign(axis)) {
  validate(design_);
  const Eigen::Matrix3d R = X_WB_.linear();
  if (!R.allFinite() || !X_WB_.translation().allFinite() ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0) {
    throw std::invalid_argument("root pose must be finite with an orthonormal rotation");
  }
  const int n = num_modules();
  first_joint_.assign(n, -1);
  for (int m = 0; m < n; ++m) {
    const int d = dof(design_.types[m]);
    if (d > 0) first_joint_[m] = num_joints_;
    for (int k = 0; k < d; ++k) joint_module_.push_back(m);
    num_joints_ += d;
  }
  q_lower_.resize(num_joints_);
  q_upper_.resize(num_joints_);
  for (int j = 0; j < num_joints_; ++j) {
    const int m = joint_module_[j];
    const Interval b = joint_bounds(design_.types[m], design_.lengths[m]);
    q_lower_[j] = b.lower;
    q_upper_[j] = b.upper;
  }
}

bool Chain::within_limits(const Eigen::Ref<const Eigen::VectorXd>& q, double tol) const {
  if (q.size() != num_joints_) return false;
  for (int j = 0; j < num_joints_; ++j) {
    if (!std::isfinite(q[j]) || q[j] < q_lower_[j] - tol || q[j] > q_upper_[j] + tol) return false;
  }
  return true;
}

Eigen::VectorXd Chain::clamp(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return q.cwiseMax(q_lower_).cwiseMin(q_upper_);
}

Chain Chain::with_lengths(std::vector<double> lengths) const {
  return Chain(Design{design_.types, std::move(lengths)}, X_WB_, axis_);
}

}  // namespace rdopt::model
