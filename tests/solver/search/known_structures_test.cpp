// The hybrid's and the enumeration's bookkeeping of solved structures, on
// fronts whose hypervolumes and distances are worked out by hand here.
#include "rdopt/solver/search/known_structures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fixtures/paper_space.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/search/breeding.hpp"

namespace rdopt::solver {
namespace {

const problems::Problem& arm() { return testing::shipped_problem("arm"); }

CanonicalStructure structure(const char* modules) {
  return testing::paper_space().canonicalize(testing::parse_structure(modules));
}

// A point of `s` at lengths 0.1 + 0.01 k, all joints at 0, claimed at (e_task, e_design).
DesignResult point(const CanonicalStructure& s, double e_task, double e_design, int k = 0) {
  const model::Design d{s.types, std::vector<double>(s.types.size(), 0.1 + 0.01 * k)};
  DesignResult r = recompute(
      arm(), d,
      std::vector<Eigen::VectorXd>(arm().targets.size(), Eigen::VectorXd::Zero(arm().catalog->joint_count(s.types))));
  r.e_task = e_task;
  r.e_design = e_design;
  return r;
}

StructureFront front_of(const CanonicalStructure& s, std::vector<DesignResult> points) {
  StructureFront f;
  f.structure = s;
  f.points = std::move(points);
  return f;
}

// A: (1, 2) and (3, 1); B: (2, 1.5); C: (5, 5), dominated. Reference (6, 8).
struct ThreeStructures {
  CanonicalStructure a = structure("P F F F F F"), b = structure("R F F F F F"), c = structure("Y P F F F F");
  KnownStructures known{problems::paper_catalog(), {0, 0}, {6, 8}};
  SearchResult out;
  ThreeStructures() {
    known.add_structure("P F F F F F", front_of(a, {point(a, 3, 1, 0), point(a, 1, 2, 1)}), 0, 0.1, out);
    known.add_structure("R F F F F F", front_of(b, {point(b, 2, 1.5)}), 0, 0.2, out);
    known.add_structure("Y P F F F F", front_of(c, {point(c, 5, 5)}), 1, 0.3, out);
  }
};

TEST(KnownStructures, KeepsEveryStructuresPointsAndTheFrontTheyMake) {
  ThreeStructures t;
  EXPECT_EQ(t.known.size(), 3u);
  EXPECT_EQ(t.known.find(t.b.key()), std::optional<std::size_t>(1));
  EXPECT_FALSE(t.known.contains(structure("S F F F F F").key()));
  EXPECT_EQ(t.out.trials.size(), 4u);      // every point offered is a trial
  EXPECT_EQ(t.out.structures.size(), 3u);  // and every structure a record
  std::vector<std::pair<Point2, std::size_t>> front;
  for (const auto& e : t.known.archive().entries()) front.push_back({e.point, e.value.second});
  std::sort(front.begin(), front.end());
  EXPECT_EQ(front, (std::vector<std::pair<Point2, std::size_t>>{{{1, 2}, 0}, {{2, 1.5}, 1}, {{3, 1}, 0}}));
  EXPECT_EQ(t.known.front().size(), 3u);
  // 1*6 + 1*6.5 + 3*7 by hand.
  EXPECT_DOUBLE_EQ(t.known.archive().hypervolume({6, 8}), 33.5);
  // A gap fill's point joins its structure and the front.
  t.known.add_points(2, front_of(t.c, {point(t.c, 0.5, 3, 2)}), 2, 0.4, t.out);
  EXPECT_EQ(t.known[2].points.size(), 2u);
  EXPECT_EQ(t.known.archive().size(), 4u);
}

TEST(KnownStructures, RanksByExclusiveHypervolumeThenByDistanceToTheFront) {
  ThreeStructures t;
  const Ranking r = rank(t.known, {6, 8}, 2);
  ASSERT_EQ(r.fitness.size(), 3u);
  EXPECT_DOUBLE_EQ(r.fitness[0].contribution, 33.5 - 26.0);  // without A: (6-2)*(8-1.5)
  EXPECT_DOUBLE_EQ(r.fitness[1].contribution, 33.5 - 33.0);  // without B: 2*6 + 3*7
  EXPECT_EQ(r.fitness[2].contribution, 0.0);
  // C must improve by 3 in both objectives to leave the dominated region:
  // max over the front of min(5 - e_task, 5 - e_design), by brute force.
  double eps = -1;
  for (const Point2& p : std::vector<Point2>{{1, 2}, {2, 1.5}, {3, 1}})
    eps = std::max(eps, std::min(5 - p[0], 5 - p[1]));
  EXPECT_DOUBLE_EQ(r.fitness[2].distance, eps);
  EXPECT_EQ(r.parents, (std::vector<std::size_t>{0, 1}));  // the best two, best first
  EXPECT_TRUE(better({1, 0}, {0.5, 0}));
  EXPECT_TRUE(better({0, 1}, {0, 2}));
  EXPECT_FALSE(better({0, 2}, {0, 1}));
}

TEST(KnownStructures, WarmStartsComeFromTheNearestSolvedRelative) {
  ThreeStructures t;
  EXPECT_TRUE(KnownStructures(problems::paper_catalog(), {0, 0}).warm_starts(t.a, true).empty());
  // "P R F F F F" differs from A in one module, from B and C in two: A's
  // most accurate point (E_task 1, lengths 0.11), which is also its middle
  // one (points[1] of its two).
  const CanonicalStructure near_a = structure("P R F F F F");
  std::vector<Solution> w = t.known.warm_starts(near_a, true);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].lengths, std::vector<double>(6, 0.11));
  EXPECT_EQ(w[0].q.size(), arm().targets.size());
  // Two more points: the middle of four is points[2], lengths 0.15.
  t.known.add_points(0, front_of(t.a, {point(t.a, 2.8, 1.05, 5), point(t.a, 2.9, 1.02, 6)}), 1, 0.5, t.out);
  w = t.known.warm_starts(near_a, true);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].lengths, std::vector<double>(6, 0.11));
  EXPECT_EQ(w[1].lengths, std::vector<double>(6, 0.1 + 0.01 * 5));
  EXPECT_EQ(t.known.warm_starts(near_a, false).size(), 1u);
}

