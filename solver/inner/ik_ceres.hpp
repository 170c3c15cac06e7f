// Internal to rdopt::solver; Ceres headers stay in the .cpp. The reference
// local IK solver: 1/2 ||e(q)||^2 in a reusable ceres::Problem with box
// bounds on q, solved by Ceres's trust-region Levenberg-Marquardt with
// DENSE_QR (the sparse default and its preprocessing dominate at this size).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "rdopt/model/chain.hpp"
#include "rdopt/solver/inner/ik.hpp"

namespace rdopt::solver {

class CeresLocalIk {
 public:
  explicit CeresLocalIk(const model::Chain& chain);
  ~CeresLocalIk();
  CeresLocalIk(const CeresLocalIk&) = delete;
  CeresLocalIk& operator=(const CeresLocalIk&) = delete;

  /// Minimises from q0 (inside the limits) until ||e|| < tolerance.
  IkLocalResult solve(const model::Target& X_WT, const Eigen::VectorXd& q0, double tolerance, int max_iterations);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rdopt::solver
