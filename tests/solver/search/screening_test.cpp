#include "rdopt/solver/search/screening.hpp"

#include <gtest/gtest.h>

namespace rdopt::solver {
namespace {

TEST(ChooseScreened, HalfGoesToPreScreenedStructuresRoundTheDofLevelsTheRestToBredChildrenByEpsilon) {
  // Candidates 0-3 bred, 4-9 pre-screened (DOF 4, 4, 3, 2, 2, 4).
  const std::vector<double> eps = {0.05, 0.01, 0.30, 0.02, 0.00, 0.03, 0.20, 0.50, 0.40, 0.04};
  const std::vector<int> dof = {5, 6, 5, 5, 4, 4, 3, 2, 2, 4};
  auto chosen = [&](std::size_t count) {
    std::vector<std::size_t> c = choose_screened(eps, dof, 4, count);
    return std::set<std::size_t>(c.begin(), c.end());
  };
  // Count 6: the pool's 3 go one per DOF level (the best 2-DOF one, 8 at 0.40
  // beats 7 at 0.50, even though every bred child has a smaller epsilon), the
  // bred children's 3 by epsilon (1, 3, 0; not 2).
  EXPECT_EQ(chosen(6), (std::set<std::size_t>{4, 6, 8, 1, 3, 0}));
  // Count 8: the pool's 4 are its three level-bests and then the second best
  // at the lowest level (7 before 5: round the levels, not by epsilon).
  EXPECT_EQ(chosen(8), (std::set<std::size_t>{4, 6, 8, 7, 1, 3, 0, 2}));
  // Count 1: the share is at least one, and it is the pool's.
  EXPECT_EQ(chosen(1), (std::set<std::size_t>{8}));
  // Returned in epsilon order.
  const std::vector<std::size_t> order = choose_screened(eps, dof, 4, 6);
  EXPECT_EQ(order, (std::vector<std::size_t>{4, 1, 3, 0, 6, 8}));
  // With no pre-screened structures left the bred children get everything;
  // with too few bred children the pool fills in by epsilon.
  const std::vector<double> bred_only = {0.3, 0.1, 0.2};
  EXPECT_EQ(choose_screened(bred_only, {5, 5, 5}, 3, 2), (std::vector<std::size_t>{1, 2}));
  const std::vector<double> few_bred = {0.3, 0.1, 0.2, 0.0, 0.05};
  EXPECT_EQ(choose_screened(few_bred, {5, 3, 3, 3, 2}, 1, 4), (std::vector<std::size_t>{3, 4, 1, 0}));
}

}  // namespace
}  // namespace rdopt::solver
