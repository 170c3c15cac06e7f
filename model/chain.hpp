// An immutable kinematic chain: a design attached to a root frame, growing along
// the root's +z or -z (docs/spec.md, "Frames").
//
// Notation (Drake's monogram): X_WB is the pose of the root B in the world W,
// X_WE the pose of the end effector E (distal end of the last module, with the
// last module's orientation). R maps frame coordinates to world coordinates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "rdopt/model/design.hpp"

namespace rdopt::model {

enum class ChainAxis { kPlusZ, kMinusZ };

/// "+z" / "-z".
std::string to_string(ChainAxis axis);
/// Parses "+z", "z" or "-z"; throws std::invalid_argument otherwise.
ChainAxis parse_chain_axis(std::string_view text);
/// +1 for +z, -1 for -z.
inline double axis_sign(ChainAxis axis) { return axis == ChainAxis::kPlusZ ? 1.0 : -1.0; }

class Chain {
 public:
  /// Validates the design against the catalog (throws std::invalid_argument)
  /// and precomputes the joint layout and limits. The root rotation must be
  /// orthonormal.
  Chain(CatalogPtr catalog, Design design, const Eigen::Isometry3d& X_WB = Eigen::Isometry3d::Identity(),
        ChainAxis axis = ChainAxis::kPlusZ);

  const Catalog& catalog() const { return *catalog_; }
  const CatalogPtr& catalog_ptr() const { return catalog_; }
  const ModuleSpec& module(int m) const { return (*catalog_)[design_.types[m]]; }
  const Design& design() const { return design_; }
  const Structure& types() const { return design_.types; }
  const std::vector<double>& lengths() const { return design_.lengths; }
  const Eigen::Isometry3d& X_WB() const { return X_WB_; }
  ChainAxis axis() const { return axis_; }
  double sign() const { return sign_; }

  int num_modules() const { return static_cast<int>(design_.types.size()); }
  /// Number of joint variables (E_joint): R, P, Y, S one each, O two, F none.
  int num_joints() const { return num_joints_; }
  /// Index of the first joint variable of module m, or -1 for a module without joints.
  int first_joint(int module) const { return first_joint_[module]; }
  /// Module that joint variable j belongs to.
  int joint_module(int joint) const { return joint_module_[joint]; }
  /// True if joint variable j is prismatic (a displacement, not an angle).
  bool is_prismatic(int joint) const { return prismatic_[joint]; }
  /// True if joint j's range is proportional to its module's length (S: [0, 1] L):
  /// then its range at length L is proportional_range(j) times L.
  bool is_proportional(int joint) const { return proportional_[joint]; }
  Interval proportional_range(int joint) const;

  /// Joint limits at the chain's lengths (S: [0, L]).
  const Eigen::VectorXd& q_lower() const { return q_lower_; }
  const Eigen::VectorXd& q_upper() const { return q_upper_; }
  /// True if q has num_joints() finite entries within the limits (+- tol).
  bool within_limits(const Eigen::Ref<const Eigen::VectorXd>& q, double tol = 0.0) const;
  /// q clamped into the limits.
  Eigen::VectorXd clamp(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// The same structure, root and axis with other lengths (validated).
  Chain with_lengths(std::vector<double> lengths) const;

 private:
  CatalogPtr catalog_;
  Design design_;
  Eigen::Isometry3d X_WB_;
  ChainAxis axis_;
  double sign_;
  int num_joints_ = 0;
  std::vector<int> first_joint_;
  std::vector<int> joint_module_;
  std::vector<bool> prismatic_, proportional_;
  Eigen::VectorXd q_lower_, q_upper_;
};

}  // namespace rdopt::model
