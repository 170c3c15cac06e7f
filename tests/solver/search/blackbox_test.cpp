#include "fixtures/paper_space.hpp"
#include "rdopt/solver/search/blackbox.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "fixtures/problems.hpp"
#include "rdopt/solver/support/clock.hpp"
#include "fixtures/stores.hpp"
#include "rdopt/solver/front/verify.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

const problems::Problem& arm() { return testing::shipped_problem("arm"); }

TEST(BlackBox, GenomeEncodingFollowsTheSpec) {
  const Genome g{{0, 2, 5}, {0.0, 0.5, 1.0}};
  const model::Design d = decode_genome(arm(), g);
  EXPECT_EQ(rdopt::testing::format_structure(d.types), "R Y F");
  EXPECT_DOUBLE_EQ(d.lengths[0], 0.1);                // R: 0.1 + 0.4 * 0
  EXPECT_DOUBLE_EQ(d.lengths[1], 0.01 + 0.49 * 0.5);  // Y
  EXPECT_DOUBLE_EQ(d.lengths[2], 0.5);                // F
  const Genome back = encode_design(arm(), d);
  EXPECT_EQ(back.categorical, g.categorical);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back.real[i], g.real[i], 1e-15);
}

TEST(BlackBox, ItsFrontVerifiesAndItsTrialsAreConsistent) {
  const SearchResult s = run_blackbox(arm(), {.budget = {.count = 520}, .run = {.workers = 2, .seed = 3}});
  ASSERT_EQ(s.trials.size(), 520u);  // the last generation cut to the budget
  EXPECT_EQ(s.trials.back().generation, 10);
  const RunResult run = s.to_run_result(arm(), "blackbox", 3);
  const VerifyReport rep = verify(run, arm());
  EXPECT_TRUE(rep.ok()) << (rep.problems.empty() ? "" : rep.problems.front());
  EXPECT_GT(run.hypervolume, 20.0);
  // Duplicates are served from the cache with the first evaluation's values.
  std::map<std::pair<std::string, std::vector<double>>, Point2> seen;
  long long cached = 0;
  for (const TrialRecord& t : s.trials) {
    const auto key = std::make_pair(rdopt::testing::format_structure(t.design.types), t.design.lengths);
    if (t.cached) {
      ++cached;
      ASSERT_TRUE(seen.count(key));
      EXPECT_EQ(seen[key], (Point2{t.e_task, t.e_design}));
    } else {
      EXPECT_FALSE(seen.count(key));
      seen[key] = {t.e_task, t.e_design};
    }
  }
  EXPECT_EQ(cached + s.evaluations, 520);
  // Every trial's values are its design's own evaluation.
  for (std::size_t i = 0; i < s.trials.size(); i += 97) {
    const DesignResult again = evaluate_design(arm(), s.trials[i].design, {.seed = mix_seed(3, 0x494b)});
    EXPECT_EQ(again.e_task, s.trials[i].e_task);
    EXPECT_EQ(again.e_design, s.trials[i].e_design);
  }
  // The hypervolume history never decreases.
  for (std::size_t i = 1; i < s.history.size(); ++i) {
    EXPECT_GE(s.history[i].hypervolume, s.history[i - 1].hypervolume);
  }
}

TEST(BlackBox, SameSeedSameFrontWithAnyNumberOfWorkers) {
  const SearchResult a = run_blackbox(arm(), {.budget = {.count = 300}, .run = {.workers = 1, .seed = 9}});
  const SearchResult b = run_blackbox(arm(), {.budget = {.count = 300}, .run = {.workers = 2, .seed = 9}});
  const SearchResult c = run_blackbox(arm(), {.budget = {.count = 300}, .run = {.workers = 2, .seed = 10}});
  ASSERT_EQ(a.trials.size(), b.trials.size());
  for (std::size_t i = 0; i < a.trials.size(); ++i) {
    EXPECT_EQ(a.trials[i].design.lengths, b.trials[i].design.lengths);
    EXPECT_EQ(a.trials[i].e_task, b.trials[i].e_task);
  }
  RunResult ra = a.to_run_result(arm(), "blackbox", 9), rb = b.to_run_result(arm(), "blackbox", 9);
  ra.wall_time_s = rb.wall_time_s = 0;
  EXPECT_EQ(to_json(ra), to_json(rb));  // the whole front file, byte for byte
  ASSERT_EQ(ra.designs.size(), rb.designs.size());
  for (std::size_t i = 0; i < ra.designs.size(); ++i) {
    EXPECT_EQ(ra.designs[i].e_task, rb.designs[i].e_task);
    for (std::size_t t = 0; t < ra.designs[i].targets.size(); ++t) {
      EXPECT_EQ(ra.designs[i].targets[t].q, rb.designs[i].targets[t].q);
    }
  }
  EXPECT_EQ(ra.hypervolume, rb.hypervolume);
  EXPECT_NE(a.trials.back().design.lengths, c.trials.back().design.lengths);
}

