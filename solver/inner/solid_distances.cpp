#include "rdopt/solver/inner/solid_distances.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace rdopt::solver {

namespace {

using Shape = model::Obstacle::Shape;

bool closed_surface(const std::vector<std::array<int, 3>>& triangles) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
  }
  return std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
}

// A mesh's parts (shapes_of): its vertices merged by position, a face two
// solids share dropped (both its triangles), the others joined across
// edges of exactly two triangles.
std::vector<model::Obstacle> mesh_parts(const model::Obstacle& o) {
  const std::vector<int> merged = model::same_position(o.vertices);
  std::vector<std::array<int, 3>> tri(o.triangles.size());
  std::map<std::array<int, 3>, std::vector<int>> faces;  // by their sorted vertices
  for (std::size_t t = 0; t < o.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) tri[t][k] = merged[o.triangles[t][k]];
    std::array<int, 3> key = tri[t];
    std::sort(key.begin(), key.end());
    faces[key].push_back(static_cast<int>(t));
  }
  // Two solids sharing a face: its two triangles are inside their union, dropped.
  std::vector<bool> kept(tri.size(), true);
  for (const auto& [key, at] : faces) {
    if (at.size() == 2) kept[at[0]] = kept[at[1]] = false;
  }
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (std::size_t t = 0; t < tri.size(); ++t) {
    if (!kept[t]) continue;
    for (int k = 0; k < 3; ++k) edges[std::minmax(tri[t][k], tri[t][(k + 1) % 3])].push_back(static_cast<int>(t));
  }
  std::vector<int> root(tri.size());
  for (std::size_t t = 0; t < tri.size(); ++t) root[t] = static_cast<int>(t);
  const auto find = [&](int t) {
    while (root[t] != t) t = root[t] = root[root[t]];
    return t;
  };
  for (const auto& [edge, at] : edges) {
    if (at.size() == 2) root[find(at[0])] = find(at[1]);
  }
  std::vector<model::Obstacle> out;       // in the order of their first triangles
  std::map<int, std::size_t> slot;        // a root's part
  std::vector<std::map<int, int>> local;  // a part's vertex of each merged one
  for (std::size_t t = 0; t < tri.size(); ++t) {
    if (!kept[t]) continue;
    const auto [at, fresh] = slot.emplace(find(static_cast<int>(t)), out.size());
    if (fresh) {
      out.emplace_back();
      out.back().name = o.name, out.back().shape = o.shape, out.back().X_WO = o.X_WO, out.back().file = o.file;
      local.emplace_back();
    }
    model::Obstacle& part = out[at->second];
    std::array<int, 3> face;
    for (int k = 0; k < 3; ++k) {
      const auto [it, added] = local[at->second].emplace(tri[t][k], static_cast<int>(part.vertices.size()));
      if (added) part.vertices.push_back(o.vertices[o.triangles[t][k]]);
      face[k] = it->second;
    }
    part.triangles.push_back(face);
  }
  return out;
}

// A primitive or one mesh part as FCL and the exact measures hold it.
ObstacleShape shape_of(const model::Obstacle& o) {
  ObstacleShape s;
  s.name = o.name;
  s.shape = o.shape;
  s.X_WO.matrix() = o.X_WO.matrix();
  s.X_OW = o.X_WO.inverse();
  s.centre = o.X_WO.translation();
  s.half = 0.5 * o.size;
  s.radius = o.radius;
  s.half_length = 0.5 * o.length;
  switch (o.shape) {
    case Shape::kBox:
      s.geometry = std::make_shared<fcl::Boxd>(o.size);
      s.bound = s.half.norm();
      break;
    case Shape::kCylinder:
      s.geometry = std::make_shared<fcl::Cylinderd>(o.radius, o.length);
      s.bound = std::hypot(o.radius, s.half_length);
      break;
    case Shape::kSphere:
      s.geometry = std::make_shared<fcl::Sphered>(o.radius);
      s.bound = o.radius;
      break;
    case Shape::kCapsule:
      s.geometry = std::make_shared<fcl::Capsuled>(o.radius, o.length);
      s.bound = o.radius + s.half_length;
      break;
    case Shape::kPlane:
      s.normal = o.normal;
      s.offset = o.offset;
      break;
    case Shape::kMesh: {
      auto mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> triangles;
      for (const auto& t : o.triangles) triangles.emplace_back(t[0], t[1], t[2]);
      mesh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(o.vertices.size()));
      mesh->addSubModel(o.vertices, triangles);
      mesh->endModel();
      Eigen::AlignedBox3d& box = s.box;
      for (const Eigen::Vector3d& v : o.vertices) box.extend(v);
      s.centre = o.X_WO * box.center();
      for (const Eigen::Vector3d& v : o.vertices) {
        s.bound = std::max(s.bound, (v - box.center()).norm());
        s.vertices.push_back(o.X_WO * v);
      }
      s.triangles = o.triangles;
      s.closed = closed_surface(o.triangles);
      s.geometry = std::move(mesh);
      break;
    }
  }
  return s;
}

}  // namespace

