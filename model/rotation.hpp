// Roll-pitch-yaw as docs/spec.md and URDF use it: R = Rz(yaw) Ry(pitch) Rx(roll)
// (fixed world axes x, then y, then z).
#pragma once

#include <Eigen/Core>

namespace rdopt::model {

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);
/// The rpy of R with pitch in [-pi/2, pi/2]; at pitch = +-pi/2 roll is set to 0.
Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R);

}  // namespace rdopt::model
