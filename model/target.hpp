// What the end effector must reach at one target (docs/spec.md, "Targets"):
//   pose      position and orientation: e = [p_T - p_E; w log(R_T R_E^T)]
//   position  position only:             e = [p_T - p_E; 0]
//   axis      position and the tool axis a_E = s R_E z (the direction the chain
//             grows in at its tip) along a_T, rotation about it free:
//             e = [p_T - p_E; w theta c / |c|], c = a_T - a_E, theta the angle
//             between a_E and a_T (written w g(|c|) c, g(x) = asin(x/2) / (x/2))
// w is the weight of radians against metres (the problem's; the paper's 1), so
// ||e|| = sqrt(||dp||^2 + (w theta)^2) for every kind. A Target converts from a
// pose, so a pose is a target of kind pose with w = 1.
#pragma once

#include <Eigen/Geometry>

namespace rdopt::model {

enum class TargetKind { kPose, kPosition, kAxis };

/// "pose", "position" or "axis": the kind as problem files and results write it.
constexpr const char* to_string(TargetKind k) {
  switch (k) {
    case TargetKind::kPose:
      return "pose";
    case TargetKind::kPosition:
      return "position";
    case TargetKind::kAxis:
      return "axis";
  }
  return "pose";
}

struct Target {
  Target() = default;
  Target(const Eigen::Isometry3d& pose) : X_WT(pose) {}  // NOLINT: a pose is a target

  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();  ///< pose (position kind: its translation)
  TargetKind kind = TargetKind::kPose;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< axis kind: the tool axis wanted, unit, world
  double angle_weight = 1.0;                        ///< w: radians against metres
};

}  // namespace rdopt::model