namespace {

// FCL's solid of a segment: a capsule along its z centred on its origin, or
// a sphere if the segment has no length.
std::pair<std::shared_ptr<fcl::CollisionGeometryd>, fcl::Transform3d> solid_of(const WorldSegment& s) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = s.centre();
  const Eigen::Vector3d axis = s.B - s.A;
  const double length = axis.norm();
  if (length < 1e-12) return {std::make_shared<fcl::Sphered>(s.radius), X};
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  return {std::make_shared<fcl::Capsuled>(s.radius, length), X};
}

// FCL's distance of two solids apart (GJK), with its witness points (on the
// first, on the second); 0 or less when they overlap. Overlaps are measured
// below: FCL 0.7's penetration (EPA) aborts on assertions in some aligned
// cases.
double fcl_distance(const fcl::CollisionGeometryd& g1, const fcl::Transform3d& X1, const fcl::CollisionGeometryd& g2,
                    const fcl::Transform3d& X2, Eigen::Vector3d* p1 = nullptr, Eigen::Vector3d* p2 = nullptr) {
  fcl::DistanceRequestd request(p1 != nullptr, false, 0.0, 0.0, 1e-12);
  fcl::DistanceResultd result;
  fcl::distance(&g1, X1, &g2, X2, request, result);
  if (p1 != nullptr) *p1 = result.nearest_points[0];
  if (p2 != nullptr) *p2 = result.nearest_points[1];
  return result.min_distance;
}

// The witness points with the first on the segment's capsule: FCL 0.7 gives
// a capsule's and a mesh's in the mesh's order.
void order_witnesses(const WorldSegment& s, Eigen::Vector3d& p1, Eigen::Vector3d& p2);

// The segment's parameter in [0, 1] of its point nearest p.
double parameter_of(const WorldSegment& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d axis = s.B - s.A;
  const double n2 = axis.squaredNorm();
  return n2 < 1e-24 ? 0.5 : std::clamp((p - s.A).dot(axis) / n2, 0.0, 1.0);
}

void order_witnesses(const WorldSegment& s, Eigen::Vector3d& p1, Eigen::Vector3d& p2) {
  if ((p2 - s.at(parameter_of(s, p2))).norm() < (p1 - s.at(parameter_of(s, p1))).norm()) std::swap(p1, p2);
}

// The signed distance of a point (obstacle frame) to a segment from -h to h
// along z, less r: a capsule's (r > 0) or the segment's own.
double capsule_point_distance(const Eigen::Vector3d& p, double h, double r) {
  return (p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -h, h))).norm() - r;
}

