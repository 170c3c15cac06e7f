#include "rdopt/solver/search/prescreen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fixtures/problems.hpp"

namespace rdopt::solver {
namespace {

// One screen request, as the hybrid's screen function would receive it.
struct Request {
  std::set<int> dofs;
  std::size_t structures = 0;
  int max_starts = 0;
  std::size_t lengths_each = 0;  // length vectors of its first structure
};

// The pre-screen on ARM with the default policy, its screens recorded
// instead of run: one DOF level per generation from generation 1, each with
// every canonical structure of the level and the IK starts it affords.
TEST(Prescreen, ScreensOneDofLevelPerGenerationWithTheStartsItAffords) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const StructureSpace space(arm.catalog, arm.types);
  const PrescreenPolicy policy;  // levels 2-4 from generation 1, 2 starts, 150,000 pose solves, 6 at most
  Prescreen prescreen(arm, space, policy);
  KnownStructures known(arm.catalog, {1e-6, 0.0}, arm.reference_point);
  Screening screening(arm, IkOptions{}, 1);
  std::vector<Request> requests;
  const Prescreen::ScreenFn record = [&](const std::vector<const CanonicalStructure*>& structures,
                                         const Screening::LengthsOf& lengths_of, int max_starts) {
    if (structures.empty()) return;  // the rescreen asks with none: nothing of a level was screened
    Request r;
    for (const CanonicalStructure* c : structures) r.dofs.insert(c->dof());
    r.structures = structures.size();
    r.max_starts = max_starts;
    r.lengths_each = lengths_of(*structures[0]).size();
    requests.push_back(r);
  };
  auto level_size = [&](int dof) {
    std::size_t n = 0;
    for (const CanonicalStructure& c : space.canonical_structures(arm.num_modules, dof)) n += c.dof() == dof;
    return n;
  };

  prescreen.run(0, known, {}, screening, record);
  EXPECT_TRUE(requests.empty()) << "generation 0 breeds alone";
  for (int generation = 1; generation <= 4; ++generation) prescreen.run(generation, known, {}, screening, record);
  // Levels 2, 3, 4 (the rescreen finds nothing screened: the recorder screens nothing); 5 is past max_dof.
  ASSERT_EQ(requests.size(), 3u);
  std::size_t pending = 0;
  for (int k = 0; k < 3; ++k) {
    const int dof = 2 + k;
    SCOPED_TRACE(dof);
    EXPECT_EQ(requests[k].dofs, std::set<int>{dof});
    EXPECT_EQ(requests[k].structures, level_size(dof));
    EXPECT_EQ(requests[k].lengths_each, 3u) << "three scales; no solved relative yet";
    pending += level_size(dof);
  }
  // Levels 2 and 3 take the relative's lengths and the policy's 2 starts; level
  // 4 as many as 150,000 pose solves pay for at 3 scales x 7 targets per start.
  EXPECT_EQ(requests[0].max_starts, 2);
  EXPECT_EQ(requests[1].max_starts, 2);
  const double affordable = std::floor(150000.0 / (3.0 * static_cast<double>(level_size(4)) * 7.0));
  EXPECT_EQ(requests[2].max_starts, static_cast<int>(std::clamp(affordable, 2.0, 6.0)));
  EXPECT_EQ(prescreen.level_starts(4), requests[2].max_starts);
  EXPECT_EQ(prescreen.pending().size(), pending);
}

}  // namespace
}  // namespace rdopt::solver
