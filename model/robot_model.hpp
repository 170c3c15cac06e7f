// A chain as rigid bodies joined by joints: the one description that the URDF,
// MJCF and SRDF writers render, so the three files name and place the same
// links and joints.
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
//
// Geometry and mass. A link with extent is a solid cylinder from its frame to
// the next joint; after a prismatic joint, the sliding rod reaching back by the
// joint's range. A link of no extent that a joint moves (O's cross) is a joint
// housing: a solid sphere of the link radius, counted as 2 radii of link, so
// every moving body has a positive mass and inertia, as simulators require.
// A module's catalog mass (mass + mass_per_metre L) is spread over its links
// in proportion to their length; a module without one weighs `density` per
// metre of link. Each link's centre of mass is its middle, or where the
// module's link_com puts it along the link (a housing's: its centre).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/model/load.hpp"

namespace rdopt::model {

struct RobotOptions {
  double link_radius = 0.015;   ///< m
  double density = 2.0;         ///< kg per metre of link, for modules without a catalog mass
  double joint_effort = 10.0;   ///< N m (revolute) / N (prismatic) limit of a joint whose step gives none
  double joint_velocity = 2.0;  ///< rad/s (revolute) / m/s (prismatic) limit
  /// What the tool frame carries: a body "payload" on ee_link, its mass at
  /// the offset (a ball of half the link radius, so simulators see an inertia).
  std::optional<Payload> payload = std::nullopt;
  /// Throws std::invalid_argument unless every value is positive and finite
  /// (a payload's mass non-negative, its offset finite).
  void validate() const;
};

struct RobotBody {
  enum class Joint { kFixed, kRevolute, kPrismatic };
  enum class Shape { kNone, kCylinder, kSphere };

  std::string name;        ///< the URDF link's
  int parent = -1;         ///< index of the parent body; -1 for base_link
  std::string joint_name;  ///< the joint from the parent (empty for base_link)
  Joint joint = Joint::kFixed;
  Eigen::Isometry3d X_PB = Eigen::Isometry3d::Identity();  ///< this frame in the parent's: the joint's origin
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< the joint's unit axis, in this frame
  Interval limits{0.0, 0.0};                               ///< the joint's range
  double effort = 0.0;  ///< the joint's limit, N m or N: its step's effort, else RobotOptions::joint_effort
  int q_index = -1;     ///< the joint's entry in q; -1 when fixed
  int module = -1;      ///< the module the body belongs to; -1 for base_link and ee_link
  int material = -1;    ///< index into RobotModel::materials (its module type's); -1 for base_link and ee_link

  Shape shape = Shape::kNone;
  Eigen::Vector3d segment = Eigen::Vector3d::Zero();  ///< cylinder: from the frame origin to this point
  double radius = 0.0;                                ///< m
  double mass = 0.0;                                  ///< kg
  /// A cylinder's centre of mass: this fraction of the segment from the
  /// frame (its module's link_com; 0.5: uniform).
  double com_fraction = 0.5;

  /// How the body moves with the lengths (static_torque_length_jacobian):
  /// X_PB's translation changes by d_origin per metre of module
  /// origin_module's length (-1: it does not), segment by d_segment and mass
  /// by d_mass per metre of its own module's. Lengths translate, never turn.
  int origin_module = -1;
  Eigen::Vector3d d_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d d_segment = Eigen::Vector3d::Zero();
  double d_mass = 0.0;

  /// Centre of mass in this frame.
  Eigen::Vector3d com() const {
    return shape == Shape::kCylinder ? Eigen::Vector3d(com_fraction * segment) : Eigen::Vector3d::Zero();
  }
  /// Rotation from the principal axes of inertia to this frame (a cylinder's
  /// axis is the third).
  Eigen::Matrix3d principal_axes() const;
  /// Principal moments about the centre of mass, kg m^2 (a cylinder's: the
  /// uniform cylinder's about its middle, wherever link_com puts the centre).
  Eigen::Vector3d principal_inertia() const;
};

/// A module type's look: "rdopt_<type name>" in its colour.
struct RobotMaterial {
  std::string name;
  std::string colour;  ///< "#rrggbb"
};

struct RobotModel {
  /// base_link first, every body after its parent (a serial chain: each the
  /// previous body's child), ee_link last but for the payload after it.
  std::vector<RobotBody> bodies;
  /// One per module type of the chain, in order of first use; the payload's last.
  std::vector<RobotMaterial> materials;

  /// The body's index by name; -1 if none.
  int find(const std::string& name) const;
  /// Each body's frame in the world at q (num_joints entries).
  std::vector<Eigen::Isometry3d> body_poses(const Eigen::VectorXd& q) const;
};

/// Throws std::invalid_argument for invalid options.
RobotModel robot_model(const Chain& chain, const RobotOptions& options = {});

/// A link of the mass model as a collision capsule (docs/spec.md,
/// "Obstacles"): a cylinder body's segment from its frame to `end` grown by
/// its radius, a joint housing a sphere (end zero). Obstacles must clear its
/// first `obstacle_part` of the segment (1: all; less within tool_contact
/// metres of E, 0: none); other links all of it.
struct LinkCapsule {
  int body = 0;  ///< index into RobotModel::bodies
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  double radius = 0;
  double obstacle_part = 1;
};

/// The robot's links with a shape, in chain order, the last tool_contact
/// metres of segment before E exempt from obstacles.
std::vector<LinkCapsule> link_capsules(const RobotModel& robot, double tool_contact = 0);

/// Whether links i < j of link_capsules are neighbours, which need not clear
/// each other: at most one joint between them along the chain (rigidly
/// joined, or across one joint; a slide's rod telescopes into the links
/// before it), or joined through a joint housing.
bool neighbour_links(const RobotModel& robot, const std::vector<LinkCapsule>& links, std::size_t i, std::size_t j);

/// The colour of a module type in pictures and exports: the catalog's, or a
/// palette's by type index ("#888888" for modules without joints).
std::string module_colour(const Catalog& catalog, ModuleType type);

}  // namespace rdopt::model