// The signed distance of a world point to a convex primitive (negative
// inside: minus the depth to its surface). Convex in the point.
double point_distance(const ObstacleShape& o, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = o.X_OW * p_W;
  switch (o.shape) {
    case Shape::kBox: {
      const Eigen::Vector3d d = p.cwiseAbs() - o.half;
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case Shape::kSphere:
      return p.norm() - o.radius;
    case Shape::kCylinder: {
      const Eigen::Vector2d d(p.head<2>().norm() - o.radius, std::abs(p.z()) - o.half_length);
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case Shape::kCapsule:
      return capsule_point_distance(p, o.half_length, o.radius);
    default:
      return 0;
  }
}

// The gradient of point_distance at a point p (obstacle frame) outside the
// primitive: the unit vector from its nearest surface point to p.
Eigen::Vector3d point_gradient(const ObstacleShape& o, const Eigen::Vector3d& p) {
  switch (o.shape) {
    case Shape::kBox:
      return (p - p.cwiseMax(-o.half).cwiseMin(o.half)).normalized();
    case Shape::kSphere:
      return p.normalized();
    case Shape::kCylinder: {
      const double rho = p.head<2>().norm(), s = std::min(1.0, o.radius / std::max(rho, 1e-300));
      return (p - Eigen::Vector3d(s * p.x(), s * p.y(), std::clamp(p.z(), -o.half_length, o.half_length))).normalized();
    }
    case Shape::kCapsule:
      return (p - Eigen::Vector3d(0, 0, std::clamp(p.z(), -o.half_length, o.half_length))).normalized();
    default:
      return Eigen::Vector3d::UnitZ();
  }
}

// The least of a convex function over the segment's parameter in [0, 1]
// (golden-section search to machine precision), and where.
template <class F>
double least_on_segment(const F& f, double& t) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = 0, b = 1, c = b - r * (b - a), d = a + r * (b - a), fc = f(c), fd = f(d);
  for (int i = 0; i < 80 && b - a > 1e-15; ++i) {
    if (fc <= fd) {
      b = d, d = c, fd = fc, c = b - r * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + r * (b - a), fd = f(d);
    }
  }
  const double candidates[] = {0.0, 1.0, 0.5 * (a + b)};
  double best = std::numeric_limits<double>::infinity();
  for (double x : candidates) {
    const double v = f(x);
    if (v < best) best = v, t = x;
  }
  return best;
}

// The signed distance of a segment's capsule to the obstacle where they
// touch or overlap: a primitive's by the least point distance along the
// segment (exact: the capsule is the segment grown by its radius); a mesh
// part's to its surface (FCL's distance to the bare segment), negated with
// the segment inside a closed mesh.
double overlap_distance(const WorldSegment& s, const ObstacleShape& o);

// Whether a point is inside a closed mesh: the parity of a ray's crossings.
bool inside_mesh(const ObstacleShape& o, const Eigen::Vector3d& p) {
  const Eigen::Vector3d dir = Eigen::Vector3d(0.5377, 0.3189, 0.7802).normalized();
  int crossings = 0;
  for (const auto& t : o.triangles) {
    const Eigen::Vector3d &v0 = o.vertices[t[0]], &v1 = o.vertices[t[1]], &v2 = o.vertices[t[2]];
    const Eigen::Vector3d e1 = v1 - v0, e2 = v2 - v0, h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d w = p - v0;
    const double u = w.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d qv = w.cross(e1);
    const double v = dir.dot(qv) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(qv) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

double overlap_distance(const WorldSegment& s, const ObstacleShape& o) {
  if (o.shape != Shape::kMesh) {
    double t;
    return least_on_segment([&](double x) { return point_distance(o, s.at(x)); }, t) - s.radius;
  }
  const auto [bare, X] = solid_of({s.A, s.B, 0.0});
  const double surface = std::max(0.0, fcl_distance(*bare, X, *o.geometry, o.X_WO));
  return (o.closed && inside_mesh(o, s.centre()) ? -surface : surface) - s.radius;
}

}  // namespace

// The distance of a segment's capsule to an obstacle, and its derivatives
// in the segment's ends (gA, gB).
double obstacle_distance(const WorldSegment& s, const ObstacleShape& o, Eigen::Vector3d& gA, Eigen::Vector3d& gB) {
  if (o.shape == Shape::kPlane) {  // min over the ends of n.x - offset, less the radius
    const double a = o.normal.dot(s.A), b = o.normal.dot(s.B);
    const double wa = a < b ? 1.0 : a > b ? 0.0 : 0.5;
    gA = wa * o.normal;
    gB = (1 - wa) * o.normal;
    return std::min(a, b) - o.offset - s.radius;
  }
  if (o.shape != Shape::kMesh) {
    // The segment's least point distance, smooth outside the solid: the
    // envelope (the nearest point moves with the segment) gives its gradient.
    double t;
    const double apart = least_on_segment([&](double x) { return point_distance(o, s.at(x)); }, t);
    if (apart > 1e-9) {
      const Eigen::Vector3d n = o.X_WO.linear() * point_gradient(o, o.X_OW * s.at(t));
      gA = (1 - t) * n;
      gB = t * n;
      return apart - s.radius;
    }
  } else {
    const auto [solid, X] = solid_of(s);
    Eigen::Vector3d p1, p2;
    const double apart = fcl_distance(*solid, X, *o.geometry, o.X_WO, &p1, &p2);
    order_witnesses(s, p1, p2);
    if (apart > 1e-9) {  // moving the link by h along the witness normal moves d by h
      const Eigen::Vector3d n = (p1 - p2).normalized();
      const double t = parameter_of(s, p1);
      gA = (1 - t) * n;
      gB = t * n;
      return apart;
    }
  }
  // Touching or overlapping (inside, the point distance has kinks at the
  // solid's medial planes): central differences in the ends.
  const double d = overlap_distance(s, o), h = 1e-7;
  for (int end = 0; end < 2; ++end) {
    Eigen::Vector3d& g = end == 0 ? gA : gB;
    for (int k = 0; k < 3; ++k) {
      WorldSegment plus = s, minus = s;
      (end == 0 ? plus.A : plus.B)[k] += h;
      (end == 0 ? minus.A : minus.B)[k] -= h;
      g[k] = (overlap_distance(plus, o) - overlap_distance(minus, o)) / (2 * h);
    }
  }
  return d;
}

namespace {

// The signed distance of two segments' capsules when they overlap: the
// segments' least distance less both radii (exact while the segments do
// not cross).
double capsules_overlap(const WorldSegment& s1, const WorldSegment& s2, double* t1 = nullptr) {
  double t;
  const double d = least_on_segment(
      [&](double x) {
        const Eigen::Vector3d p = s1.at(x);
        return (p - s2.at(parameter_of(s2, p))).norm();
      },
      t);
  if (t1 != nullptr) *t1 = t;
  return d - s1.radius - s2.radius;
}

}  // namespace

// The distance of two segments' capsules, and its derivatives in the ends
// of the first (g[0], g[1]) and of the second (g[2], g[3]).
double link_distance(const WorldSegment& s1, const WorldSegment& s2, Eigen::Vector3d g[4]) {
  double t1;
  const double d = capsules_overlap(s1, s2, &t1);
  const Eigen::Vector3d p1 = s1.at(t1);
  const double t2 = parameter_of(s2, p1);
  const Eigen::Vector3d p2 = s2.at(t2);
  if ((p1 - p2).norm() > 1e-9) {  // the segments apart: the envelope along their common normal
    const Eigen::Vector3d n = (p1 - p2).normalized();
    g[0] = (1 - t1) * n;
    g[1] = t1 * n;
    g[2] = -(1 - t2) * n;
    g[3] = -t2 * n;
    return d;
  }
  const double h = 1e-7;  // crossing segments: central differences
  for (int e = 0; e < 4; ++e) {
    for (int k = 0; k < 3; ++k) {
      WorldSegment a1 = s1, a2 = s2, b1 = s1, b2 = s2;
      (e == 0 ? a1.A : e == 1 ? a1.B : e == 2 ? a2.A : a2.B)[k] += h;
      (e == 0 ? b1.A : e == 1 ? b1.B : e == 2 ? b2.A : b2.B)[k] -= h;
      g[e][k] = (capsules_overlap(a1, a2) - capsules_overlap(b1, b2)) / (2 * h);
    }
  }
  return d;
}

std::vector<ObstacleShape> shapes_of(const model::Obstacle& o) {
  if (o.shape != Shape::kMesh) return {shape_of(o)};
  std::vector<ObstacleShape> out;
  for (const model::Obstacle& part : mesh_parts(o)) out.push_back(shape_of(part));
  return out;
}

bool holds_point(const ObstacleShape& o, const Eigen::Vector3d& p) {
  switch (o.shape) {
    case Shape::kPlane:
      return o.normal.dot(p) <= o.offset;
    case Shape::kMesh:
      return o.closed && inside_mesh(o, p);
    default:
      return point_distance(o, p) <= 0;
  }
}

double distance_bound(const WorldSegment& s, const ObstacleShape& o) {
  switch (o.shape) {
    case Shape::kPlane:
      return std::min(o.normal.dot(s.A), o.normal.dot(s.B)) - o.offset - s.radius;
    case Shape::kMesh: {  // between the boxes of the part and of the capsule, in the mesh's frame
      const Eigen::Vector3d a = o.X_OW * s.A, b = o.X_OW * s.B;
      const Eigen::Vector3d lo = a.cwiseMin(b).array() - s.radius, hi = a.cwiseMax(b).array() + s.radius;
      return (o.box.min() - hi).cwiseMax(lo - o.box.max()).cwiseMax(0.0).norm();
    }
    default:
      return point_distance(o, s.centre()) - s.bound();
  }
}

}  // namespace rdopt::solver
