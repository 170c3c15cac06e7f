// A problem's workcell (docs/spec.md, "Obstacles"): every shape read with its
// numbers, meshes from OBJ and from STL (ASCII and binary, written here), the
// mesh files among the problem's inputs, and one "file:line: what" line for
// each kind of bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

#include "rdopt/problems/mesh_file.hpp"
#include "rdopt/problems/problem.hpp"

namespace rdopt::problems {
namespace {

namespace fs = std::filesystem;
using Shape = model::Obstacle::Shape;

const std::string kTargets = "chain_axis: +z\nmodules: 3\ntargets:\n  - {position: [0.3, 0, 0.2], kind: position}\n";

fs::path folder() {
  const fs::path dir = fs::temp_directory_path() / ("rdopt_workcell_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// A unit tetrahedron as OBJ: four vertices, four faces, one of them a quad
// split in two (five triangles).
const char* kTetraObj = "# tetra\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1/1 4/1 3/1\nf -3 -2 -1 -4\n";

TEST(Workcell, EveryShapeIsReadWithItsNumbers) {
  const fs::path dir = folder();
  std::ofstream(dir / "cell.obj") << kTetraObj;
  const std::string text = kTargets +
                           "obstacles:\n"
                           "  - {name: table, shape: box, size: [1.0, 1.2, 0.04], position: [0.5, 0, -0.02]}\n"
                           "  - {name: post, shape: cylinder, radius: 0.05, length: 0.6, position: [0.3, 0.3, 0.3], "
                           "rpy: [0, pi/2, 0]}\n"
                           "  - {name: ball, shape: sphere, radius: 0.1, position: [0.4, -0.3, 0.2]}\n"
                           "  - {name: rail, shape: capsule, radius: 0.02, length: 0.8, position: [0.2, 0, 0.5], "
                           "quaternion: [1, 0, 0, 0]}\n"
                           "  - {name: floor, shape: plane, normal: [0, 0, 2], offset: -0.1}\n"
                           "  - {name: cell, shape: mesh, file: cell.obj, scale: 0.5}\n"
                           "clearance: 0.01\nself_collision: true\ntool_contact: 0.03\n";
  std::ofstream(dir / "p.yaml") << text;
  const Problem p = load_problem(dir / "p.yaml");
  const model::Workcell& w = p.workcell;
  ASSERT_EQ(w.obstacles.size(), 6u);
  EXPECT_EQ(w.obstacles[0].shape, Shape::kBox);
  EXPECT_EQ(w.obstacles[0].size, Eigen::Vector3d(1.0, 1.2, 0.04));
  EXPECT_EQ(w.obstacles[0].X_WO.translation(), Eigen::Vector3d(0.5, 0, -0.02));
  EXPECT_EQ(w.obstacles[1].radius, 0.05);
  EXPECT_EQ(w.obstacles[1].length, 0.6);
  // pitch pi/2: the cylinder's axis (its z) along world -x... z -> x.
  EXPECT_NEAR((w.obstacles[1].X_WO.linear().col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(w.obstacles[2].shape, Shape::kSphere);
  EXPECT_EQ(w.obstacles[3].shape, Shape::kCapsule);
  EXPECT_EQ(w.obstacles[4].normal, Eigen::Vector3d(0, 0, 1));  // made unit
  EXPECT_EQ(w.obstacles[4].offset, -0.1);
  const model::Obstacle& mesh = w.obstacles[5];
  EXPECT_EQ(mesh.file, "cell.obj");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(0, 0, 0.5));
  ASSERT_EQ(mesh.triangles.size(), 5u);
  EXPECT_EQ(mesh.triangles[3], (std::array<int, 3>{1, 2, 3}));  // -3 -2 -1 of four: 2 3 4
  EXPECT_EQ(mesh.triangles[4], (std::array<int, 3>{1, 3, 0}));
  EXPECT_EQ(w.clearance, 0.01);
  EXPECT_TRUE(w.self_collision);
  EXPECT_EQ(w.tool_contact, 0.03);
  // The mesh is an input of the problem: in its files and its content hash.
  ASSERT_EQ(p.files.size(), 2u);
  EXPECT_EQ(p.files[1].role, "mesh");
  EXPECT_EQ(p.files[1].named, "cell.obj");
  std::ofstream(dir / "cell.obj") << kTetraObj << "v 0 0 2\n";
  EXPECT_NE(load_problem(dir / "p.yaml").content_hash, p.content_hash);
  // No workcell: the kinematic problem.
  EXPECT_TRUE(parse_problem(kTargets, "plain.yaml").workcell.empty());
}

// The same triangle as ASCII and as binary STL (a binary file whose header
// starts with "solid", as some exporters write, is still binary by its size).
TEST(Workcell, StlMeshesReadAsciiAndBinary) {
  model::Obstacle ascii, binary;
  parse_mesh(
      "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
      "  endloop\n endfacet\nendsolid t\n",
      "t.stl", ascii);
  std::string bytes(84 + 50, '\0');
  std::memcpy(bytes.data(), "solid but binary", 16);
  const std::uint32_t one = 1;
  std::memcpy(bytes.data() + 80, &one, 4);
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(bytes.data() + 84 + 12, v, sizeof v);
  parse_mesh(bytes, "t.stl", binary);
  ASSERT_EQ(ascii.triangles.size(), 1u);
  ASSERT_EQ(binary.triangles.size(), 1u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(ascii.vertices[k], binary.vertices[k]) << k;
  EXPECT_EQ(binary.vertices[1], Eigen::Vector3d(1, 0, 0));
}

std::string error_of(const std::string& text, const fs::path& file) {
  std::ofstream(file) << text;
  try {
    (void)load_problem(file);
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Workcell, BadInputGetsFileLineAndWhatIsWrong) {
  const fs::path dir = folder(), p = dir / "bad.yaml";
  std::ofstream(dir / "empty.obj") << "v 0 0 0\nv 1 0 0\n";
  std::ofstream(dir / "holes.obj") << "v 0 0 0\nf 1 2 3\n";
  fs::create_directories(dir / "adir.stl");
  const std::string f = p.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"obstacles:\n  - {shape: box, size: [1, 0, 1], position: [0, 0, 0]}\n",
       f + ":6: obstacle 1 size must be positive"},
      {"obstacles:\n  - {name: b, shape: sphere, radius: 0, position: [0, 0, 0]}\n",
       f + ":6: obstacle 1 (b) radius must be positive"},
      {"obstacles:\n  - {shape: cylinder, radius: 0.1, length: -1, position: [0, 0, 0]}\n",
       f + ":6: obstacle 1 length must be positive"},
      {"obstacles:\n  - {shape: plane, normal: [0, 0, 0]}\n", f + ":6: obstacle 1 normal is zero"},
      {"obstacles:\n  - {shape: cone, position: [0, 0, 0]}\n",
       f + ":6: obstacle 1 shape must be box, cylinder, sphere, capsule, plane or mesh, got 'cone'"},
      {"obstacles:\n  - {shape: mesh, file: missing.stl}\n",
       f + ":6: mesh " + (dir / "missing.stl").string() + ": cannot open the mesh file: No such file or directory"},
      {"obstacles:\n  - {shape: mesh, file: adir.stl}\n",
       f + ":6: mesh " + (dir / "adir.stl").string() + ": is a directory, not a mesh file"},
      {"obstacles:\n  - {shape: mesh, file: empty.obj}\n",
       f + ":6: obstacle 1 file " + (dir / "empty.obj").string() + ": the mesh has no triangles"},
      {"obstacles:\n  - {shape: mesh, file: holes.obj}\n",
       f + ":6: obstacle 1 file " + (dir / "holes.obj").string() + ":2: face names vertex 2 of the 1 before it"},
      {"obstacles:\n  - {shape: box, size: [1, 1, 1]}\n", f + ":6: missing field 'position' in obstacle 1"},
      {"obstacles:\n  - {shape: plane, normal: [0, 0, 1], position: [0, 0, 0]}\n",
       f + ":6: unknown key 'position' in obstacle 1"},
      {"obstacles:\n  - {name: a, shape: sphere, radius: 1, position: [0, 0, 0]}\n"
       "  - {name: a, shape: sphere, radius: 1, position: [0, 0, 2]}\n",
       f + ":7: obstacle 2 is named 'a' as obstacle 1 is"},
      {"obstacles: {shape: box}\n", f + ":5: obstacles must be a list"},
      {"clearance: -0.01\n", f + ":5: clearance must be from 0 to 1 m"},
      {"self_collision: maybe\n", f + ":5: self_collision"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string e = error_of(kTargets + yaml, p);
    EXPECT_EQ(e.rfind(expected, 0), 0u) << "got: " << e << "\nexpected: " << expected;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// The shipped workcell tasks load; machine-tend's enclosure mesh
// (scripts/workcell_meshes.py) is its eight wall boxes, 12 triangles each,
// each box closed and consistently oriented, enclosing by the divergence
// theorem the walls' volume summed by hand.
TEST(Workcell, TheShippedTasksLoadAndTheEnclosureMeshIsItsWalls) {
  for (const char* task : {"bookshelf", "wall-bin", "machine-tend"}) {
    const Problem p = load_problem(fs::path(RDOPT_SOURCE_DIR) / "problems" / (std::string(task) + ".yaml"));
    EXPECT_FALSE(p.workcell.obstacles.empty()) << task;
    EXPECT_EQ(p.workcell.clearance, 0.01) << task;
    EXPECT_TRUE(p.workcell.self_collision) << task;
  }
  const Problem p = load_problem(fs::path(RDOPT_SOURCE_DIR) / "problems/machine-tend.yaml");
  const model::Obstacle& cell = p.workcell.obstacles.at(0);
  ASSERT_EQ(cell.shape, Shape::kMesh);
  ASSERT_EQ(cell.triangles.size(), 96u);
  // Each box's 12 triangles (in the file's order) closed: every edge, by
  // its vertices' positions (STL repeats them), once each way.
  std::map<std::array<double, 3>, long> id;
  const auto key = [&](const Eigen::Vector3d& v) {
    return id.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<long>(id.size())).first->second;
  };
  double volume = 0;
  for (std::size_t box = 0; box < 8; ++box) {
    std::map<std::pair<long, long>, int> edges;
    for (std::size_t i = 12 * box; i < 12 * box + 12; ++i) {
      const auto& t = cell.triangles[i];
      const Eigen::Vector3d &a = cell.vertices[t[0]], &b = cell.vertices[t[1]], &c = cell.vertices[t[2]];
      volume += a.dot(b.cross(c)) / 6.0;
      const long k[3] = {key(a), key(b), key(c)};
      for (int e = 0; e < 3; ++e) ++edges[{k[e], k[(e + 1) % 3]}];
    }
    EXPECT_EQ(edges.size(), 36u) << "box " << box;
    for (const auto& [e, n] : edges) {
      EXPECT_EQ(n, 1) << "box " << box;
      EXPECT_EQ(edges.count({e.second, e.first}), 1u) << "box " << box;
    }
  }
  // Roof, back, two sides; the front wall (0.64 x 0.55) less its window (0.24 x 0.2); 2 cm thick.
  const double walls =
      0.44 * 0.64 * 0.02 + 0.64 * 0.55 * 0.02 + 2 * 0.40 * 0.55 * 0.02 + (0.64 * 0.55 - 0.24 * 0.2) * 0.02;
  EXPECT_NEAR(volume, walls, 1e-12);
}

}  // namespace
}  // namespace rdopt::problems
