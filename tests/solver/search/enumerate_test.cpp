#include "solver/search/enumerate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "solver/front/search_result.hpp"
#include "solver/core/structure.hpp"
#include "fixtures/problems.hpp"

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

  const double tol = task_tolerance(p, o.solve.ik.tolerance)[0];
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

// A run stopped after its second gap-filling round, resumed from what it
// stored, takes the stored fills in their rounds and solves only the rest: it
// ends with the uninterrupted run's front (same points, same designs).
TEST(Enumerate, AResumedRunReplaysItsStoredFillRoundsToTheUninterruptedFront) {
  const problems::Problem p = testing::two_module_problem();
  EnumerateOptions o;
  o.workers = 2;
  o.fill_rounds = 4;
  o.fill_jobs = 2;
  std::map<std::string, StructureFront> stored;
  std::vector<std::vector<std::string>> batches;
  o.on_batch = [&](const std::vector<StructureFront>& fronts, const std::vector<std::string>& keys) {
    ASSERT_EQ(fronts.size(), keys.size());
    for (std::size_t i = 0; i < fronts.size(); ++i) EXPECT_TRUE(stored.emplace(keys[i], fronts[i]).second) << keys[i];
    batches.push_back(keys);
  };
  const EnumerationResult whole = enumerate_structures(p, o);
  ASSERT_TRUE(whole.complete);
  ASSERT_GE(whole.fill_rounds, 3) << "too few fill rounds to stop in between";

  // What the store held when the run stopped after fill round 1 (0-based).
  std::map<std::string, StructureFront> done;
  std::size_t fill_batches = 0, fills_before = 0;
  for (const auto& keys : batches) {
    const bool fill = keys.front().find('#') != std::string::npos;
    if (fill && fill_batches++ >= 2) break;
    for (const auto& k : keys) {
      done.emplace(k, stored.at(k));
      fills_before += fill;
    }
  }
  ASSERT_GT(fills_before, 0u);
  o.done = done;
  std::set<std::string> solved_again;
  o.on_batch = [&](const std::vector<StructureFront>&, const std::vector<std::string>& keys) {
    for (const auto& k : keys) solved_again.insert(k);
  };
  const EnumerationResult resumed = enumerate_structures(p, o);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.solved, 0u);
  EXPECT_EQ(resumed.fills_resumed, fills_before);
  EXPECT_EQ(resumed.fill_rounds, whole.fill_rounds);
  for (const auto& k : solved_again) EXPECT_FALSE(done.count(k)) << k << " solved again";
  EXPECT_EQ(solved_again.size(), stored.size() - done.size());

  // The archive lists entries as offered (the resumed run offers the stored
  // whole fronts in key order): compare them sorted.
  auto front = [](const EnumerationResult& r) {
    std::vector<std::pair<Point2, std::vector<double>>> v;
    for (const auto& e : r.search.archive.entries()) v.emplace_back(e.point, e.value.design.lengths);
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(front(whole), front(resumed));
}

}  // namespace
}  // namespace rdopt::solver
