// Parts of a large front's report, against what they must hold: the table's
// rows (every representative, evenly spaced others, kTableRows in all) and the
// plot's dots (one path of zero-length strokes, read back point by point).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/report.hpp"
#include "cli/svg.hpp"

namespace rdopt::cli {
namespace {

TEST(ReportParts, ASmallFrontsTableListsEveryDesign) {
  const std::vector<std::size_t> inside = {0, 2, 3, 7};
  EXPECT_EQ(table_rows(inside, std::vector<int>(8, -1)), inside);
}

TEST(ReportParts, ALargeFrontsTableListsEveryRepresentativeAndEvenlySpacedOthers) {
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

TEST(ReportParts, DotsAreOnePathOfZeroLengthRoundStrokesAtTheirCentres) {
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
}  // namespace rdopt::cli
