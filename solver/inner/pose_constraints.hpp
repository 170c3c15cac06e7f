// Everything a design must hold at each target's joint vector besides
// reaching it (docs/spec.md, "Loads" and "Obstacles"), as one set of rows
// with bounds, lower_i <= c_i(L, q) <= upper_i: the torque limits' load
// ratios in [-1, 1] (torque_limits.hpp), then the workcell's gaps in
// [0, inf) (clearances.hpp). The per-pose IK, the joint NLP and the
// pre-screen take them through this one interface.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "rdopt/solver/inner/clearances.hpp"
#include "rdopt/solver/inner/torque_limits.hpp"

namespace rdopt::solver {

/// A row beyond its bound by at most this still holds (a load ratio's, a
/// gap's in kClearanceUnit: 1e-9 m).
inline constexpr double kConstraintTolerance = kLoadTolerance;

/// Row i's bounds, the first torque_rows rows load ratios, the rest gaps.
inline model::Interval row_bounds(int i, int torque_rows) {
  return i < torque_rows ? model::Interval{-1.0, 1.0} : model::Interval{0.0, std::numeric_limits<double>::infinity()};
}

class PoseConstraints {
 public:
  /// The constraints of `chain` (a design of `problem`, at its lengths), or
  /// nullopt if it has none: no limited joint, an empty workcell.
  /// run_length as for TorqueLimits::of; geometry: the problem's obstacles
  /// (built here if null).
  static std::optional<PoseConstraints> of(const problems::Problem& problem, const model::Chain& chain,
                                           std::vector<int> run_length = {},
                                           std::shared_ptr<const ObstacleGeometry> geometry = nullptr);

  /// Number of rows: torque limits, then clearances.
  int size() const { return torque_rows() + (clearances_ ? clearances_->size() : 0); }
  int torque_rows() const { return torques_ ? torques_->size() : 0; }
  double lower(int i) const { return row_bounds(i, torque_rows()).lower; }
  double upper(int i) const { return row_bounds(i, torque_rows()).upper; }

  /// c at q, and d c / d q (size() x num_joints) and d c / d L (size() x the
  /// lengths) where given (non-null).
  void evaluate(const Eigen::VectorXd& q, Eigen::VectorXd& c, Eigen::MatrixXd* d_q, Eigen::MatrixXd* d_L) const;
  Eigen::VectorXd values(const Eigen::VectorXd& q) const;
  /// How far q is outside the bounds: max(0, max_i max(c_i - upper_i, lower_i - c_i)).
  double violation(const Eigen::VectorXd& q) const;

  const std::optional<TorqueLimits>& torques() const { return torques_; }
  const std::optional<Clearances>& clearances() const { return clearances_; }

 private:
  friend struct PoseConstraintModel;
  PoseConstraints(std::optional<TorqueLimits> t, std::optional<Clearances> c)
      : torques_(std::move(t)), clearances_(std::move(c)) {}
  std::optional<TorqueLimits> torques_;
  std::optional<Clearances> clearances_;
};

/// The constraints of one structure's designs as its lengths move (the
/// joint NLP's view).
struct PoseConstraintModel {
  TorqueLimitModel torques;
  ClearanceModel clearances;

  /// The structure of `types` with runs of run_length modules sharing a length.
  static PoseConstraintModel of(const problems::Problem& problem, const model::Structure& types,
                                std::vector<int> run_length,
                                std::shared_ptr<const ObstacleGeometry> geometry = nullptr);
  /// The constraints at reduced lengths L; nullopt if there are none.
  std::optional<PoseConstraints> at(const std::vector<double>& L) const;
  /// Rows per pose (the same at every L).
  int size() const;
};

}  // namespace rdopt::solver
