// What a design must hold up besides itself: a payload at the tool frame E,
// under gravity (docs/spec.md, "Loads"). Its joints' limits are their steps'
// efforts (model/module.hpp). No payload and no efforts: the kinematic
// problem of the paper.
#pragma once

#include <Eigen/Core>

namespace rdopt::model {

struct Payload {
  double mass = 0.0;                                 ///< kg
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< its centre of mass in the tool frame E, m
};

/// Standard gravity in the world frame, m/s^2: a problem's default.
inline Eigen::Vector3d standard_gravity() { return {0.0, 0.0, -9.81}; }

}  // namespace rdopt::model
