// Problems with loads through the command line (docs/spec.md, "Loads"): what
// the commands say of them, and another run's front held against one
// (solve --against, show --against).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

using namespace rdopt::testing::cli;

// A problem with loads (docs/spec.md, "Loads") is read and solved, and the
// command line says what of them this version shows; a problem without them
// gets no such note.
TEST(Cli, AProblemWithLoadsIsReadAndWhatItShowsOfThemIsNamed) {
  const fs::path loaded = scratch("loaded.yaml");
  std::ofstream(loaded) << "chain_axis: +z\nmodules: 2\npayload: {mass: 0.5}\ngravity: [0, 0, -9.8]\n"
                           "targets:\n  - {position: [0.1, 0, 0.2], kind: position}\n";
  const CommandRun r = run_rdopt("eval --problem " + loaded.string() + " --modules \"P F\" --lengths 0.1,0.1");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("gives loads (a payload or joint efforts): every pose of its designs holds the actuator limits"),
            std::string::npos)
      << r.err;
  // eval's loads: the one joint's largest torque (hand-computable: the P
  // module's pitch at the pose eval found) with no limit to compare with.
  EXPECT_NE(r.out.find("loads     joint"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unlimited"), std::string::npos) << r.out;
  // The exports carry the payload (a body on the tool frame) and the problem's gravity.
  const fs::path xml = scratch("loaded.xml");
  ASSERT_EQ(
      run_rdopt("urdf --problem " + loaded.string() + " --modules \"P F\" --lengths 0.1,0.1 -o " + xml.string()).code,
      0);
  const std::string mjcf = slurp(xml);
  EXPECT_NE(mjcf.find("<option gravity=\"0 0 -9.8\"/>"), std::string::npos) << mjcf;
  EXPECT_NE(mjcf.find("<body name=\"payload\""), std::string::npos) << mjcf;
  EXPECT_NE(mjcf.find("mass=\"0.5\""), std::string::npos) << mjcf;
  const CommandRun plain = run_rdopt("eval " + kArmA);
  EXPECT_EQ(plain.code, 0);
  EXPECT_EQ(plain.err.find("rdopt: note:"), std::string::npos) << plain.err;
}

// shelf-load without its payload and efforts (the catalog's efforts
// dropped, the problem's payload and reference too), solved, then held
// against shelf-load: solve, show and the report say the same count of its
// Pareto designs (TwinFront's tests check the count itself); the report's
// plot names them; a front of other targets is refused with one line.
TEST(Cli, AnotherRunsFrontIsHeldAgainstALimitedProblem) {
  const fs::path dir = scratch("against");
  fs::remove_all(dir);
  fs::create_directories(dir / "modules");
  std::string catalog = slurp(fs::path(RDOPT_SOURCE_DIR) / "problems/modules/actuators.yaml"), problem;
  for (std::size_t at; (at = catalog.find(", effort: ")) != std::string::npos;) {
    catalog.erase(at, catalog.find('}', at) - at);
  }
  std::ofstream(dir / "modules/actuators.yaml") << catalog;
  std::istringstream lines(slurp(fs::path(RDOPT_SOURCE_DIR) / "problems/shelf-load.yaml"));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("payload:", 0) != 0 && line.rfind("reference_front:", 0) != 0) problem += line + "\n";
  }
  std::ofstream(dir / "free.yaml") << problem;
  ASSERT_EQ(run_rdopt("solve --problem " + (dir / "free.yaml").string() + " --structures 6 --urdf none --out " +
                      (dir / "free").string())
                .code,
            0);
  const CommandRun with = run_rdopt("solve --problem problems/shelf-load.yaml --structures 6 --urdf none --against " +
                                    (dir / "free").string() + " --out " + (dir / "with").string());
  ASSERT_EQ(with.code, 0) << with.err;
  std::size_t pareto = 0;
  const nlohmann::json free = nlohmann::json::parse(slurp(dir / "free/front.json"));
  for (const auto& d : free["designs"]) pareto += d.value("pareto", true);
  const std::size_t at = with.out.find("against      ");
  ASSERT_NE(at, std::string::npos) << with.out;
  const std::string line = with.out.substr(at + 13, with.out.find('\n', at) - at - 13);
  const std::string prefix = (dir / "free").string() + "'s front: " + std::to_string(pareto) + " designs";
  ASSERT_EQ(line.rfind(prefix, 0), 0u) << line;
  const std::size_t of = line.find("; ") + 2;
  const int breaking = std::stoi(line.substr(of));
  EXPECT_GT(breaking, 0) << line;
  EXPECT_NE(line.find(" of them break this problem's limits (largest load "), std::string::npos) << line;
  const CommandRun show = run_rdopt("show " + (dir / "with").string() + " --against " + (dir / "free").string());
  EXPECT_EQ(show.code, 0) << show.err;
  EXPECT_NE(show.out.find("against      " + line + "\n"), std::string::npos) << show.out;
  const std::string report = slurp(dir / "with/report.html"), plot = slurp(dir / "with/front.svg");
  EXPECT_NE(report.find("<td>against</td><td class=\"l\">" + prefix), std::string::npos);
  EXPECT_NE(plot.find("breaks them (" + std::to_string(breaking) + " of " + std::to_string(pareto) + ")"),
            std::string::npos);
  const CommandRun other = run_rdopt(
      "solve --problem problems/shelf-load.yaml --structures 6 --against "
      "bench/reference/arm.json.gz --out " +
      (dir / "never").string());
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("rdopt: error: --against bench/reference/arm.json.gz: its designs hold 7 targets, this "
                           "problem has 6\n"),
            std::string::npos)
      << other.err;
  EXPECT_FALSE(fs::exists(dir / "never"));
}

}  // namespace
