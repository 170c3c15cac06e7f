// What a design must keep clear of besides itself: the workcell's solids
// (docs/spec.md, "Obstacles"). Each is a shape in its own frame placed in the
// world; a design's links are capsules of their module's radius. No
// obstacles and no self-collision: the problem of the paper.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace rdopt::model {

struct Obstacle {
  enum class Shape { kBox, kCylinder, kSphere, kCapsule, kPlane, kMesh };

  std::string name;
  Shape shape = Shape::kBox;
  /// Its frame in the world: a box, a sphere, a mesh are centred on (a
  /// mesh's vertices are in) this frame; a cylinder's and a capsule's axis is
  /// its z. A plane's is the identity (normal and offset give it).
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full edge lengths, m
  double radius = 0.0;                             ///< cylinder, sphere, capsule, m
  double length = 0.0;  ///< cylinder, capsule: along z (a capsule's between its caps' centres)
  /// plane: the solid half-space {x : normal . x <= offset} (normal unit, world frame).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  /// mesh: its triangles, vertices in its frame, as the file gives them.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::string file;  ///< mesh: the file as the problem names it
};

/// "box", "cylinder", "sphere", "capsule", "plane", "mesh".
inline const char* shape_name(Obstacle::Shape shape) {
  constexpr const char* names[] = {"box", "cylinder", "sphere", "capsule", "plane", "mesh"};
  return names[static_cast<int>(shape)];
}

/// What keeps a design clear of the workcell and of itself (docs/spec.md,
/// "Obstacles"): the solids, the least distance every link capsule keeps from
/// them (and, with self_collision, from the links that are not its
/// neighbours).
struct Workcell {
  std::vector<Obstacle> obstacles;
  double clearance = 0.0;  ///< m
  bool self_collision = false;
  /// The last this many metres of the chain before the tool frame E may
  /// touch an obstacle (a tool placing a part on a surface); 0: none.
  double tool_contact = 0.0;
  /// No obstacle and no self-collision: the kinematic problem.
  bool empty() const { return obstacles.empty() && !self_collision; }
};

/// For each vertex, the first vertex at the same position (an STL repeats
/// a vertex in every triangle that has it): one index per point.
std::vector<int> same_position(const std::vector<Eigen::Vector3d>& vertices);

/// An obstacle's surface as world-frame triangles, for drawing (the
/// report's 3-D view, the pictures): counter-clockwise seen from outside.
/// Curved shapes are faceted, `segments` facets around; a plane is the
/// square of half-size `plane_half` about the point of it nearest
/// `plane_centre` (a drawing shows the part of the half-space in view).
struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  bool closed = true;  ///< false: a plane's square or a mesh (drawn from both sides)
};
SurfaceMesh surface_mesh(const Obstacle& obstacle, const Eigen::Vector3d& plane_centre = Eigen::Vector3d::Zero(),
                         double plane_half = 1.0, int segments = 24);

}  // namespace rdopt::model
