#include "rdopt/solver/pareto/pareto.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "rdopt/solver/support/random.hpp"

namespace rdopt::solver {
namespace {

std::vector<Point2> random_points(Rng& rng, int n, bool ties) {
  std::vector<Point2> pts;
  for (int i = 0; i < n; ++i) {
    if (ties) {  // a coarse grid, so equal coordinates and equal points occur
      pts.push_back({static_cast<double>(rng.below(8)), static_cast<double>(rng.below(8))});
    } else {
      pts.push_back({rng.uniform(-1.0, 7.0), rng.uniform(-1.0, 9.0)});
    }
  }
  return pts;
}

// Area of the union of the boxes [p, ref] by coordinate compression: every
// cell of the grid of all coordinates is in or out.
double brute_force_hypervolume(const std::vector<Point2>& pts, const Point2& ref) {
  std::vector<double> xs = {ref[0]}, ys = {ref[1]};
  for (const auto& p : pts) {
    if (p[0] < ref[0]) xs.push_back(p[0]);
    if (p[1] < ref[1]) ys.push_back(p[1]);
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  double area = 0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
      for (const auto& p : pts) {
        if (p[0] <= cx && p[1] <= cy && cx < ref[0] && cy < ref[1]) {
          area += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
          break;
        }
      }
    }
  }
  return area;
}

TEST(Hypervolume, EqualsBruteForceOnRandomSets) {
  Rng rng(1);
  const Point2 ref = {6.0, 8.0};
  for (int trial = 0; trial < 300; ++trial) {
    const auto pts = random_points(rng, 1 + trial % 40, trial % 3 == 0);
    EXPECT_NEAR(hypervolume(pts, ref), brute_force_hypervolume(pts, ref), 1e-9) << trial;
  }
}

TEST(Hypervolume, HandExamplesAndPointsOutsideTheBox) {
  EXPECT_DOUBLE_EQ(hypervolume({}, {6, 8}), 0.0);
  EXPECT_DOUBLE_EQ(hypervolume({{1, 2}}, {6, 8}), 5.0 * 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{1, 2}, {3, 1}}, {6, 8}), 30.0 + 3.0 * 1.0);
  EXPECT_DOUBLE_EQ(hypervolume({{7, 1}, {1, 9}, {6, 1}}, {6, 8}), 0.0);   // all outside or on the edge
  EXPECT_DOUBLE_EQ(hypervolume({{1, 2}, {1, 2}, {2, 3}}, {6, 8}), 30.0);  // duplicates, dominated
}

TEST(AdditiveEpsilon, EqualsTheDefinitionOnRandomFronts) {
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    ParetoArchive<int> a;
    for (const Point2& q : random_points(rng, 1 + trial % 30, false)) a.offer(q, 0);
    std::vector<Point2> front = a.points();
    std::sort(front.begin(), front.end(), [](const Point2& x, const Point2& y) { return x[1] < y[1]; });
    for (const Point2& p : random_points(rng, 20, false)) {
      double brute = -std::numeric_limits<double>::infinity();  // max over f of min(p - f)
      for (const Point2& f : front) brute = std::max(brute, std::min(p[0] - f[0], p[1] - f[1]));
      EXPECT_DOUBLE_EQ(additive_epsilon(p, front), brute) << trial;
    }
  }
  EXPECT_EQ(additive_epsilon({1.0, 1.0}, {}), -std::numeric_limits<double>::infinity());
  // By hand: front (0, 2), (1, 1), (2, 0); p = (1.5, 1.5) is dominated by (1, 1) with slack 0.5.
  EXPECT_DOUBLE_EQ(additive_epsilon({1.5, 1.5}, {{2, 0}, {1, 1}, {0, 2}}), 0.5);
}

TEST(NonDominatedSort, EqualsPeelingByDefinition) {
  Rng rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const auto pts = random_points(rng, 1 + trial % 60, trial % 2 == 0);
    const auto fronts = non_dominated_sort(pts);
    // Brute force: repeatedly take the points no remaining point dominates.
    std::set<std::size_t> remaining;
    for (std::size_t i = 0; i < pts.size(); ++i) remaining.insert(i);
    std::size_t rank = 0, covered = 0;
    while (!remaining.empty()) {
      std::vector<std::size_t> front;
      for (std::size_t i : remaining) {
        bool dominated = false;
        for (std::size_t j : remaining) dominated = dominated || dominates(pts[j], pts[i]);
        if (!dominated) front.push_back(i);
      }
      ASSERT_LT(rank, fronts.size());
      EXPECT_EQ(fronts[rank], front) << "trial " << trial << " rank " << rank;
      for (std::size_t i : front) remaining.erase(i);
      covered += front.size();
      ++rank;
    }
    EXPECT_EQ(fronts.size(), rank);
    EXPECT_EQ(covered, pts.size());
  }
}

TEST(CrowdingDistance, MatchesTheFormulaOnAHandExample) {
  // Objective 0 range 3, objective 1 range 6.
  const std::vector<Point2> pts = {{0, 6}, {1, 3}, {2, 1}, {3, 0}};
  const auto d = crowding_distance(pts, {0, 1, 2, 3});
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(d[0], inf);
  EXPECT_EQ(d[3], inf);
  EXPECT_NEAR(d[1], (2.0 - 0.0) / 3 + (6.0 - 1.0) / 6, 1e-15);
  EXPECT_NEAR(d[2], (3.0 - 1.0) / 3 + (3.0 - 0.0) / 6, 1e-15);
  // A constant objective contributes nothing.
  const std::vector<Point2> flat = {{1, 5}, {2, 5}, {4, 5}};
  const auto f = crowding_distance(flat, {0, 1, 2});
  EXPECT_NEAR(f[1], (4.0 - 1.0) / 3.0, 1e-15);
}

TEST(ParetoArchive, HoldsExactlyTheNonDominatedUniquePointsOffered) {
  Rng rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const auto pts = random_points(rng, 1 + trial % 80, trial % 2 == 0);
    ParetoArchive<int> archive;
    for (std::size_t i = 0; i < pts.size(); ++i) archive.offer(pts[i], static_cast<int>(i));
    std::set<Point2> expected;
    for (const auto& p : pts) {
      bool dominated = false;
      for (const auto& q : pts) dominated = dominated || dominates(q, p);
      if (!dominated) expected.insert(p);
    }
    std::set<Point2> got;
    for (const auto& e : archive.entries()) {
      got.insert(e.point);
      EXPECT_EQ(pts[e.value], e.point);
      // The first of equal points is kept.
      EXPECT_EQ(std::find(pts.begin(), pts.end(), e.point) - pts.begin(), e.value);
    }
    EXPECT_EQ(got, expected);
    EXPECT_EQ(archive.size(), expected.size());
    EXPECT_NEAR(archive.hypervolume({6, 8}), hypervolume(pts, {6, 8}), 1e-12);
  }
}

}  // namespace
}  // namespace rdopt::solver
