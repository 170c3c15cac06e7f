#include "fixtures/paper_space.hpp"
#include "rdopt/solver/inner/warm_start.hpp"

#include <gtest/gtest.h>

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

TEST(MapSolution, CarriesLengthsAndJointsAcrossTypes) {
  Eigen::VectorXd q(4);
  q << 0.5, 0.1, -0.2, 0.3;  // P: 0.5, S: 0.1, O: (-0.2, 0.3)
  const Solution w = map_solution(*rdopt::testing::paper(), parse_structure("P S O F"), {0.2, 0.3, 0.2, 0.05}, {q},
                                  parse_structure("O S P F"));
  ASSERT_EQ(w.q.size(), 1u);
  ASSERT_EQ(w.q[0].size(), 4);
  EXPECT_DOUBLE_EQ(w.q[0][0], 0.0);  // P -> O: the pitch goes to O's second axis
  EXPECT_DOUBLE_EQ(w.q[0][1], 0.5);
  EXPECT_DOUBLE_EQ(w.q[0][2], 0.1);  // S -> S
  EXPECT_DOUBLE_EQ(w.q[0][3], 0.3);  // O -> P: O's pitch
  EXPECT_EQ(w.lengths, (std::vector<double>{0.2, 0.3, 0.2, 0.05}));
}

}  // namespace
}  // namespace rdopt::solver
