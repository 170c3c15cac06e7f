// model::surface_mesh: the drawn surface of every obstacle shape. Checked by
// what a faceted surface must satisfy: vertices on the exact surface, every
// edge shared by two faces in opposite directions (closed and consistently
// oriented), normals pointing out, and enclosed volumes against closed forms
// (a box's exactly, a cylinder's as its inscribed prism's).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "rdopt/model/obstacle.hpp"

namespace rdopt::model {
namespace {

Eigen::Isometry3d placed() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()));
  X.translation() = Eigen::Vector3d(0.3, -0.2, 0.45);
  return X;
}

Obstacle placed_shape(Obstacle::Shape shape) {
  Obstacle o;
  o.name = model::shape_name(shape);
  o.shape = shape;
  o.X_WO = placed();
  return o;
}

Eigen::Vector3d normal(const SurfaceMesh& m, const std::array<int, 3>& t) {
  return (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
}

// Sum of the signed tetrahedra from the origin: the enclosed volume of a
// closed outward-oriented surface.
double volume(const SurfaceMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

// Every directed edge once, and its reverse once.
void expect_closed(const SurfaceMesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, count] : edges) {
    EXPECT_EQ(count, 1) << e.first << "->" << e.second;
    EXPECT_EQ(edges.count({e.second, e.first}), 1u) << e.first << "->" << e.second << " has no twin";
  }
}

void expect_outward(const SurfaceMesh& m, const Eigen::Vector3d& centre) {
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
    EXPECT_GT(normal(m, t).dot(c - centre), 0.0);
  }
}

TEST(SurfaceMesh, BoxIsItsSixFacesOutwardWithTheExactVolume) {
  Obstacle box = placed_shape(Obstacle::Shape::kBox);
  box.size = {0.4, 0.1, 0.25};
  const SurfaceMesh m = surface_mesh(box);
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(m.closed);
  expect_closed(m);
  expect_outward(m, box.X_WO.translation());
  EXPECT_NEAR(volume(m), 0.4 * 0.1 * 0.25, 1e-15);
  for (const Eigen::Vector3d& p : m.vertices) {
    const Eigen::Vector3d local = (box.X_WO.inverse() * p).cwiseAbs();
    EXPECT_NEAR((local - 0.5 * box.size).norm(), 0.0, 1e-15);  // a corner
  }
}

TEST(SurfaceMesh, CylinderIsTheInscribedPrism) {
  Obstacle c = placed_shape(Obstacle::Shape::kCylinder);
  c.radius = 0.05, c.length = 0.6;
  const int n = 24;
  const SurfaceMesh m = surface_mesh(c, Eigen::Vector3d::Zero(), 1.0, n);
  expect_closed(m);
  expect_outward(m, c.X_WO.translation());
  EXPECT_NEAR(volume(m), 0.5 * n * c.radius * c.radius * std::sin(2 * M_PI / n) * c.length, 1e-15);
  for (const Eigen::Vector3d& p : m.vertices) {
    const Eigen::Vector3d local = c.X_WO.inverse() * p;
    EXPECT_NEAR(std::abs(local.z()), 0.3, 1e-15);  // on a cap's plane
    const double rho = local.head<2>().norm();
    EXPECT_TRUE(rho < 1e-15 || std::abs(rho - c.radius) < 1e-15) << rho;
  }
}

TEST(SurfaceMesh, SphereAndCapsuleVerticesLieOnTheirSurfaces) {
  Obstacle s = placed_shape(Obstacle::Shape::kSphere);
  s.radius = 0.1;
  const SurfaceMesh ms = surface_mesh(s);
  expect_closed(ms);
  expect_outward(ms, s.X_WO.translation());
  for (const Eigen::Vector3d& p : ms.vertices) EXPECT_NEAR((p - s.X_WO.translation()).norm(), 0.1, 1e-15);
  // An inscribed polyhedron: a little less than the ball.
  const double ball = 4.0 / 3.0 * M_PI * 1e-3;
  EXPECT_LT(volume(ms), ball);
  EXPECT_GT(volume(ms), 0.95 * ball);

  Obstacle c = placed_shape(Obstacle::Shape::kCapsule);
  c.radius = 0.02, c.length = 0.8;
  const SurfaceMesh mc = surface_mesh(c);
  expect_closed(mc);
  expect_outward(mc, c.X_WO.translation());
  for (const Eigen::Vector3d& p : mc.vertices) {
    const Eigen::Vector3d local = c.X_WO.inverse() * p;
    const Eigen::Vector3d axis(0, 0, std::clamp(local.z(), -0.4, 0.4));
    EXPECT_NEAR((local - axis).norm(), 0.02, 1e-15);
  }
  const double solid = M_PI * 4e-4 * 0.8 + 4.0 / 3.0 * M_PI * 8e-6;
  EXPECT_LT(volume(mc), solid);
  EXPECT_GT(volume(mc), 0.95 * solid);
}

TEST(SurfaceMesh, PlaneIsASquareOnItFacingTheFreeSide) {
  Obstacle p = placed_shape(Obstacle::Shape::kPlane);
  p.X_WO = Eigen::Isometry3d::Identity();
  p.normal = Eigen::Vector3d(0, 0.6, 0.8), p.offset = -0.1;
  const Eigen::Vector3d centre(0.5, 0.4, 0.3);
  const SurfaceMesh m = surface_mesh(p, centre, 0.75);
  EXPECT_FALSE(m.closed);
  ASSERT_EQ(m.triangles.size(), 2u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : m.vertices) {
    EXPECT_NEAR(p.normal.dot(v), p.offset, 1e-15);
    mean += v / 4.0;
  }
  // Its middle: the plane's point nearest the centre (offset - n.c along n).
  EXPECT_NEAR((mean - (centre + (p.offset - p.normal.dot(centre)) * p.normal)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.vertices[0] - m.vertices[2]).norm(), 1.5 * std::sqrt(2.0), 1e-15);
  for (const auto& t : m.triangles) EXPECT_NEAR(normal(m, t).normalized().dot(p.normal), 1.0, 1e-15);
}

TEST(SurfaceMesh, MeshIsItsTrianglesPlacedInTheWorld) {
  Obstacle o = placed_shape(Obstacle::Shape::kMesh);
  o.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  o.triangles = {{0, 1, 2}};
  const SurfaceMesh m = surface_mesh(o);
  EXPECT_FALSE(m.closed);
  ASSERT_EQ(m.vertices.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR((m.vertices[k] - o.X_WO * o.vertices[k]).norm(), 0.0, 1e-15);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
}

// An STL's repeated vertices: each names the first at its position.
TEST(SamePosition, NamesTheFirstVertexAtEachPoint) {
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 0, 1e-12}};
  EXPECT_EQ(same_position(v), (std::vector<int>{0, 1, 0, 3, 1, 5}));
}

}  // namespace
}  // namespace rdopt::model
