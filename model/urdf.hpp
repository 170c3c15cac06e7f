// Exports of a chain for simulators and planners (text only; no XML library in
// the model). All three render robot_model(), so they name the same links and
// joints (model/robot_model.hpp has the layout, the shapes and the masses).
//   URDF  links with visual, collision and inertial, coloured by module type
//   MJCF  MuJoCo's format: one body per URDF link, hinge and slide joints, one
//         keyframe per named state
//   SRDF  MoveIt's semantic description: the chain as one group, a group_state
//         per named state, adjacent links' collisions disabled
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/model/obstacle.hpp"
#include "rdopt/model/robot_model.hpp"

namespace rdopt::model {

struct ExportOptions {
  std::string robot_name = "rdopt_robot";  ///< any text; written XML-escaped
  RobotOptions robot;
  /// The MJCF's gravity (world frame, m/s^2): the problem's.
  Eigen::Vector3d gravity = standard_gravity();
  /// The problem's workcell: with one, the MJCF has the obstacles as static
  /// geoms and the links as collision capsules, the URDF capsules as
  /// collision (docs/spec.md, "Obstacles").
  Workcell workcell;
};

/// A joint vector with a name, e.g. the one that reaches a target.
struct NamedState {
  std::string name;
  Eigen::VectorXd q;
};

std::string to_urdf(const Chain& chain, const ExportOptions& options = {});

/// The workcell's obstacles as a URDF world for ROS tools (docs/spec.md,
/// "Obstacles"): a link `world` and a link per obstacle, named as it is,
/// fixed to it at the obstacle's pose, its shape as visual and collision.
/// URDF has no capsule and no half-space: a capsule is its cylinder and a
/// sphere at either end, a plane a box 10 m square and 1 m deep under it.
/// A mesh obstacle i refers to mesh_files[i] (its file, written by to_stl).
std::string to_workcell_urdf(const Workcell& workcell, const std::string& name,
                             const std::vector<std::string>& mesh_files);

/// A mesh obstacle's triangles as binary STL (float32, as MuJoCo and ROS's
/// mesh loaders read it), in its own frame (the frame the workcell URDF
/// places it at).
std::string to_stl(const Obstacle& mesh);

/// The MJCF of the chain; every state becomes a keyframe (its q must have
/// num_joints() entries; a chain without joints has none). Robot geoms collide with the user's objects, not
/// with each other.
std::string to_mjcf(const Chain& chain, const std::vector<NamedState>& states = {}, const ExportOptions& options = {});

/// The SRDF for the URDF of the same chain and options: group `group` is the
/// chain from base_link to ee_link; each state is a group_state.
std::string to_srdf(const Chain& chain, const std::vector<NamedState>& states, const ExportOptions& options = {},
                    const std::string& group = "manipulator");

}  // namespace rdopt::model
