// Problems with a workcell through the command line (docs/spec.md,
// "Obstacles"): what the commands say of them, a target inside an obstacle
// named as a warning, and a solved front that verify re-checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

using namespace rdopt::testing::cli;

// A ball over a two-module arm: eval names each target's closest pair and
// the least clearance; a target inside the ball is a warning and the run
// goes on; the exports carry the ball (MJCF geom, URDF capsule ends).
TEST(Cli, AWorkcellIsHeldAndATargetInsideAnObstacleIsAWarning) {
  const fs::path walled = scratch("walled.yaml");
  std::ofstream(walled) << "chain_axis: +z\nmodules: 2\nclearance: 0.005\n"
                           "targets:\n  - {position: [0.1, 0, 0.2], kind: position, name: near}\n"
                           "  - {position: [0.3, 0, 0.3], kind: position, name: buried}\n"
                           "obstacles:\n  - {name: ball, shape: sphere, radius: 0.05, position: [0.3, 0, 0.3]}\n";
  const CommandRun r = run_rdopt("eval --problem " + walled.string() + " --modules \"P F\" --lengths 0.1,0.1");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("gives a workcell (1 obstacles): every pose of its designs keeps its links 0.005 m clear"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("warning: " + walled.string() + ": target 2 (buried) is inside obstacle \"ball\""),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("target 1 (near) is inside"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("closest   target"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ball"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("clearance 0.005 m asked"), std::string::npos) << r.out;
  const fs::path xml = scratch("walled.xml");
  ASSERT_EQ(
      run_rdopt("urdf --problem " + walled.string() + " --modules \"P F\" --lengths 0.1,0.1 -o " + xml.string()).code,
      0);
  const std::string mjcf = slurp(xml);
  EXPECT_NE(mjcf.find("<geom name=\"ball\" type=\"sphere\" pos=\"0.3 0 0.3\" size=\"0.05\" contype=\"0\""),
            std::string::npos)
      << mjcf;
  EXPECT_NE(mjcf.find("type=\"capsule\""), std::string::npos) << mjcf;
}

// The bookshelf (problems/bookshelf.yaml) solved on a small budget: every
// design of its front keeps 1 cm from the boards and from itself, as verify
// re-checks by FCL; front.json names each design's closest pairs.
TEST(Cli, ABookshelfFrontKeepsItsClearanceAndVerifies) {
  const fs::path dir = scratch("bookshelf");
  fs::remove_all(dir);
  const CommandRun r =
      run_rdopt("solve --problem problems/bookshelf.yaml --structures 6 --seed 1 --urdf none --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("clear."), std::string::npos) << r.out;
  const CommandRun v = run_rdopt("verify " + (dir / "front.json").string());
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("every link keeps 0.01 m from every obstacle and from its non-neighbours at every target"),
            std::string::npos)
      << v.out;
  const nlohmann::json front = nlohmann::json::parse(slurp(dir / "front.json"));
  ASSERT_FALSE(front["designs"].empty());
  for (const auto& d : front["designs"]) {
    EXPECT_GE(d["clearance"].get<double>(), 0.01 - 1e-9) << d["modules"];
    ASSERT_EQ(d["closest"].size(), 4u);
  }
}

}  // namespace
