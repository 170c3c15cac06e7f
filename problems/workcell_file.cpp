#include "rdopt/problems/workcell_file.hpp"

#include <cmath>
#include <map>

#include "rdopt/problems/mesh_file.hpp"

namespace rdopt::problems {

namespace {

using Shape = model::Obstacle::Shape;

const std::map<std::string, Shape>& shapes() {
  static const std::map<std::string, Shape> names = {{"box", Shape::kBox},       {"cylinder", Shape::kCylinder},
                                                     {"sphere", Shape::kSphere}, {"capsule", Shape::kCapsule},
                                                     {"plane", Shape::kPlane},   {"mesh", Shape::kMesh}};
  return names;
}

// The keys a shape takes besides name and shape (and the pose's position,
// rpy, quaternion, but for a plane).
std::vector<std::string> shape_keys(Shape s) {
  switch (s) {
    case Shape::kBox:
      return {"size"};
    case Shape::kCylinder:
    case Shape::kCapsule:
      return {"radius", "length"};
    case Shape::kSphere:
      return {"radius"};
    case Shape::kPlane:
      return {"normal", "offset"};
    case Shape::kMesh:
      return {"file", "scale"};
  }
  return {};
}

// A length of the shape: positive and at most 1e3 m.
double positive(const YamlReader& r, const YAML::Node& node, const std::string& key, const std::string& where) {
  const YAML::Node v = r.require(node, key, where);
  const double x = r.number(v, where + " " + key);
  if (!(x > 0 && x <= 1e3)) r.fail(v, where + " " + key + " must be positive (m, at most 1e3)");
  return x;
}

model::Obstacle obstacle(const YamlReader& r, const YAML::Node& node, std::size_t i, const MeshReader& read_mesh) {
  std::string where = "obstacle " + std::to_string(i + 1);
  if (!node.IsMap()) r.fail(node, where + " must be a mapping ({name: ..., shape: ..., ...})");
  model::Obstacle o;
  if (auto n = YamlReader::optional(node, "name"); n.IsDefined()) {
    o.name = r.text(n, where + " name");
    if (o.name.empty()) r.fail(n, where + " name is empty");
    where += " (" + o.name + ")";
  } else {
    o.name = "obstacle" + std::to_string(i + 1);
  }
  const YAML::Node shape = r.require(node, "shape", where);
  const std::string s = shape.IsScalar() ? shape.Scalar() : "";
  const auto it = shapes().find(s);
  if (it == shapes().end()) {
    r.fail(shape, where + " shape must be box, cylinder, sphere, capsule, plane or mesh, got '" + s + "'");
  }
  o.shape = it->second;
  std::vector<std::string> keys = shape_keys(o.shape);
  keys.insert(keys.begin(), {"name", "shape"});
  if (o.shape == Shape::kPlane) {
    r.check_keys(node, where, keys);
    const YAML::Node normal = r.require(node, "normal", where);
    o.normal = r.vector(normal, 3, where + " normal");
    if (o.normal.stableNorm() < 1e-9) r.fail(normal, where + " normal is zero");
    o.normal.stableNormalize();
    if (auto off = YamlReader::optional(node, "offset"); off.IsDefined()) {
      o.offset = r.number(off, where + " offset");
      if (std::abs(o.offset) > 1e6) r.fail(off, where + " offset must be within 1e6 m");
    }
    return o;
  }
  if (o.shape == Shape::kMesh && !YamlReader::optional(node, "position").IsDefined()) {
    keys.insert(keys.end(), {"rpy", "quaternion"});
    r.check_keys(node, where, keys);
    if (YamlReader::optional(node, "rpy").IsDefined() || YamlReader::optional(node, "quaternion").IsDefined()) {
      r.fail(node, where + " gives an orientation without a position");
    }
  } else {
    o.X_WO = r.pose(node, where, false, keys);
  }
  switch (o.shape) {
    case Shape::kBox: {
      const YAML::Node size = r.require(node, "size", where);
      o.size = r.vector(size, 3, where + " size");
      for (int k = 0; k < 3; ++k) {
        if (!(o.size[k] > 0 && o.size[k] <= 1e3)) r.fail(size, where + " size must be positive (m, at most 1e3)");
      }
      break;
    }
    case Shape::kCylinder:
    case Shape::kCapsule:
      o.radius = positive(r, node, "radius", where);
      o.length = positive(r, node, "length", where);
      break;
    case Shape::kSphere:
      o.radius = positive(r, node, "radius", where);
      break;
    case Shape::kMesh: {
      const YAML::Node file = r.require(node, "file", where);
      const auto [bytes, path] = read_mesh(file);
      o.file = file.Scalar();
      try {
        parse_mesh(bytes, path, o);
      } catch (const ProblemError& e) {
        r.fail(file, where + " file " + e.what());
      }
      if (auto sc = YamlReader::optional(node, "scale"); sc.IsDefined()) {
        const double scale = r.number(sc, where + " scale");
        if (!(scale > 0)) r.fail(sc, where + " scale must be positive");
        for (auto& v : o.vertices) v *= scale;
      }
      break;
    }
    case Shape::kPlane:
      break;
  }
  return o;
}

}  // namespace

model::Workcell parse_workcell(const YamlReader& r, const YAML::Node& root, const MeshReader& read_mesh) {
  model::Workcell w;
  if (auto list = YamlReader::optional(root, "obstacles"); list.IsDefined()) {
    if (!list.IsSequence()) r.fail(list, "obstacles must be a list");
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      w.obstacles.push_back(obstacle(r, list[i], i, read_mesh));
      const auto [at, fresh] = seen.emplace(w.obstacles.back().name, i);
      if (!fresh) {
        r.fail(list[i], "obstacle " + std::to_string(i + 1) + " is named '" + at->first + "' as obstacle " +
                            std::to_string(at->second + 1) +
                            " is: obstacle names must be unique (they name the "
                            "exports' geoms)");
      }
    }
  }
  if (auto c = YamlReader::optional(root, "clearance"); c.IsDefined()) {
    w.clearance = r.number(c, "clearance");
    if (!(w.clearance >= 0 && w.clearance <= 1)) r.fail(c, "clearance must be from 0 to 1 m");
  }
  if (auto s = YamlReader::optional(root, "self_collision"); s.IsDefined()) {
    w.self_collision = r.boolean(s, "self_collision");
  }
  if (auto t = YamlReader::optional(root, "tool_contact"); t.IsDefined()) {
    w.tool_contact = r.number(t, "tool_contact");
    if (!(w.tool_contact >= 0 && w.tool_contact <= 10)) r.fail(t, "tool_contact must be from 0 to 10 m");
  }
  return w;
}

}  // namespace rdopt::problems
