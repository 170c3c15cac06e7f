// The hybrid's genetic operators: random genomes (their joint count uniform
// in 1..N, as documented), children of ranked parents, and their seeds.
#include "rdopt/solver/search/breeding.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "fixtures/paper_space.hpp"
#include "fixtures/problems.hpp"

namespace rdopt::solver {
namespace {

int jointed(const model::Structure& g) {
  return static_cast<int>(std::count_if(g.begin(), g.end(), [](model::ModuleType t) { return testing::dof(t) > 0; }));
}

TEST(Breeder, RandomGenomesHaveAJointCountUniformInOneToN) {
  Breeder breeder(testing::paper_space(), 6, 0.9, 11);
  std::map<int, int> count;
  const int draws = 6000;
  for (int i = 0; i < draws; ++i) {
    const model::Structure g = breeder.random_genome();
    ASSERT_EQ(g.size(), 6u);
    ++count[jointed(g)];
  }
  // Each of 1..6 jointed modules 1000 times expected; 5 sigma of a binomial (sd 28.9) is 144.
  ASSERT_EQ(count.size(), 6u);
  for (int k = 1; k <= 6; ++k) EXPECT_NEAR(count[k], draws / 6, 144) << k << " jointed modules";
}

TEST(Breeder, TheSameSeedBreedsTheSameGenomes) {
  Breeder a(testing::paper_space(), 6, 0.9, 3), b(testing::paper_space(), 6, 0.9, 3),
      c(testing::paper_space(), 6, 0.9, 4);
  std::vector<model::Structure> from_a, from_b, from_c;
  for (int i = 0; i < 50; ++i) {
    from_a.push_back(a.random_genome());
    from_b.push_back(b.random_genome());
    from_c.push_back(c.random_genome());
  }
  EXPECT_EQ(from_a, from_b);
  EXPECT_NE(from_a, from_c);
}

// A child of a single parent with no crossover differs from it by its one
// or two mutations: at most four modules (a swap of neighbours moves two).
TEST(Breeder, AChildIsItsParentMutatedOnceOrTwice) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  KnownStructures known(arm.catalog, {0, 0}, arm.reference_point);
  SearchResult out;
  StructureFront f;
  f.structure = testing::paper_space().canonicalize(testing::parse_structure("P R Y F S F"));
  known.add_structure("P R Y F S F", f, 0, 0, out);
  const Ranking ranking{{{1, 0}}, {0}};
  Breeder breeder(testing::paper_space(), 6, 0.0, 5);
  int changed = 0;
  for (int i = 0; i < 200; ++i) {
    const model::Structure child = breeder.child(ranking, known);
    ASSERT_EQ(child.size(), 6u);
    int differ = 0;
    for (std::size_t m = 0; m < 6; ++m) differ += child[m] != f.structure.types[m];
    EXPECT_LE(differ, 4);
    changed += differ > 0;
  }
  EXPECT_GT(changed, 150);  // a mutation may give the parent back (a swap of equal neighbours), rarely
}

}  // namespace
}  // namespace rdopt::solver
