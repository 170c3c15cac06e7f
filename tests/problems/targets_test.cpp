// Targets that say what matters: kinds, weights, tolerances, the angle weight,
// targets from CSV, and their bad inputs refused with file:line.
#include "rdopt/problems/targets_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures/designs.hpp"
#include "rdopt/problems/problem.hpp"

namespace rdopt::problems {
namespace {
using namespace rdopt::testing;

const char* const kHead = "chain_axis: +z\nmodules: 3\n";

std::string error_of(const std::string& text) {
  try {
    (void)parse_problem(text, "t.yaml");
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string csv_error(const std::string& text) {
  try {
    (void)parse_targets_csv(text, "t.csv");
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Targets, KindsWeightsTolerancesAndTheAngleWeight) {
  const Problem p = parse_problem(std::string(kHead) +
                                      "angle_weight: 0.2\ntargets:\n"
                                      "  - {position: [0, 0, 0.5], rpy: [0, 0, 0]}\n"
                                      "  - {position: [0.1, 0, 0.4], kind: position, weight: 2, tolerance: 0.01}\n"
                                      "  - {position: [0, 0.1, 0.4], kind: axis, axis: [0, 0, -2], name: down}\n",
                                  "t.yaml");
  ASSERT_EQ(p.targets.size(), 3u);
  EXPECT_EQ(p.angle_weight, 0.2);
  EXPECT_EQ(p.targets[0].kind, model::TargetKind::kPose);
  EXPECT_EQ(p.targets[1].kind, model::TargetKind::kPosition);
  EXPECT_EQ(p.targets[1].weight, 2.0);
  EXPECT_EQ(p.targets[1].tolerance, 0.01);
  EXPECT_EQ(p.targets[2].kind, model::TargetKind::kAxis);
  EXPECT_EQ(p.targets[2].axis, Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(p.targets[2].name, "down");
  EXPECT_EQ(p.targets[2].angle_weight, 0.2);
  // counted: weight (error - tolerance) above the tolerance, 0 below, NaN kept.
  EXPECT_EQ(p.targets[1].counted(0.005), 0.0);
  EXPECT_DOUBLE_EQ(p.targets[1].counted(0.03), 2 * 0.02);
  EXPECT_EQ(p.targets[0].counted(0.25), 0.25);
  EXPECT_TRUE(std::isnan(p.targets[0].counted(std::nan(""))));
  // An axis of entries near the largest double is that direction, not a zero (or NaN) one.
  const Problem big = parse_problem(std::string(kHead) +
                                        "targets:\n"
                                        "  - {position: [0, 0, 0.5], kind: axis, axis: [1e308, 1e308, 0]}\n",
                                    "big.yaml");
  EXPECT_LT((big.targets[0].axis - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-15);
  const auto csv = parse_targets_csv("x,y,z,kind,ax,ay,az\n0,0,1,axis,-1e308,0,-1e308\n", "big.csv");
  EXPECT_LT((csv[0].axis - Eigen::Vector3d(-1, 0, -1).normalized()).norm(), 1e-15);
}

TEST(Targets, ReadFromACsvNextToTheProblem) {
  const auto dir = std::filesystem::temp_directory_path() / ("rdopt-csv-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "path.csv") << "# a foot path\nx, y, z, kind, ax, ay, az, weight\n"
                                     "0.1, 0, -0.5, axis, 0, 0, -1, 1\n0.2, 0, -0.5, position, , , , 0.5\n";
  std::ofstream(dir / "p.yaml") << kHead << "targets_csv: path.csv\n";
  const Problem p = load_problem(dir / "p.yaml");
  ASSERT_EQ(p.targets.size(), 2u);
  EXPECT_EQ(p.targets[0].kind, model::TargetKind::kAxis);
  EXPECT_EQ(p.targets[1].weight, 0.5);
  EXPECT_EQ(p.targets[1].X_WT.translation(), Eigen::Vector3d(0.2, 0, -0.5));
  ASSERT_EQ(p.files.size(), 2u);  // the problem file, then its targets_csv as it names it
  EXPECT_EQ(p.files[1].role, "targets_csv");
  EXPECT_EQ(p.files[1].named, "path.csv");
  EXPECT_EQ(p.files[1].path, (dir / "path.csv").string());
  const auto q = parse_targets_csv("x,y,z,qw,qx,qy,qz\n0,0,1,0.7071068,0,0.7071068,0\n", "q.csv");
  EXPECT_LT((q[0].X_WT.linear() - Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))).norm(), 1e-6);
  const auto r = parse_targets_csv("x,y,z,roll,pitch,yaw,name\n0,0,1,0,pi/2,0,top\n", "r.csv");
  EXPECT_EQ(r[0].name, "top");
  // A spreadsheet's UTF-8 export starts with a byte-order mark, and ends its lines with CR LF.
  const auto bom = parse_targets_csv("\xEF\xBB\xBFx,y,z,kind\r\n0.1,0.2,0.3,position\r\n", "bom.csv");
  ASSERT_EQ(bom.size(), 1u);
  EXPECT_EQ(bom[0].X_WT.translation(), Eigen::Vector3d(0.1, 0.2, 0.3));
  std::filesystem::remove_all(dir);
}

TEST(Targets, BadTargetsAndCsvFilesGetFileLineAndReason) {
  const std::string t = std::string(kHead) + "targets:\n";
  const std::vector<std::pair<std::string, std::string>> yaml = {
      {t + "  - {position: [0, 0, 1], kind: orientation}\n", "t.yaml:4: target 1 kind must be pose, position or axis"},
      {t + "  - {position: [0, 0, 1], kind: axis}\n", "t.yaml:4: missing field 'axis' in target 1"},
      {t + "  - {position: [0, 0, 1], kind: axis, axis: [0, 0, 0]}\n", "t.yaml:4: target 1 axis is zero"},
      {t + "  - {position: [0, 0, 1], kind: position, rpy: [0, 0, 0]}\n", "t.yaml:4: target 1 is a position target"},
      {t + "  - {position: [0, 0, 1], kind: axis, axis: [0, 0, 1], rpy: [0, 0, 0]}\n",
       "t.yaml:4: target 1 is an axis target: it takes no rpy or quaternion"},
      {t + "  - {position: [0, 0, 1], kind: axis, axis: [1.0e-300, 0, 0]}\n", "t.yaml:4: target 1 axis is zero"},
      {t + "  - {position: [0, 0, 1], rpy: [0, 0, 0], axis: [0, 0, 1]}\n", "t.yaml:4: unknown key 'axis' in target 1"},
      {t + "  - {position: [0, 0, 1], rpy: [0, 0, 0], weight: -1}\n", "t.yaml:4: target 1 weight must not be negative"},
      {t + "  - {position: [0, 0, 1], rpy: [0, 0, 0], tolerance: -0.1}\n", "t.yaml:4: target 1 tolerance must not be"},
      {std::string(kHead) + "angle_weight: 0\ntargets:\n  - {position: [0, 0, 1], rpy: [0, 0, 0]}\n",
       "t.yaml:3: angle_weight must be positive"},
      {std::string(kHead), "t.yaml:1: give the targets either as 'targets'"},
      {std::string(kHead) + "targets_csv: none.csv\n", "t.yaml:3: targets_csv "},
      // Target names key the exports' keyframes and group states, and reach terminals and XML.
      {t + "  - {position: [0, 0, 1], kind: position, name: a}\n  - {position: [0, 0, 2], kind: position, name: a}\n",
       "t.yaml:5: target 2 is named 'a' as target 1 is: target names must be unique"},
      {t + "  - {position: [0, 0, 1], kind: position}\n  - {position: [0, 0, 2], kind: position, name: '1'}\n",
       "t.yaml:5: target 2 is named '1' as target 1 is"},
      {t + "  - {position: [0, 0, 1], kind: position, name: \"a\\eb\"}\n",
       "t.yaml:4: target 1 name must not hold control characters"},
      {t + "  - {position: [0, 0, 1], kind: position, name: ''}\n", "t.yaml:4: target 1 name is empty"},
  };
  for (const auto& [text, expected] : yaml) {
    const std::string e = error_of(text);
    EXPECT_EQ(e.rfind(expected, 0), 0u) << "got: " << e << "\nexpected: " << expected;
  }
  const std::vector<std::pair<std::string, std::string>> csv = {
      {"x,y\n0,0\n", "t.csv:1: missing column 'z'"},
      {"x,y,z,roll\n0,0,0,0\n", "t.csv:1: give all of roll, pitch, yaw"},
      {"x,y,z,colour\n0,0,0,red\n", "t.csv:1: unknown column 'colour'"},
      {"x,y,z,x\n0,0,0,0\n", "t.csv:1: column 'x' is given twice"},
      {"x,y,z,roll,pitch,yaw\n0,0,zero,0,0,0\n", "t.csv:2: column 'z' is not a number: 'zero'"},
      {"x,y,z,roll,pitch,yaw\n0,0,0,0,0\n", "t.csv:2: 5 values, the header has 6 columns"},
      {"x,y,z\n0,0,1\n", "t.csv:2: a pose target needs roll, pitch, yaw or qw, qx, qy, qz"},
      {"x,y,z,kind\n0,0,1,axis\n", "t.csv:2: column 'ax' is empty"},
      {"x,y,z,qw,qx,qy,qz\n0,0,1,2,0,0,0\n", "t.csv:2: the quaternion's norm is not 1"},
      {"x,y,z,kind,weight\n0,0,1,position,-2\n", "t.csv:2: weight must not be negative"},
      {"# nothing\n", "t.csv:1: no header row"},
      {"x,y,z,kind\n", "t.csv:1: no targets"},
      {"x,y,z,kind\n0,0,.inf,position\n", "t.csv:2: column 'z' is not finite"},
      {"x,y,z,kind,name\n0,0,1,position,a\n0,0,2,position,a\n", "t.csv:3: target 2 is named 'a' as target 1 is"},
      {"x,y,z,kind,name\n0,0,1,position,a\x1b[31m\n", "t.csv:2: the name must not hold control characters"},
  };
  for (const auto& [text, expected] : csv) {
    const std::string e = csv_error(text);
    EXPECT_EQ(e.rfind(expected, 0), 0u) << "got: " << e << "\nexpected: " << expected;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace rdopt::problems
