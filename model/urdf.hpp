// URDF export of a chain (text only; no URDF library in the model).
//
// Layout, with i the 1-based module index and s the chain-axis sign:
//   base_link                       the root frame (world), no geometry
//   root_joint (fixed)              origin X_WB
//   per module, its links joined by its joints in the order of its steps:
//     links  mi_proximal (mi_base before a prismatic joint), mi_cross (mi_cross1,
//            ... for more) between two joints, mi_distal (mi_slider after a
//            prismatic joint); mi_link for a module without joints
//     joints mi_joint (mi_joint1, mi_joint2, ... for more), at the fixed
//            transform the steps before it give, axis and limits from its step
//   the paper's R/P/Y: mi_proximal --mi_joint (about x/y/z, at s*L/2)--> mi_distal;
//   O: mi_proximal --mi_joint1 (x)--> mi_cross --mi_joint2 (y)--> mi_distal;
//   S: mi_base --mi_joint (along s*z at s*L, limits [0, L])--> mi_slider; F: mi_link
//   mi_to_m(i+1) (fixed)            from the tip of module i to the next module
//   ee_joint (fixed) -> ee_link     the end-effector frame E
// Every link with extent has a cylinder visual (from its frame to the next
// joint, the given radius; after a prismatic joint, the sliding rod reaching
// back by the joint's range) and the inertial of a solid cylinder: of linear
// density `density`, or of the module's catalog mass spread over its links.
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
