// Helpers shared by the model tests: random designs and states, and an
// independent forward kinematics written straight from SPEC.md's formulas as a
// product of homogeneous transforms.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "model/chain.hpp"

namespace rdopt::model::testing {

inline Design random_design(std::mt19937_64& rng, const Structure& types) {
  Design d{types, {}};
  for (ModuleType t : types) {
    const Interval b = length_bounds(t);
    d.lengths.push_back(std::uniform_real_distribution<double>(b.lower, b.upper)(rng));
  }
  return d;
}

inline Eigen::VectorXd random_q(std::mt19937_64& rng, const Chain& chain) {
  Eigen::VectorXd q(chain.num_joints());
  for (int j = 0; j < q.size(); ++j) {
    q[j] = std::uniform_real_distribution<double>(chain.q_lower()[j], chain.q_upper()[j])(rng);
  }
  return q;
}

inline Eigen::Isometry3d random_pose(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.3;
  return X;
}

// SPEC.md's module transforms composed as 4x4 homogeneous matrices.
inline Eigen::Isometry3d spec_fk(const Chain& chain, const Eigen::VectorXd& q) {
  const double s = chain.sign();
  auto T = [s](double d) { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, s * d)); };
  auto Rot = [](const Eigen::Vector3d& axis, double a) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(a, axis));
  };
  Eigen::Isometry3d X = chain.X_WB();
  int j = 0;
  for (int m = 0; m < chain.num_modules(); ++m) {
    const double L = chain.lengths()[m];
    switch (chain.types()[m]) {
      case ModuleType::kRoll: X = X * T(L / 2) * Rot(Eigen::Vector3d::UnitX(), q[j++]) * T(L / 2); break;
      case ModuleType::kPitch: X = X * T(L / 2) * Rot(Eigen::Vector3d::UnitY(), q[j++]) * T(L / 2); break;
      case ModuleType::kYaw: X = X * T(L / 2) * Rot(Eigen::Vector3d::UnitZ(), q[j++]) * T(L / 2); break;
      case ModuleType::kTwoAxis:
        X = X * T(L / 2) * Rot(Eigen::Vector3d::UnitX(), q[j]) * Rot(Eigen::Vector3d::UnitY(), q[j + 1]) *
            T(L / 2);
        j += 2;
        break;
      case ModuleType::kSlide: X = X * T(L + q[j++]); break;
      case ModuleType::kFixed: X = X * T(L); break;
    }
  }
  return X;
}

}  // namespace rdopt::model::testing
