// The robot pictures (solver/run/robot_picture.cpp) through `rdopt draw`: at
// most 16 panels on many targets, a legend the picture holds on few, and a
// workcell's obstacles behind the robot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace rdopt::testing::cli;

// A picture of a design on many targets has at most 16 panels, at evenly
// spaced targets (the first and the last among them), and says so; on ARM's
// 7 targets, one panel each.
TEST(Cli, DrawShowsAtMostSixteenPanels) {
  const fs::path many = scratch("forty.yaml");
  {
    std::ofstream f(many);
    f << "name: forty\nroot:\n  position: [0, 0, 0]\n  rpy: [0, 0, 0]\nchain_axis: -z\nmodules: 6\n"
         "reference_point: [40, 8]\ntargets:\n";
    for (int t = 0; t < 40; ++t) f << "  - {position: [0.3, " << 0.01 * t - 0.2 << ", -0.1], rpy: [0, -pi/2, 0]}\n";
  }
  auto panels = [](const std::string& svg) {
    std::vector<int> numbers;  // the panel numbers, as drawn
    std::size_t at = 0;
    const std::string mark = "fill=\"#111\" text-anchor=\"middle\" >";
    while ((at = svg.find(mark, at)) != std::string::npos) {
      at += mark.size();
      numbers.push_back(std::stoi(svg.substr(at, svg.find('<', at) - at)));
    }
    return numbers;
  };
  const fs::path svg = scratch("forty.svg");
  const std::string design = " --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o ";
  ASSERT_EQ(run_rdopt("draw --problem " + many.string() + design + svg.string()).code, 0);
  const std::string s40 = slurp(svg);
  const std::vector<int> expect = {1, 4, 6, 9, 11, 14, 17, 19, 22, 24, 27, 30, 32, 35, 37, 40};  // round(1 + 39 k / 15)
  EXPECT_EQ(panels(s40), expect);
  EXPECT_NE(s40.find("16 of 40 targets shown"), std::string::npos);
  // Each panel draws the 39 other targets as dots of one path.
  std::size_t at = 0;
  int paths = 0;
  while ((at = s40.find("<path class=\"other-targets\" d=\"", at)) != std::string::npos) {
    const std::size_t end = s40.find('"', s40.find("d=\"", at) + 3);
    int dots = 0;
    for (std::size_t i = at; i < end; ++i) dots += s40[i] == 'M';
    EXPECT_EQ(dots, 39);
    ++paths;
    at = end;
  }
  EXPECT_EQ(paths, 16);
  ASSERT_EQ(run_rdopt("draw --problem problems/arm.yaml" + design + svg.string()).code, 0);
  const std::string s7 = slurp(svg);
  EXPECT_EQ(panels(s7), (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(s7.find("targets shown"), std::string::npos);
}

// With 3 targets the panels are narrower than the legend's row: the picture
// is as wide as the legend's last text needs (at ~0.6 em a character, 11 px).
TEST(Cli, DrawOnFewTargetsHoldsTheWholeLegend) {
  const fs::path three = scratch("three-targets.yaml");
  std::ofstream(three) << "name: three\nroot:\n  position: [0, 0, 0]\n  rpy: [0, 0, 0]\nchain_axis: -z\nmodules: 6\n"
                          "targets:\n"
                          "  - {position: [0.3, 0.0, -0.1], rpy: [0, -pi/2, 0]}\n"
                          "  - {position: [0.35, 0.1, -0.1], rpy: [0, -pi/2, 0]}\n"
                          "  - {position: [0.4, -0.1, -0.2], rpy: [0, -pi/2, 0]}\n";
  const fs::path svg = scratch("three-targets.svg");
  ASSERT_EQ(run_rdopt("draw --problem " + three.string() +
                      " --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o " + svg.string())
                .code,
            0);
  const std::string s = slurp(svg);
  const std::size_t w = s.find("width=\"");
  ASSERT_NE(w, std::string::npos);
  const double width = std::stod(s.substr(w + 7));
  const std::string note = "target: bold x/y/z = red/green/blue, end effector: thin";
  const std::size_t at = s.find(note);
  ASSERT_NE(at, std::string::npos) << "no legend";
  const std::size_t x = s.rfind("<text x=\"", at);
  ASSERT_NE(x, std::string::npos);
  const double note_x = std::stod(s.substr(x + 9));
  EXPECT_LE(note_x + 0.6 * 11 * static_cast<double>(note.size()), width) << "the legend runs off the picture";
}

// A box seen from the pictures' camera (from the front-left, above) turns
// three faces to it: 6 triangles a panel. Its 12 edges are its feature
// edges (its faces' two triangles meet flat, across a diagonal). The panel
// names its closest pair's distance; without obstacles nothing of this.
TEST(Cli, DrawShowsAWorkcellsObstaclesBehindTheRobot) {
  const std::string head =
      "name: boxed\nroot:\n  position: [0, 0, 0]\n  rpy: [0, 0, 0]\nchain_axis: -z\nmodules: 6\n"
      "targets:\n"
      "  - {position: [0.3, 0.0, -0.1], rpy: [0, -pi/2, 0]}\n"
      "  - {position: [0.35, 0.1, -0.1], rpy: [0, -pi/2, 0]}\n";
  const fs::path boxed = scratch("boxed.yaml"), open = scratch("open.yaml");
  std::ofstream(boxed) << head
                       << "obstacles:\n  - {name: crate, shape: box, size: [0.2, 0.3, 0.1], position: [0.6, "
                          "-0.4, -0.3]}\nclearance: 0.005\n";
  std::ofstream(open) << head;
  const std::string design = " --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o ";
  const fs::path svg = scratch("boxed.svg");
  ASSERT_EQ(run_rdopt("draw --problem " + boxed.string() + design + svg.string()).code, 0);
  const std::string s = slurp(svg);
  std::size_t at = 0;
  int groups = 0;
  while ((at = s.find("<g class=\"obstacles\"", at)) != std::string::npos) {
    const std::size_t end = s.find("</g>", at);
    const std::string group = s.substr(at, end - at);
    int faces = 0, edges = 0;
    for (std::size_t f = 0; (f = group.find("fill-opacity=", f)) != std::string::npos; ++f) ++faces;
    const std::size_t e = group.find("fill=\"none\"");
    ASSERT_NE(e, std::string::npos) << "no edges";
    const std::string edge_path = group.substr(group.rfind("d=\"", e), e - group.rfind("d=\"", e));
    for (char c : edge_path) edges += c == 'M';
    EXPECT_EQ(faces, 6);
    EXPECT_EQ(edges, 12);
    ++groups;
    at = end;
  }
  EXPECT_EQ(groups, 2);  // a panel each
  EXPECT_NE(s.find(">closest "), std::string::npos);
  EXPECT_NE(s.find(">obstacle<"), std::string::npos);  // the legend
  ASSERT_EQ(run_rdopt("draw --problem " + open.string() + design + svg.string()).code, 0);
  const std::string plain = slurp(svg);
  EXPECT_EQ(plain.find("obstacle"), std::string::npos);
  EXPECT_EQ(plain.find(">closest "), std::string::npos);
}

}  // namespace
