// Small problems shared by the solver tests.
#pragma once

#include <Eigen/Geometry>

#include "problems/problem.hpp"

namespace rdopt::solver::testing {

/// Two modules, three targets (reachable in part): small enough to enumerate
/// every canonical structure or brute-force its lengths in a test.
inline problems::Problem two_module_problem() {
  problems::Problem p;
  p.name = "two";
  p.axis = model::ChainAxis::kPlusZ;
  p.num_modules = 2;
  auto target = [](double x, double y, double z, double pitch) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() << x, y, z;
    X.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return problems::Target{"", X};
  };
  p.targets = {target(0.15, 0, 0.2, 0.8), target(0, 0.1, 0.3, 0.0), target(-0.2, 0, 0.1, -1.2)};
  return p;
}

}  // namespace rdopt::solver::testing
