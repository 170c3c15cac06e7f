#include "rdopt/model/chain.hpp"

#include <cmath>
#include <stdexcept>

namespace rdopt::model {

std::string to_string(ChainAxis axis) { return axis == ChainAxis::kPlusZ ? "+z" : "-z"; }

ChainAxis parse_chain_axis(std::string_view text) {
  if (text == "+z" || text == "z") return ChainAxis::kPlusZ;
  if (text == "-z") return ChainAxis::kMinusZ;
  throw std::invalid_argument("chain axis must be \"+z\" or \"-z\", got \"" + std::string(text) + "\"");
}

Chain::Chain(CatalogPtr catalog, Design design, const Eigen::Isometry3d& X_WB, ChainAxis axis)
    : catalog_(std::move(catalog)), design_(std::move(design)), X_WB_(X_WB), axis_(axis), sign_(axis_sign(axis)) {
  if (!catalog_) throw std::invalid_argument("a chain needs a catalog");
  validate(*catalog_, design_);
  const Eigen::Matrix3d R = X_WB_.linear();
  if (!R.allFinite() || !X_WB_.translation().allFinite() ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0) {
    throw std::invalid_argument("root pose must be finite with an orthonormal rotation");
  }
  const int n = num_modules();
  first_joint_.assign(n, -1);
  for (int m = 0; m < n; ++m) {
    const ModuleSpec& spec = module(m);
    if (spec.dof() > 0) first_joint_[m] = num_joints_;
    for (int k = 0; k < spec.dof(); ++k) {
      joint_module_.push_back(m);
      prismatic_.push_back(!spec.is_revolute(k));
      proportional_.push_back(spec.is_proportional(k));
    }
    num_joints_ += spec.dof();
  }
  q_lower_.resize(num_joints_);
  q_upper_.resize(num_joints_);
  for (int j = 0; j < num_joints_; ++j) {
    const int m = joint_module_[j];
    const Interval b = module(m).joint_range(j - first_joint_[m], design_.lengths[m]);
    q_lower_[j] = b.lower;
    q_upper_[j] = b.upper;
  }
}

Interval Chain::proportional_range(int joint) const {
  const int m = joint_module_[joint];
  return module(m).steps[module(m).joint_steps()[joint - first_joint_[m]]].range;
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
  return Chain(catalog_, Design{design_.types, std::move(lengths)}, X_WB_, axis_);
}

}  // namespace rdopt::model
