#include "fixtures/designs.hpp"
#include "rdopt/problems/problem.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

namespace rdopt::problems {
namespace {
using namespace rdopt::testing;

const std::string kDir = std::string(RDOPT_SOURCE_DIR) + "/problems/";

// docs/spec.md's numbers, typed from its tables.
TEST(Problems, ArmMatchesTheSpec) {
  const Problem p = load_problem(kDir + "arm.yaml");
  EXPECT_EQ(p.name, "arm");
  EXPECT_EQ(p.axis, model::ChainAxis::kMinusZ);
  EXPECT_EQ(p.num_modules, 6);
  EXPECT_EQ(p.reference_point[0], 6.0);
  EXPECT_EQ(p.reference_point[1], 8.0);
  EXPECT_TRUE(p.X_WB.isApprox(Eigen::Isometry3d::Identity()));
  const double pos[7][3] = {{0.3, 0.2, 0.0},  {0.3, -0.2, 0.0},  {0.6, 0.0, 0.0}, {0.3, 0.2, -0.3},
                            {0.3, 0.0, -0.3}, {0.3, -0.2, -0.3}, {0.0, 0.0, -0.6}};
  ASSERT_EQ(p.targets.size(), 7u);
  Eigen::Matrix3d forward;  // frame x = world up, frame z = world -x
  forward << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(p.targets[i].X_WT.translation(), Eigen::Vector3d(pos[i][0], pos[i][1], pos[i][2]));
    const Eigen::Matrix3d R = i < 6 ? forward : Eigen::Matrix3d::Identity();
    EXPECT_LT((p.targets[i].X_WT.linear() - R).norm(), 1e-15) << i;
  }
}

TEST(Problems, LegMatchesTheSpec) {
  const Problem p = load_problem(kDir + "leg.yaml");
  EXPECT_EQ(p.axis, model::ChainAxis::kMinusZ);
  const double pos[8][3] = {{0.0, 0.0, -0.5}, {0.1, 0.0, -0.5}, {-0.1, 0.0, -0.5}, {0.0, 0.1, -0.5},
                            {0.0, 0.0, -0.8}, {0.2, 0.0, -0.8}, {-0.2, 0.0, -0.8}, {0.0, 0.2, -0.8}};
  ASSERT_EQ(p.targets.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(p.targets[i].X_WT.translation(), Eigen::Vector3d(pos[i][0], pos[i][1], pos[i][2]));
    EXPECT_TRUE(p.targets[i].X_WT.linear().isIdentity(1e-15));
  }
}

// The shipped large tasks: ARM's box as a 9 x 9 x 9 grid in ARM's frame and
// orientation (every grid point once), and a foot path in LEG's frame (flat,
// closed, no step between neighbours longer than 2 cm).
TEST(Problems, TheLargeTasksAreArmsGridAndAClosedFootPath) {
  const Problem grid = load_problem(kDir + "arm-grid.yaml");
  const Problem arm = load_problem(kDir + "arm.yaml");
  EXPECT_EQ(grid.axis, arm.axis);
  EXPECT_TRUE(grid.X_WB.isApprox(arm.X_WB));
  ASSERT_EQ(grid.targets.size(), 729u);
  std::set<std::array<int, 3>> cells;
  for (const Target& t : grid.targets) {
    const Eigen::Vector3d x = t.X_WT.translation();
    const std::array<int, 3> cell = {static_cast<int>(std::lround((x[0] - 0.3) / 0.0375)),
                                     static_cast<int>(std::lround((x[1] + 0.2) / 0.05)),
                                     static_cast<int>(std::lround(-x[2] / 0.0375))};
    for (int d = 0; d < 3; ++d) EXPECT_TRUE(cell[d] >= 0 && cell[d] <= 8) << x.transpose();
    EXPECT_LT((x - Eigen::Vector3d(0.3 + 0.0375 * cell[0], -0.2 + 0.05 * cell[1], -0.0375 * cell[2])).norm(), 1e-6);
    EXPECT_LT((t.X_WT.linear() - arm.targets[0].X_WT.linear()).norm(), 1e-8);
    cells.insert(cell);
  }
  EXPECT_EQ(cells.size(), 729u);

  const Problem step = load_problem(kDir + "leg-step.yaml");
  EXPECT_EQ(step.axis, model::ChainAxis::kMinusZ);
  ASSERT_EQ(step.targets.size(), 200u);
  for (std::size_t i = 0; i < step.targets.size(); ++i) {
    const Eigen::Isometry3d& X = step.targets[i].X_WT;
    const Eigen::Isometry3d& next = step.targets[(i + 1) % step.targets.size()].X_WT;
    EXPECT_TRUE(X.linear().isIdentity(1e-12));
    EXPECT_LT((next.translation() - X.translation()).norm(), 0.02) << i;
    EXPECT_GE(X.translation().z(), -0.75 - 1e-9);
    EXPECT_LE(X.translation().z(), -0.60 + 1e-9);
  }
}

TEST(Problems, WideMatchesTheSpec) {
  const Problem p = load_problem(kDir + "wide.yaml");
  EXPECT_EQ(p.axis, model::ChainAxis::kPlusZ);
  ASSERT_EQ(p.targets.size(), 9u);
  EXPECT_EQ(p.targets[0].X_WT.translation(), Eigen::Vector3d(0, 0, 0.5));
  EXPECT_TRUE(p.targets[0].X_WT.linear().isIdentity(1e-15));
  int on_plane = 0;
  for (double r : {0.3, 0.5}) {
    for (double a : {0.0, M_PI / 2, M_PI, -M_PI / 2}) {
      const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
      bool found = false;
      for (const Target& t : p.targets) {
        if ((t.X_WT.translation() - r * radial).norm() > 1e-15) continue;
        found = true;
        EXPECT_LT((t.X_WT.linear().col(2) - radial).norm(), 1e-15);                     // z radially outward
        EXPECT_LT((t.X_WT.linear().col(0) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);  // x down
      }
      EXPECT_TRUE(found) << r << " " << a;
      on_plane += found;
    }
  }
  EXPECT_EQ(on_plane, 8);
}

const char* kGood = R"(name: t
root:
  position: [0, 0, 0]
  rpy: [0, 0, 0]
chain_axis: +z
modules: 3
targets:
  - position: [0.1, 0.0, 0.3]
    rpy: [0, pi/2, -3*pi/4]
  - position: [0.1, 0.0, 0.3]
    quaternion: [0.7071068, 0, 0.7071068, 0]
)";

TEST(Problems, ParsesPiExpressionsAndQuaternions) {
  const Problem p = parse_problem(kGood, "good.yaml");
  EXPECT_EQ(p.num_modules, 3);
  EXPECT_EQ(p.reference_point[0], 6.0);  // the default
  const Eigen::Matrix3d R0 = p.targets[0].X_WT.linear();
  EXPECT_NEAR(R0(2, 0), -1.0, 1e-15);  // pitch pi/2 sends x to -z
  const Eigen::Matrix3d R1 = p.targets[1].X_WT.linear();
  EXPECT_LT((R1 - Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix()).norm(), 1e-6);
  EXPECT_EQ(p.targets[1].name, "2");
  EXPECT_EQ(p.reference_front, "");  // none named
}

std::string error_of(const std::string& text) {
  try {
    parse_problem(text, "bad.yaml");
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// reference_front is resolved against the problem file's folder.
TEST(Problems, ResolvesTheReferenceFrontAgainstTheFile) {
  const std::string text = replace(kGood, "modules: 3", "modules: 3\nreference_front: ../ref/x.json");
  EXPECT_EQ(parse_problem(text, "/a/b/p.yaml").reference_front, "/a/ref/x.json");
  EXPECT_EQ(parse_problem(replace(kGood, "modules: 3", "modules: 3\nreference_front: /abs/x.json"), "/a/p.yaml")
                .reference_front,
            "/abs/x.json");
}

// Each bad file gets "file:line: what is wrong" with the line of the culprit.
TEST(Problems, APayloadAndGravityAreReadAndDefaultToNoneAndStandardGravity) {
  const Problem plain = parse_problem(kGood, "good.yaml");
  EXPECT_FALSE(plain.payload.has_value());
  EXPECT_EQ(plain.gravity, Eigen::Vector3d(0, 0, -9.81));
  const Problem loaded = parse_problem(replace(kGood, "modules: 3",
                                               "modules: 3\npayload: {mass: 0.5, offset: [0, 0, 0.05]}\n"
                                               "gravity: [0, -9.8, 0]"),
                                       "good.yaml");
  ASSERT_TRUE(loaded.payload.has_value());
  EXPECT_EQ(loaded.payload->mass, 0.5);
  EXPECT_EQ(loaded.payload->offset, Eigen::Vector3d(0, 0, 0.05));
  EXPECT_EQ(loaded.gravity, Eigen::Vector3d(0, -9.8, 0));
  EXPECT_NE(loaded.content_hash, plain.content_hash);
}

TEST(Problems, RejectsBadFilesWithFileLineAndReason) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {replace(kGood, "modules: 3", "modules: 3\ncolour: red"), "bad.yaml:7: unknown key 'colour'"},
      {replace(kGood, "chain_axis: +z\n", ""), "bad.yaml:1: missing field 'chain_axis'"},
      {replace(kGood, "  - position: [0.1, 0.0, 0.3]\n    rpy", "  - rpy"),
       "bad.yaml:8: missing field 'position' in target 1"},
      {replace(kGood, "    rpy: [0, pi/2, -3*pi/4]\n", ""),
       "bad.yaml:8: missing field 'rpy' or 'quaternion' in target 1"},
      {replace(kGood, "[0.1, 0.0, 0.3]\n    rpy", "[0.1, .nan, 0.3]\n    rpy"),
       "bad.yaml:8: target 1 position[1] is not finite: .nan"},
      {replace(kGood, "rpy: [0, 0, 0]", "rpy: [0, .inf, 0]"), "bad.yaml:4: root rpy[1] is not finite"},
      {replace(kGood, "[0.1, 0.0, 0.3]\n    rpy", "[0.1, 0.0, 1e308]\n    rpy"),
       "bad.yaml:8: target 1 position[2] is 1e+308 m: coordinates must be within 1e6 m of the origin"},
      {replace(kGood, "root:\n  position: [0, 0, 0]", "root:\n  position: [-2e6, 0, 0]"),
       "bad.yaml:3: root position[0] is -2e+06 m"},
      {replace(kGood, "[0.7071068, 0, 0.7071068, 0]", "[1, 0, 0.5, 0]"),
       "bad.yaml:11: target 2 quaternion has norm 1.11803"},
      {replace(kGood, "chain_axis: +z", "chain_axis: x"), "bad.yaml:5: chain_axis must be +z or -z, got 'x'"},
      {replace(kGood, "modules: 3", "modules: -2"), "bad.yaml:6: modules must be a whole number"},
      {replace(kGood, "modules: 3", "modules: 2.5"), "bad.yaml:6: modules must be a whole number"},
      {replace(kGood, "[0.1, 0.0, 0.3]\n    rpy", "[0.1, zero, 0.3]\n    rpy"),
       "bad.yaml:8: target 1 position[1] is not a number: 'zero'"},
      {replace(kGood, "[0.1, 0.0, 0.3]\n    rpy", "[0.1, 0.3]\n    rpy"),
       "bad.yaml:8: target 1 position must be a list of 3 numbers"},
      {std::string(kGood).substr(0, std::string(kGood).find("targets:")) + "targets: []\n",
       "bad.yaml:7: targets is empty"},
      {replace(kGood, "modules: 3", "modules: 3\nmodules: 4"), "bad.yaml:7: duplicate key 'modules'"},
      {replace(kGood, "    rpy: [0, pi/2, -3*pi/4]", "    rpy: [0, 0, 0]\n    quaternion: [1, 0, 0, 0]"),
       "bad.yaml:10: target 1 gives both rpy and quaternion"},
      {replace(kGood, "targets:", "targets: [unclosed"), "bad.yaml:"},
      {"", "bad.yaml:1: empty problem file"},
      {replace(kGood, "modules: 3", "modules: 3\nreference_point: [6, -1]"),
       "bad.yaml:7: reference_point must be positive"},
      {replace(kGood, "modules: 3", "modules: 3\nreference_front: [a, b]"),
       "bad.yaml:7: reference_front must be a file name"},
      {replace(kGood, "root:\n  position: [0, 0, 0]\n  rpy: [0, 0, 0]", "root: [0, 0, 0]"),
       "bad.yaml:2: root must be a mapping"},
      {replace(kGood, "modules: 3", "modules: 3\npayload: {mass: -0.5}"),
       "bad.yaml:7: payload mass must be from 0 to 1e6 kg"},
      {replace(kGood, "modules: 3", "modules: 3\npayload: {offset: [0, 0, 0.1]}"),
       "bad.yaml:7: missing field 'mass' in payload"},
      {replace(kGood, "modules: 3", "modules: 3\npayload: {mass: 1, offset: [0, .nan, 0]}"),
       "bad.yaml:7: payload offset[1] is not finite"},
      {replace(kGood, "modules: 3", "modules: 3\npayload: {mass: 1, size: 2}"),
       "bad.yaml:7: unknown key 'size' in payload"},
      {replace(kGood, "modules: 3", "modules: 3\ngravity: [0, 0, .inf]"), "bad.yaml:7: gravity[2] is not finite"},
      {replace(kGood, "modules: 3", "modules: 3\ngravity: [0, -9.81]"),
       "bad.yaml:7: gravity must be a list of 3 numbers"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_EQ(e.rfind(c.expected, 0), 0u) << "got: " << e << "\nexpected: " << c.expected;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;  // one line
  }
}

TEST(Problems, ReportsAMissingFile) {
  try {
    load_problem("/nonexistent/x.yaml");
    FAIL();
  } catch (const ProblemError& e) {
    // No line number for a file that cannot be read; the system's reason.
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.yaml: cannot open the problem file: No such file or directory");
  }
  try {
    load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems");  // a directory opens as an empty stream
    FAIL();
  } catch (const ProblemError& e) {
    EXPECT_EQ(std::string(e.what()), std::string(RDOPT_SOURCE_DIR) + "/problems: is a directory, not a problem file");
  }
}

TEST(Problems, MakeChainChecksTheModuleCount) {
  const Problem p = load_problem(kDir + "arm.yaml");
  EXPECT_THROW(p.make_chain(rdopt::testing::make_design("P F", {0.2, 0.1})), std::invalid_argument);
  const model::Chain c = p.make_chain(rdopt::testing::make_design("P F O F O F", {0.1, 0.05, 0.2, 0.1, 0.15, 0.045}));
  EXPECT_EQ(c.axis(), model::ChainAxis::kMinusZ);
}

}  // namespace
}  // namespace rdopt::problems
