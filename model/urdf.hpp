// URDF export of a chain (text only; no URDF library in the model).
//
// Layout, with i the 1-based module index and s the chain-axis sign:
//   base_link                       the root frame (world), no geometry
//   root_joint (fixed)              origin X_WB
//   R/P/Y: mi_proximal --mi_joint (revolute about x/y/z, at s*L/2)--> mi_distal
//   O:     mi_proximal --mi_joint1 (x)--> mi_cross --mi_joint2 (y)--> mi_distal
//          (mi_cross is massless and of zero length)
//   S:     mi_base --mi_joint (prismatic along s*z at s*L, limits [0, L])--> mi_slider
//   F:     mi_link
//   mi_to_m(i+1) (fixed)            from the tip of module i to the next module
//   ee_joint (fixed) -> ee_link     the end-effector frame E
// Every link with geometry has a cylinder visual (its length, the given
// radius) and the inertial of a solid cylinder of linear density `density`.
#pragma once

#include <string>

#include "model/chain.hpp"

namespace rdopt::model {

struct UrdfOptions {
  std::string robot_name = "rdopt_robot";  ///< any text; written XML-escaped
  double link_radius = 0.015;  ///< m
  double density = 2.0;        ///< kg per metre of link
  double joint_effort = 10.0;  ///< N m (revolute) / N (prismatic) limit
  double joint_velocity = 2.0; ///< rad/s (revolute) / m/s (prismatic) limit
};

std::string to_urdf(const Chain& chain, const UrdfOptions& options = {});

}  // namespace rdopt::model
