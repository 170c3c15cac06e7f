// A joint module: its length variable, its geometry as steps from the proximal
// to the distal end, and its design cost (docs/spec.md, "Module catalogs").
//
// A module's frame starts at its proximal end with the orientation of the
// previous module's distal frame. The link axis is s*z, s = +1 or -1 from the
// chain axis. Steps act in order on the current frame:
//   translate f      move by f*L along the link axis
//   offset v         move by the constant v (metres): x and y along the frame's
//                    x and y, z along the link axis
//   rotate R         turn the frame by the constant rotation R
//   revolute a, r    a joint turning the frame about the unit axis a (frame
//                    coordinates), q in the range r (radians)
//   prismatic a, r   a joint moving the frame by q along the unit axis a (x, y,
//                    z as for offset); q in r, or in r*L when proportional
// A joint step may give its actuator's limit, its effort: N m about a
// revolute axis, N along a prismatic one (none: unlimited).
// The paper's modules (problems/modules/paper.yaml):
//   R  translate 1/2, revolute x, translate 1/2     P, Y: about y, z
//   O  translate 1/2, revolute x, revolute y, translate 1/2
//   S  translate 1, prismatic z in [0, 1]*L         F  translate 1
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace rdopt::model {

/// Closed interval [lower, upper].
struct Interval {
  double lower;
  double upper;
  constexpr bool contains(double x) const { return x >= lower && x <= upper; }
};

struct Step {
  enum class Kind { kTranslate, kOffset, kRotate, kRevolute, kPrismatic };
  Kind kind = Kind::kTranslate;
  double fraction = 0.0;                                   ///< translate: of L
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();        ///< offset (m); a joint's unit axis
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< rotate
  Interval range{0.0, 0.0};                                ///< a joint's range
  bool proportional = false;                               ///< prismatic: range times L
  std::optional<double> effort = std::nullopt;             ///< a joint's limit: N m or N; none: unlimited

  bool is_joint() const { return kind == Kind::kRevolute || kind == Kind::kPrismatic; }
  /// 0, 1, 2 if `vector` is +x, +y, +z exactly; -1 otherwise.
  int aligned_axis() const;
};

struct ModuleSpec {
  std::string name;           ///< "R", "servo", ...: no blanks or commas
  std::string description;    ///< "roll", ...
  Interval length{0.1, 0.5};  ///< bounds of L, metres (equal: a fixed length)
  std::vector<Step> steps;
  double joint_cost = 1.0;   ///< E_design per joint variable
  double length_cost = 1.0;  ///< E_design per metre of L
  double mass = 0.0;         ///< kg, URDF inertials
  double mass_per_metre = 0.0;
  /// Where along each of its links (dof() + 1 of them, in order) the
  /// module's mass on that link is centred, as a fraction of the link from
  /// its proximal end; empty: 0.5 each (the even spread).
  std::vector<double> link_com;
  std::string colour;  ///< "#rrggbb" for pictures; empty: a palette's
  /// Its links' radius, m: the exported cylinders' and the capsules that
  /// keep clear of obstacles (docs/spec.md, "Obstacles"); none:
  /// RobotOptions::link_radius.
  std::optional<double> radius;

  /// Number of joint variables.
  int dof() const { return dof_; }
  /// The joint steps in order (indices into steps).
  const std::vector<int>& joint_steps() const { return joint_steps_; }
  /// Range of joint k at length L.
  Interval joint_range(int k, double L) const;
  bool is_revolute(int k) const { return steps[joint_steps_[k]].kind == Step::Kind::kRevolute; }
  /// True if joint k is prismatic with a range proportional to L.
  bool is_proportional(int k) const { return steps[joint_steps_[k]].proportional; }
  /// Throws std::invalid_argument ("module 'X': what is wrong") unless the
  /// module is well-formed; then caches dof() and joint_steps().
  void validate();

 private:
  int dof_ = 0;
  std::vector<int> joint_steps_;
};

}  // namespace rdopt::model
