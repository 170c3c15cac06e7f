// Internal to the clearances (clearances.cpp): the workcell's solids as FCL
// holds them and the signed distance of a link capsule to one of them or to
// another link, with its derivatives in the capsules' segment ends. A
// convex primitive or another link is measured exactly here, apart or
// overlapping: the least of the point's signed distance along the segment
// (convex in the point), by golden section, its gradient from the nearest
// point by the envelope theorem. FCL's GJK measures a capsule's distance to
// a mesh part. FCL 0.7's penetration (EPA) aborts on an assertion in aligned
// capsule-box cases and its distance to a half-space crashes; its GJK to a
// box took a third of a workcell solve (bench/notebook/experiments.md), and
// verify (solver/front/verify.cpp) checks every design with FCL apart from
// this code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "rdopt/model/obstacle.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}  // namespace fcl

namespace rdopt::solver {

// One obstacle as FCL holds it, with what the exact measures need: a
// primitive's dimensions, a plane's normal and offset (FCL 0.7's distance to
// a half-space crashes), a mesh's triangles and whether they close a solid.
struct ObstacleShape {
  std::string name;
  model::Obstacle::Shape shape = model::Obstacle::Shape::kBox;
  std::shared_ptr<fcl::CollisionGeometry<double>> geometry;  // null for a plane
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_OW = Eigen::Isometry3d::Identity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // its bounding sphere
  double bound = 0;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();     // a box's half edges
  double radius = 0, half_length = 0;                 // a sphere's, cylinder's, capsule's
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // a plane's
  double offset = 0;
  std::vector<Eigen::Vector3d> vertices;  // a mesh's, in the world
  std::vector<std::array<int, 3>> triangles;
  bool closed = false;      // every edge of the mesh shared by two triangles
  Eigen::AlignedBox3d box;  // a mesh's, in its frame
};

class ObstacleGeometry {
 public:
  std::vector<ObstacleShape> shapes;
};

/// A link capsule: its segment in the world and its radius.
struct WorldSegment {
  Eigen::Vector3d A, B;
  double radius;
  Eigen::Vector3d centre() const { return 0.5 * (A + B); }
  double bound() const { return 0.5 * (B - A).norm() + radius; }
  Eigen::Vector3d at(double t) const { return A + t * (B - A); }
};

/// The obstacle as the distances take it: a primitive as one shape; a mesh
/// as one shape per part, its vertices one where their positions are, a
/// face that two solids share dropped (inside their union), its triangles
/// joined across the edges that two triangles share (an edge of four, where
/// two solids touch along it, joins none): a box of a cell's walls is its
/// own closed solid with its own bounding box, and a link far from it costs
/// no distance query.
std::vector<ObstacleShape> shapes_of(const model::Obstacle& o);

/// A lower bound on the capsule's distance to the obstacle, cheap: a
/// primitive's distance to the segment's middle less half the segment and
/// the radius; a mesh part's, the distance between its bounding box and the
/// capsule's (in the mesh's frame).
double distance_bound(const WorldSegment& s, const ObstacleShape& o);

/// Whether the obstacle holds world point p: inside its solid, below its
/// plane, inside its mesh if closed (a mesh that closes no solid holds none).
bool holds_point(const ObstacleShape& o, const Eigen::Vector3d& p);

/// The signed distance of a capsule to an obstacle, and its derivatives in
/// the segment's ends (gA, gB).
double obstacle_distance(const WorldSegment& s, const ObstacleShape& o, Eigen::Vector3d& gA, Eigen::Vector3d& gB);

/// The signed distance of two capsules, and its derivatives in the ends of
/// the first (g[0], g[1]) and of the second (g[2], g[3]).
double link_distance(const WorldSegment& s1, const WorldSegment& s2, Eigen::Vector3d g[4]);

}  // namespace rdopt::solver
