#include "rdopt/model/obstacle.hpp"

#include <cmath>
#include <map>

namespace rdopt::model {

namespace {

// Builds a SurfaceMesh from points in the obstacle's frame.
class MeshBuilder {
 public:
  explicit MeshBuilder(const Eigen::Isometry3d& X_WO) : X_WO_(X_WO) {}
  int vertex(const Eigen::Vector3d& p_O) {
    mesh_.vertices.push_back(X_WO_ * p_O);
    return static_cast<int>(mesh_.vertices.size()) - 1;
  }
  void triangle(int a, int b, int c) { mesh_.triangles.push_back({a, b, c}); }
  // a, b, c, d counter-clockwise seen from outside.
  void quad(int a, int b, int c, int d) { triangle(a, b, c), triangle(a, c, d); }
  SurfaceMesh take(bool closed) {
    mesh_.closed = closed;
    return std::move(mesh_);
  }

 private:
  Eigen::Isometry3d X_WO_;
  SurfaceMesh mesh_;
};

SurfaceMesh box(const Obstacle& o) {
  MeshBuilder b(o.X_WO);
  const Eigen::Vector3d h = 0.5 * o.size;
  int v[8];  // corner k has x, y, z signs from bits 0, 1, 2
  for (int k = 0; k < 8; ++k) {
    v[k] = b.vertex({(k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(), (k & 4 ? 1 : -1) * h.z()});
  }
  b.quad(v[0], v[2], v[3], v[1]);  // -z
  b.quad(v[4], v[5], v[7], v[6]);  // +z
  b.quad(v[0], v[1], v[5], v[4]);  // -y
  b.quad(v[2], v[6], v[7], v[3]);  // +y
  b.quad(v[0], v[4], v[6], v[2]);  // -x
  b.quad(v[1], v[3], v[7], v[5]);  // +x
  return b.take(true);
}

// A solid of revolution about z: rings of (radius, z) from the bottom up,
// `n` points each; a ring of radius 0 is a pole.
SurfaceMesh revolution(const Eigen::Isometry3d& X_WO, const std::vector<std::pair<double, double>>& rings, int n) {
  MeshBuilder b(X_WO);
  std::vector<std::vector<int>> index;
  for (const auto& [r, z] : rings) {
    std::vector<int> ring;
    for (int k = 0; k < (r > 0 ? n : 1); ++k) {
      const double a = 2 * M_PI * k / n;
      ring.push_back(b.vertex({r * std::cos(a), r * std::sin(a), z}));
    }
    index.push_back(std::move(ring));
  }
  for (std::size_t i = 0; i + 1 < index.size(); ++i) {
    const std::vector<int>&lo = index[i], &hi = index[i + 1];
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      if (lo.size() == 1) {
        b.triangle(lo[0], hi[k1], hi[k]);
      } else if (hi.size() == 1) {
        b.triangle(lo[k], lo[k1], hi[0]);
      } else {
        b.quad(lo[k], lo[k1], hi[k1], hi[k]);
      }
    }
  }
  return b.take(true);
}

// A hemisphere's rings of radius r about z0, from its equator towards the
// pole on the side `sign` (+1 up), `n` / 4 rings; the pole excluded.
std::vector<std::pair<double, double>> cap(double r, double z0, int sign, int n) {
  std::vector<std::pair<double, double>> rings;
  const int steps = std::max(2, n / 4);
  for (int i = 1; i < steps; ++i) {
    const double a = 0.5 * M_PI * i / steps;
    rings.emplace_back(r * std::cos(a), z0 + sign * r * std::sin(a));
  }
  return rings;
}

SurfaceMesh plane(const Obstacle& o, const Eigen::Vector3d& centre, double half) {
  const Eigen::Vector3d n = o.normal.normalized();
  const Eigen::Vector3d c = centre - (n.dot(centre) - o.offset) * n;
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  MeshBuilder b(Eigen::Isometry3d::Identity());
  const int p0 = b.vertex(c - half * u - half * v), p1 = b.vertex(c + half * u - half * v);
  const int p2 = b.vertex(c + half * u + half * v), p3 = b.vertex(c - half * u + half * v);
  b.quad(p0, p1, p2, p3);  // u x v = n: counter-clockwise seen from the free side
  return b.take(false);
}

SurfaceMesh mesh(const Obstacle& o) {
  MeshBuilder b(o.X_WO);
  for (const Eigen::Vector3d& p : o.vertices) b.vertex(p);
  for (const auto& t : o.triangles) b.triangle(t[0], t[1], t[2]);
  return b.take(false);
}

}  // namespace

std::vector<int> same_position(const std::vector<Eigen::Vector3d>& vertices) {
  std::map<std::array<double, 3>, int> first;
  std::vector<int> out(vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const Eigen::Vector3d& p = vertices[v];
    out[v] = first.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(v)).first->second;
  }
  return out;
}

SurfaceMesh surface_mesh(const Obstacle& o, const Eigen::Vector3d& plane_centre, double plane_half, int segments) {
  const int n = std::max(8, segments);
  const double r = o.radius, h = 0.5 * o.length;
  switch (o.shape) {
    case Obstacle::Shape::kBox:
      return box(o);
    case Obstacle::Shape::kCylinder:
      return revolution(o.X_WO, {{0.0, -h}, {r, -h}, {r, h}, {0.0, h}}, n);
    case Obstacle::Shape::kSphere: {
      std::vector<std::pair<double, double>> rings{{0.0, -r}};
      for (int i = 1; i < n / 2; ++i) {
        const double a = -0.5 * M_PI + M_PI * i / (n / 2);
        rings.emplace_back(r * std::cos(a), r * std::sin(a));
      }
      rings.emplace_back(0.0, r);
      return revolution(o.X_WO, rings, n);
    }
    case Obstacle::Shape::kCapsule: {
      std::vector<std::pair<double, double>> lower = cap(r, -h, -1, n), rings{{0.0, -h - r}};
      rings.insert(rings.end(), lower.rbegin(), lower.rend());
      rings.emplace_back(r, -h);
      rings.emplace_back(r, h);
      for (const auto& ring : cap(r, h, 1, n)) rings.push_back(ring);
      rings.emplace_back(0.0, h + r);
      return revolution(o.X_WO, rings, n);
    }
    case Obstacle::Shape::kPlane:
      return plane(o, plane_centre, plane_half);
    case Obstacle::Shape::kMesh:
      return mesh(o);
  }
  return {};
}

}  // namespace rdopt::model
