#include "fixtures/paper_space.hpp"
#include "rdopt/solver/search/enumerate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/parallel/jobs.hpp"
#include "rdopt/solver/parallel/process_pool.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "fixtures/problems.hpp"
#include "fixtures/stores.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

std::set<std::string> keys_of(const testing::MapStore& store) {
  std::set<std::string> keys;
  for (const auto& [key, reply] : store.rows) keys.insert(key);
  return keys;
}

// The same front points, in the same order, from the same lengths.
void expect_same_front(const EnumerationResult& x, const EnumerationResult& y) {
  const auto& a = x.search.archive.entries();
  const auto& b = y.search.archive.entries();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].point, b[i].point) << i;
    EXPECT_EQ(a[i].value.design.lengths, b[i].value.design.lengths) << i;
  }
}

// The first gap-filling round polishes exactly the structures of the front the
// structure pass left that miss a target (counted here from a run without gap
// filling: the structure pass is the same), and filling only adds points.
TEST(Enumerate, TheFirstFillRoundPolishesEveryFrontStructureThatMissesATarget) {
  const problems::Problem p = testing::two_module_problem();
  EnumerateOptions o;
  o.run.workers = 2;
  o.fill_rounds = 0;
  const EnumerationResult bare = enumerate_structures(p, o);
  ASSERT_TRUE(bare.complete);
  EXPECT_EQ(bare.polished, 0u);

  const double tol = task_tolerance(p, o.solve.ik.tolerance)[0];
  std::map<std::string, double> best;  // most accurate front point per structure, inside the reference box
  for (const auto& e : bare.search.archive.entries()) {
    if (!(e.point[0] < p.reference_point[0] && e.point[1] < p.reference_point[1])) continue;
    const std::string key = rdopt::testing::paper_space().canonicalize(e.value.design.types).key();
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

// A pool that runs every spare a batch offers (as if every batch ended on a
// long job), beside the ones it must run.
class EverySpareRuns final : public WorkerPool {
 public:
  explicit EverySpareRuns(const problems::Problem& p)
      : inner_(2, [&p](const std::string& job) { return run_job(p, job); }) {}
  int size() const override { return inner_.size(); }
  std::vector<std::string> run(const std::vector<std::string>& jobs, std::optional<Clock::time_point> stop_at,
                               const OnReply& on_reply, std::size_t required) override {
    spares += static_cast<long long>(jobs.size() - std::min(required, jobs.size()));
    return inner_.run(jobs, stop_at, on_reply);
  }
  long long spares = 0;

 private:
  ProcessPool inner_;
};

// Spares change when structures are solved, never what is solved: with every
// spare run, and with none, the same structures are solved and pruned, the
// store holds the same jobs and the front is the same; the spares of one
// batch are used by the next where its front left the jobs unchanged.
TEST(Enumerate, SparesSolvedAheadLeaveTheFrontAndTheStoreAsWithout) {
  const problems::Problem p = testing::two_module_problem();
  EnumerateOptions o;
  o.run.workers = 2;
  o.batch = 4;  // several batches on 2 modules' structures
  o.fill_rounds = 2;
  o.spares = false;
  testing::MapStore plain_store;
  o.run.store = &plain_store;
  const EnumerationResult plain = enumerate_structures(p, o);
  ASSERT_TRUE(plain.complete);
  EXPECT_EQ(plain.spares_run, 0);

  o.spares = true;
  EverySpareRuns pool(p);
  o.run.pool = &pool;
  testing::MapStore store;
  o.run.store = &store;
  const EnumerationResult ahead = enumerate_structures(p, o);
  ASSERT_TRUE(ahead.complete);
  EXPECT_GT(pool.spares, 0);
  EXPECT_EQ(ahead.spares_run, pool.spares);
  EXPECT_GT(ahead.spares_used, 0);
  EXPECT_LE(ahead.spares_used, ahead.spares_run);
  EXPECT_EQ(ahead.solved, plain.solved);
  EXPECT_EQ(ahead.pruned, plain.pruned);
  EXPECT_EQ(ahead.resumed, 0u);
  EXPECT_EQ(keys_of(store), keys_of(plain_store));
  expect_same_front(plain, ahead);
}

// A run stopped after its second gap-filling round, resumed from its store,
// replays the enumeration taking every stored reply and solves only the rest:
// it ends with the uninterrupted run's front, and its store with the same jobs.
TEST(Enumerate, AResumedRunTakesItsStoredRepliesAndEndsWithTheUninterruptedFront) {
  const problems::Problem p = testing::two_module_problem();
  EnumerateOptions o;
  o.run.workers = 2;
  o.fill_rounds = 4;
  o.fill_jobs = 2;
  testing::MapStore whole_store;
  o.run.store = &whole_store;
  const EnumerationResult whole = enumerate_structures(p, o);
  ASSERT_TRUE(whole.complete);
  ASSERT_GE(whole.fill_rounds, 3) << "too few fill rounds to stop in between";
  const std::size_t structure_batches = whole.search.history.size() - static_cast<std::size_t>(whole.fill_rounds);

  testing::MapStore store;
  o.run.store = &store;
  std::size_t batches = 0;
  o.run.on_progress = [&](const SearchProgress&) { return ++batches < structure_batches + 2; };
  const EnumerationResult stopped = enumerate_structures(p, o);
  EXPECT_FALSE(stopped.complete);
  EXPECT_EQ(stopped.fill_rounds, 2);
  const std::size_t stored_before = store.rows.size();

  o.run.on_progress = nullptr;
  const EnumerationResult resumed = enumerate_structures(p, o);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.solved, 0u);
  EXPECT_EQ(resumed.resumed, whole.solved);
  EXPECT_GT(resumed.fills_resumed, 0u);
  EXPECT_EQ(resumed.resumed + resumed.fills_resumed, stored_before);
  EXPECT_EQ(resumed.fill_rounds, whole.fill_rounds);
  EXPECT_EQ(keys_of(store), keys_of(whole_store));
  expect_same_front(whole, resumed);
}

// An enumeration in three parts solves or prunes every canonical structure in
// exactly one part, and the union of the parts' fronts is the whole
// enumeration's front (the same hypervolume to 1e-6 relative).
TEST(Enumerate, ItsPartsCoverEveryStructureOnceAndTheirUnionIsTheWholeFront) {
  const problems::Problem p = testing::two_module_problem();
  EnumerateOptions o;
  o.run.workers = 2;
  const EnumerationResult whole = enumerate_structures(p, o);
  ASSERT_TRUE(whole.complete);
  EXPECT_EQ(whole.in_part, whole.total);

  ParetoArchive<DesignResult> merged(whole.search.archive.tolerance());
  std::set<std::string> seen;
  std::size_t in_parts = 0, pruned = 0;
  for (int part = 0; part < 3; ++part) {
    o.part = part;
    o.parts = 3;
    const EnumerationResult r = enumerate_structures(p, o);
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(r.total, whole.total);
    EXPECT_EQ(r.in_part, (whole.total + 2 - static_cast<std::size_t>(part)) / 3) << part;
    in_parts += r.in_part;
    pruned += r.pruned;
    EXPECT_EQ(r.search.structures.size() + r.pruned, r.in_part) << part;
    for (const auto& s : r.search.structures) EXPECT_TRUE(seen.insert(s.canonical).second) << s.canonical;
    for (const auto& e : r.search.archive.entries()) merged.offer(e.point, e.value);
  }
  EXPECT_EQ(in_parts, whole.total);
  EXPECT_EQ(seen.size() + pruned, whole.total);
  const double hv = whole.search.archive.hypervolume(p.reference_point);
  EXPECT_NEAR(merged.hypervolume(p.reference_point), hv, 1e-6 * hv);

  o.part = 3;
  EXPECT_THROW(enumerate_structures(p, o), std::invalid_argument);
}

// A structure whose best conceivable point lies beyond the reference point's
// E_design cannot add to the hypervolume: the enumeration prunes every one
// (counted here from the structure space), and its front's hypervolume is
// the unpruned enumeration's (no gap filling in either: the structure pass
// solves the same structures below the box's edge, in the same order).
TEST(Enumerate, PrunesTheStructuresWhoseBestPointLiesOutsideTheReferenceBox) {
  problems::Problem p = testing::two_module_problem();
  EnumerateOptions o;
  o.run.workers = 2;
  o.fill_rounds = 0;
  const EnumerationResult whole = enumerate_structures(p, o);
  p.reference_point = {6.0, 2.5};
  const EnumerationResult boxed = enumerate_structures(p, o);
  std::size_t outside = 0;
  for (const CanonicalStructure& c : rdopt::testing::paper_space().all_canonical_structures(2)) {
    outside += c.min_design_cost() >= 2.5;
  }
  ASSERT_GT(outside, 0u);
  EXPECT_GE(boxed.pruned, outside);
  EXPECT_EQ(boxed.solved + boxed.pruned, whole.solved + whole.pruned);
  const auto inside = std::count_if(whole.search.structures.begin(), whole.search.structures.end(),
                                    [](const StructureRecord& s) { return s.dof <= 2; });
  EXPECT_EQ(boxed.solved, static_cast<std::size_t>(inside));
  for (const auto& s : boxed.search.structures) EXPECT_LE(s.dof, 2) << s.canonical;
  EXPECT_DOUBLE_EQ(boxed.search.archive.hypervolume(p.reference_point),
                   whole.search.archive.hypervolume(p.reference_point));
}

// The two-module problem behind a ball and above a floor (see below).
problems::Problem behind_a_ball() {
  problems::Problem p = testing::two_module_problem();
  model::Obstacle ball;
  ball.name = "ball";
  ball.shape = model::Obstacle::Shape::kSphere;
  ball.radius = 0.05;
  ball.X_WO.translation() = Eigen::Vector3d(-0.12, 0, 0.1);
  model::Obstacle floor;
  floor.name = "floor";
  floor.shape = model::Obstacle::Shape::kPlane;
  floor.normal = Eigen::Vector3d::UnitZ();
  floor.offset = -0.02;
  p.workcell.obstacles = {ball, floor};
  return p;
}

// Points found elsewhere bound as the run's own front: given the whole
// enumeration's front, a second enumeration prunes more structures, and the
// union of the two fronts is the first; a point that is not finite is refused.
TEST(Enumerate, ABoundFrontPrunesAsTheRunsOwnFrontAndTheUnionIsUnchanged) {
  const problems::Problem p = behind_a_ball();
  EnumerateOptions o;
  o.run.workers = 2;
  o.fill_rounds = 0;
  const EnumerationResult whole = enumerate_structures(p, o);
  o.bound_front = whole.search.archive.points();
  const EnumerationResult bounded = enumerate_structures(p, o);
  EXPECT_GT(bounded.pruned + bounded.pruned_by_relaxation, whole.pruned + whole.pruned_by_relaxation);
  EXPECT_LT(bounded.solved, whole.solved);
  std::vector<Point2> both = whole.search.archive.points();
  for (const Point2& q : bounded.search.archive.points()) both.push_back(q);
  // The union is the whole front's hypervolume (a structure solved from other
  // warm starts comes out at most a hair better: 5.5e-10 here).
  const double whole_hv = whole.search.archive.hypervolume(p.reference_point);
  EXPECT_GE(hypervolume(both, p.reference_point), whole_hv);
  EXPECT_NEAR(hypervolume(both, p.reference_point), whole_hv, 1e-8);
  o.bound_front = {{0.1, std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(enumerate_structures(p, o), std::invalid_argument);
}

// With a workcell, a structure whose front without it the front already
// dominates (its staircase's lower corners) is pruned after that cheap
// solve: the two-module problem behind a ball and above a floor,
// enumerated both ways. The relaxation prunes structures
// the plain enumeration solves held and finds dominated, and the front is
// the same: every pruned structure's held front adds nothing to it.
TEST(Enumerate, TheRelaxationPrunesStructuresWhoseObstacleFreeFrontTheFrontDominates) {
  const problems::Problem p = behind_a_ball();
  EnumerateOptions o;
  o.run.workers = 2;
  o.fill_rounds = 0;
  o.relaxation_bound = false;
  const EnumerationResult held = enumerate_structures(p, o);
  o.relaxation_bound = true;
  const EnumerationResult relaxed = enumerate_structures(p, o);
  EXPECT_EQ(held.pruned_by_relaxation, 0u);
  EXPECT_GT(relaxed.pruned_by_relaxation, 0u);
  EXPECT_EQ(relaxed.solved + relaxed.pruned + relaxed.pruned_by_relaxation, held.solved + held.pruned);
  EXPECT_LT(relaxed.solved, held.solved);
  EXPECT_NEAR(relaxed.search.archive.hypervolume(p.reference_point), held.search.archive.hypervolume(p.reference_point),
              1e-9);
}

}  // namespace
}  // namespace rdopt::solver