using testing::MapStore;

TEST(BlackBox, ItsStoreKeepsJointVectorsOnlyForArchivedDesignsAndReplaysExactly) {
  MapStore store;
  const SearchResult first =
      run_blackbox(arm(), {.budget = {.count = 1500}, .run = {.workers = 2, .seed = 5, .store = &store}});
  ASSERT_EQ(static_cast<long long>(store.rows.size()), first.evaluations);
  // Objectives-only records: no joint vectors (a count of 0) and two doubles.
  // The rest hold joint vectors: as many as the designs that entered the
  // archive when computed, at least those still on the front.
  long long small = 0;
  for (const auto& [k, v] : store.rows) small += v.size() == 3 * 8;
  const long long with_joints = first.evaluations - small;
  EXPECT_GE(with_joints, static_cast<long long>(first.archive.size()));
  EXPECT_LT(with_joints, first.evaluations / 4) << "most evaluations never enter the archive";
  // A replay takes every evaluation from the store and ends where the first run did.
  const SearchResult again =
      run_blackbox(arm(), {.budget = {.count = 1500}, .run = {.workers = 2, .seed = 5, .store = &store}});
  EXPECT_EQ(again.from_store, first.evaluations);
  ASSERT_EQ(again.trials.size(), first.trials.size());
  for (std::size_t i = 0; i < first.trials.size(); ++i) {
    ASSERT_EQ(again.trials[i].e_task, first.trials[i].e_task) << i;
    ASSERT_EQ(again.trials[i].e_design, first.trials[i].e_design) << i;
  }
  const RunResult a = first.to_run_result(arm(), "blackbox", 5), b = again.to_run_result(arm(), "blackbox", 5);
  ASSERT_EQ(a.designs.size(), b.designs.size());
  for (std::size_t i = 0; i < a.designs.size(); ++i) {
    EXPECT_EQ(a.designs[i].e_task, b.designs[i].e_task);
    ASSERT_EQ(a.designs[i].targets.size(), b.designs[i].targets.size());
    for (std::size_t t = 0; t < a.designs[i].targets.size(); ++t) {
      EXPECT_EQ(a.designs[i].targets[t].q, b.designs[i].targets[t].q);
    }
  }
  EXPECT_TRUE(verify(b, arm()).ok());
}

TEST(BlackBox, StopsWhenTheCallbackSaysSo) {
  int calls = 0;
  const SearchResult s = run_blackbox(
      arm(), {.budget = {.count = 10000}, .run = {.workers = 2, .seed = 1, .on_progress = [&](const SearchProgress& p) {
                                                    EXPECT_EQ(p.state().trials.size(),
                                                              static_cast<std::size_t>(p.trials));
                                                    return ++calls < 3;
                                                  }}});
  EXPECT_TRUE(s.stopped_early);
  EXPECT_EQ(s.trials.size(), 150u);
}

// A trial budget's front does not depend on the clock either.
TEST(BlackBox, ATrialBudgetsFrontDoesNotDependOnTheClock) {
  const SearchResult normal = run_blackbox(arm(), {.budget = {.count = 300}, .run = {.workers = 2, .seed = 2}});
  Clock::set_rate(100.0);
  const SearchResult fast = run_blackbox(arm(), {.budget = {.count = 300}, .run = {.workers = 2, .seed = 2}});
  Clock::set_rate(1.0);
  ASSERT_EQ(normal.archive.size(), fast.archive.size());
  for (std::size_t i = 0; i < normal.archive.size(); ++i) {
    EXPECT_EQ(normal.archive.entries()[i].point, fast.archive.entries()[i].point);
  }
}

// A run extended by a little time replays every stored evaluation first,
// however long the replay takes (the stored designs 0.6 s or more to read,
// against an extension of 0.2 s).
TEST(BlackBox, AnExtendedTimedRunReplaysItsWholeStoreFirst) {
  testing::MapStore store;
  // The run a trial budget (its store the same on any machine, a sanitizer's
  // too), the extension a time budget above its wall time.
  BlackBoxOptions o{.budget = {.count = 400}, .run = {.workers = 2, .seed = 4}};
  o.run.store = &store;
  const SearchResult first = run_blackbox(arm(), o);
  const auto stored = static_cast<long long>(store.rows.size());
  ASSERT_GT(stored, 100);
  o.budget.count = 0;
  testing::SlowStore slow(store, std::chrono::microseconds(std::max<long long>(300, 600000 / stored)));
  o.run.store = &slow;
  o.budget.seconds = first.wall_time_s + 0.2;
  o.run.elapsed_offset_s = first.wall_time_s;
  const SearchResult extended = run_blackbox(arm(), o);
  EXPECT_EQ(extended.from_store, stored);
  EXPECT_GE(extended.trials.size(), first.trials.size());
}

}  // namespace
}  // namespace rdopt::solver
