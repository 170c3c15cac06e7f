#include "solver/enumerate.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "solver/search.hpp"
#include "solver/structure.hpp"
#include "test_problems.hpp"

namespace rdopt::solver {
namespace {

// The first gap-filling round polishes exactly the structures of the front the
// structure pass left that miss a target (counted here from a run without gap
// filling: the structure pass is the same), and filling only adds points.
TEST(Enumerate, TheFirstFillRoundPolishesEveryFrontStructureThatMissesATarget) {
  const problems::Problem p = testing::two_module_problem();
  EnumerateOptions o;
  o.workers = 2;
  o.fill_rounds = 0;
  const EnumerationResult bare = enumerate_structures(p, o);
  ASSERT_TRUE(bare.complete);
  EXPECT_EQ(bare.polished, 0u);

  const double tol = task_tolerance(p, o.inner.ik)[0];
  std::map<std::string, double> best;  // most accurate front point per structure, inside the reference box
  for (const auto& e : bare.search.archive.entries()) {
    if (!(e.point[0] < p.reference_point[0] && e.point[1] < p.reference_point[1])) continue;
    const std::string key = canonicalize(e.value.design.types).key();
    const auto it = best.find(key);
    if (it == best.end() || e.point[0] < it->second) best[key] = e.point[0];
  }
  std::size_t missing = 0;
  for (const auto& [key, e_task] : best) missing += e_task > tol;
  ASSERT_GT(missing, 0u) << "every front structure reaches every target: nothing to polish";

  o.fill_rounds = 1;
  const EnumerationResult filled = enumerate_structures(p, o);
  EXPECT_EQ(filled.polished, missing);
  EXPECT_EQ(filled.solved, bare.solved);
  EXPECT_GE(filled.search.archive.hypervolume(p.reference_point), bare.search.archive.hypervolume(p.reference_point));
}

}  // namespace
}  // namespace rdopt::solver
