// Parts of a large front's report, against what they must hold: the table's
// rows (every representative, evenly spaced others, kTableRows in all) and the
// plot's dots (one path of zero-length strokes, read back point by point);
// the explorer's data (poses drawn by rdopt, worked out by hand).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <numbers>

#include "rdopt/solver/run/pictures.hpp"
#include "rdopt/solver/run/report.hpp"
#include "rdopt/solver/run/report_data.hpp"
#include "rdopt/solver/run/svg.hpp"
#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {
namespace {

TEST(Report, ASmallFrontsTableListsEveryDesign) {
  const std::vector<std::size_t> inside = {0, 2, 3, 7};
  EXPECT_EQ(table_rows(inside, std::vector<int>(8, -1)), inside);
}

TEST(Report, ALargeFrontsTableListsEveryRepresentativeAndEvenlySpacedOthers) {
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < 20000; i += 2) inside.push_back(i);  // 10,000 inside the box
  std::vector<int> rep_of(20000, -1);
  for (std::size_t r : {2, 4, 9998, 13334, 19998}) rep_of[r] = 0;
  const std::vector<std::size_t> rows = table_rows(inside, rep_of);
  EXPECT_EQ(rows.size(), kTableRows);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  EXPECT_EQ(std::adjacent_find(rows.begin(), rows.end()), rows.end());  // distinct
  for (std::size_t r : rows) EXPECT_TRUE(std::binary_search(inside.begin(), inside.end(), r)) << r;
  for (std::size_t r : {2, 4, 9998, 13334, 19998}) EXPECT_TRUE(std::binary_search(rows.begin(), rows.end(), r)) << r;
  // Evenly spaced: no gap much wider than 10,000 / 2,000 designs (10 indices).
  for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_LE(rows[k] - rows[k - 1], 12u) << k;
}

// P F, L = (0.4, 0.2), root at the origin, chain along +z. At q = pi/2 the
// pitch joint at z = 0.2 turns the rest of the chain onto +x: the P link's
// distal end at (0.2, 0, 0.2), F's midpoint (its "joint") at (0.3, 0, 0.2),
// the tip at (0.4, 0, 0.2). At q = 0 the chain stands straight up.
TEST(Report, TheExplorerDrawsThePosesRdoptComputed) {
  problems::Problem problem = testing::two_module_problem();
  problem.targets.resize(2);
  RunResult front;
  front.catalog = problem.catalog;
  const model::Design design = testing::make_design("P F", {0.4, 0.2});
  Eigen::VectorXd bent(1), straight(1);
  bent << std::numbers::pi / 2;
  straight << 0;
  front.designs = {recompute(problem, design, {bent, straight}), recompute(problem, design, {bent, bent})};
  const auto data = nlohmann::json::parse(report_data_json(problem, front, {0}, {0, 1}, {}));
  const std::vector<double> bent_points = {0, 0, 0, 0, 0, 0.2, 0.2, 0, 0.2, 0.3, 0, 0.2, 0.4, 0, 0.2};
  const std::vector<double> straight_points = {0, 0, 0, 0, 0, 0.2, 0, 0, 0.4, 0, 0, 0.5, 0, 0, 0.6};
  ASSERT_EQ(data["designs"][0]["x"].size(), 2u);
  for (std::size_t k = 0; k < bent_points.size(); ++k) {
    EXPECT_NEAR(data["designs"][0]["x"][0][k].get<double>(), bent_points[k], 1e-12) << k;
    EXPECT_NEAR(data["designs"][0]["x"][1][k].get<double>(), straight_points[k], 1e-12) << k;
  }
  EXPECT_EQ(data["catalog"][model::index(design.types[0])]["joint"], "R");  // a pitch joint turns
  EXPECT_EQ(data["catalog"][model::index(design.types[1])]["joint"], "");   // F has none
  EXPECT_TRUE(data["listed_poses"].get<bool>());
  EXPECT_EQ(data["designs"][1]["x"].size(), 2u);
  // A design the table does not list is drawn by rdopt export alone.
  EXPECT_TRUE(nlohmann::json::parse(report_data_json(problem, front, {0}, {0}, {}))["designs"][1]["x"].is_null());

  // Past the budget only the representatives (design 0) keep their poses.
  const auto lean = nlohmann::json::parse(report_data_json(problem, front, {0}, {0, 1}, {}, {.max_pose_values = 59}));
  EXPECT_FALSE(lean["listed_poses"].get<bool>());
  EXPECT_EQ(lean["designs"][0]["x"].size(), 2u);
  EXPECT_TRUE(lean["designs"][1]["x"].is_null());
}

// Marks over the front plot (the reproduction's published designs): a cross
// at the mark's place on the axes, its label as text (escaped); the E_task
// axis ends where asked, its ticks in steps of 0.25 labelled exactly.
TEST(Report, TheFrontPlotDrawsMarksAndTicksExactly) {
  problems::Problem problem = testing::two_module_problem();
  RunResult front;
  front.catalog = problem.catalog;
  Eigen::VectorXd q(1);
  q << 0.3;
  front.designs = {recompute(problem, testing::make_design("P F", {0.3, 0.1}), {q, q, q})};
  const std::string svg =
      front_plot_svg(problem, {}, front, {}, "t", {.marks = {{"(A) <P>", 0.6, 1.5}}, .e_task_max = 1.2});
  EXPECT_NE(svg.find(">(A) &lt;P&gt;</text>"), std::string::npos);
  for (const char* tick : {">0.25</text>", ">0.75</text>", ">1.00</text>"})
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_EQ(svg.find(">0.8</text>"), std::string::npos);
  // The plot's frame: 70 px left margin, 530 px wide for E_task -0.06 to 1.2:
  // the mark at 0.6 sits at x = 70 + 0.66 / 1.26 * 530 = 347.62; a cross is
  // two 10-px diagonals about it.
  EXPECT_NE(svg.find("<line x1=\"342.62\""), std::string::npos);
}

TEST(Report, DotsAreOnePathOfZeroLengthRoundStrokesAtTheirCentres) {
  Svg s(100, 100);
  const std::vector<std::pair<double, double>> centres = {{1.5, 2.25}, {50, 60}, {99.125, 0}};
  s.dots(centres, 1.6, "#d62728");
  s.dots({}, 1.6, "#000");  // nothing drawn for no dots
  const std::string svg = s.str();
  EXPECT_EQ(svg.find("<path", svg.find("<path") + 1), std::string::npos);
  EXPECT_NE(svg.find("stroke-linecap=\"round\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-width=\"3.20\""), std::string::npos);  // the diameter
  std::vector<std::pair<double, double>> back;
  for (std::size_t at = svg.find('M'); at != std::string::npos; at = svg.find('M', at + 1)) {
    double x = 0, y = 0;
    ASSERT_EQ(std::sscanf(svg.c_str() + at, "M%lf %lfh0", &x, &y), 2);
    back.emplace_back(x, y);
  }
  ASSERT_EQ(back.size(), centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) {
    EXPECT_NEAR(back[i].first, centres[i].first, 0.005);
    EXPECT_NEAR(back[i].second, centres[i].second, 0.005);
  }
}

}  // namespace
}  // namespace rdopt::solver
