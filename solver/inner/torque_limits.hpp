// The actuator limits of a design as constraints (docs/spec.md, "Loads"):
// at a joint vector q, every joint whose step gives an effort E_j holds its
// static torque within it, |tau_j(q)| <= E_j. The solvers take them as load
// ratios rho_j = tau_j / E_j with -1 <= rho_j <= 1, and their derivatives in
// q and in the lengths (the chain's, or a structure solve's reduced ones).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/problems/problem.hpp"

namespace rdopt::solver {

/// A load ratio above 1 by at most this still holds (rounding of the solve's
/// last step; docs/spec.md allows 1e-6).
inline constexpr double kLoadTolerance = 1e-7;

class TorqueLimits {
 public:
  /// The limits of `chain` (a design of `problem`, at its lengths), or
  /// nullopt if none of its joints has an effort. run_length: how many of the
  /// chain's modules each length of ratio_length_jacobian stands for (each
  /// run sharing its length evenly, as expand_lengths does); empty: one each.
  static std::optional<TorqueLimits> of(const problems::Problem& problem, const model::Chain& chain,
                                        std::vector<int> run_length = {});

  /// Number of limited joints.
  int size() const { return static_cast<int>(joints_.size()); }
  /// rho_i = tau_{j_i}(q) / E_i over the limited joints j_i.
  Eigen::VectorXd ratios(const Eigen::VectorXd& q) const;
  /// d rho / d q: size() x num_joints.
  Eigen::MatrixXd ratio_jacobian(const Eigen::VectorXd& q) const;
  /// d rho / d L: size() x the number of lengths run_length gives.
  Eigen::MatrixXd ratio_length_jacobian(const Eigen::VectorXd& q) const;
  /// How far q is outside the limits: max(0, max_i |rho_i| - 1).
  double violation(const Eigen::VectorXd& q) const;
  /// The three above at one q from one walk of the bodies: rho always, the
  /// Jacobians in q and in the lengths where given (non-null).
  void evaluate(const Eigen::VectorXd& q, Eigen::VectorXd& rho, Eigen::MatrixXd* d_q, Eigen::MatrixXd* d_L) const;

 private:
  TorqueLimits(model::RobotModel robot, const Eigen::Vector3d& gravity, std::vector<int> joints,
               std::vector<double> efforts, std::vector<int> run_length)
      : robot_(std::move(robot)),
        gravity_(gravity),
        joints_(std::move(joints)),
        efforts_(std::move(efforts)),
        run_length_(std::move(run_length)) {}

  model::RobotModel robot_;
  Eigen::Vector3d gravity_;
  std::vector<int> joints_;  // the limited joints' entries in q
  std::vector<double> efforts_;
  std::vector<int> run_length_;
};

/// The design of `types` at reduced lengths L, each run of run_length[r]
/// modules sharing L_r evenly (expand_lengths), each module's share clamped
/// into its catalog bounds (Ipopt may step outside them by its bound
/// relaxation).
model::Design design_at(const problems::Problem& problem, const model::Structure& types,
                        const std::vector<int>& run_length, const std::vector<double>& L);

/// The limits of one structure's designs as its lengths move (the joint
/// NLP's view): at reduced lengths L, the design of `types` with each run of
/// run_length[r] modules sharing L_r evenly (expand_lengths).
struct TorqueLimitModel {
  const problems::Problem* problem = nullptr;
  model::Structure types;
  std::vector<int> run_length;

  /// The limits at reduced lengths L (design_at); nullopt if no joint is
  /// limited.
  std::optional<TorqueLimits> at(const std::vector<double>& L) const;
  /// The number of limited joints of the structure.
  int size() const;
};

}  // namespace rdopt::solver