TEST(KnownStructures, AStructureTheFrontDominatesAtItsBestIsNotWorthSolving) {
  ThreeStructures t;
  // Its best conceivable point is (0, DOF + shortest total length).
  EXPECT_FALSE(t.known.dominated_by_bound(structure("P F F F F F")));  // (0, 1.05..): nothing dominates it
  t.known.add_points(0, front_of(t.a, {point(t.a, 0, 1.5, 3)}), 1, 0.5, t.out);
  EXPECT_TRUE(t.known.dominated_by_bound(structure("Y R P R P F")));  // five joints: (0, > 5)
  EXPECT_TRUE(t.known.dominated_by_bound(structure("O O O O F F")));  // eight: beyond the reference's 8
}

// The front's staircase: (3, 1), (2, 1.5), (1, 2) as (E_task, E_design). A
// structure's held front is no better than its relaxed one at any E_design,
// and falls as E_design grows: each held point lies above and right of a
// lower corner of the relaxed staircase, (t_0, least E_design) and
// (t_i+1, d_i). Where the front covers every corner, solving it held cannot
// add; covering the relaxed points alone is not enough.
TEST(KnownStructures, ARelaxedFrontRulesAStructureOutWhereTheFrontCoversItsLowerCorners) {
  ThreeStructures t;
  const CanonicalStructure s = structure("F P F F F F");
  const double least = s.min_design_cost();
  ASSERT_GT(least, 1.0);
  ASSERT_LT(least, 1.5);
  const auto relaxed = [&](std::vector<std::pair<double, double>> points) {
    std::vector<DesignResult> r;
    for (const auto& [e_task, e_design] : points) r.push_back(point(s, e_task, e_design));
    return front_of(s, r);
  };
  // Corners (3.5, least) under (3, 1), (2.5, 1.6) under (2, 1.5): ruled out.
  EXPECT_TRUE(t.known.dominated_by_relaxation(s, relaxed({{2.5, 2.2}, {3.5, 1.6}})));
  // A third point reaching 0.5: its corner (0.5, 2.2) is under nothing.
  EXPECT_FALSE(t.known.dominated_by_relaxation(s, relaxed({{3.5, 1.6}, {2.5, 2.2}, {0.5, 3.0}})));
  // Both points covered, (2.5, 1.6) by (2, 1.5) and (1.5, 2.5) by (1, 2), but
  // not the corner (2.5, least): a held point may lie there.
  EXPECT_FALSE(t.known.dominated_by_relaxation(s, relaxed({{2.5, 1.6}, {1.5, 2.5}})));
  // A point off the staircase, (3, 2.4) behind (2.5, 1.6), changes nothing.
  EXPECT_TRUE(t.known.dominated_by_relaxation(s, relaxed({{3.5, 1.6}, {2.5, 2.2}, {3.0, 2.4}})));
  // Beyond the reference's E_task 6 nothing counts; no points bound nothing.
  EXPECT_TRUE(t.known.dominated_by_relaxation(s, relaxed({{7.0, 1.2}})));
  EXPECT_FALSE(t.known.dominated_by_relaxation(s, relaxed({})));
}

}  // namespace
}  // namespace rdopt::solver
