#include "fixtures/paper_space.hpp"
#include "rdopt/solver/search/hybrid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <set>
#include <thread>
#include <unistd.h>

#include "fixtures/problems.hpp"
#include "fixtures/stores.hpp"
#include "rdopt/solver/support/clock.hpp"
#include "rdopt/solver/front/verify.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/front/front_file.hpp"
#include "rdopt/solver/parallel/jobs.hpp"
#include "rdopt/solver/parallel/process_pool.hpp"
#include "rdopt/solver/support/random.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

// Two modules: every canonical structure on a brute-force grid of lengths
// (with multi-start IK) gives a front the hybrid must match or beat.
TEST(Hybrid, MatchesExhaustiveEnumerationOnATwoModuleProblem) {
  const problems::Problem p = testing::two_module_problem();
  std::set<std::string> canonical;
  std::vector<Point2> brute;
  for (auto a : rdopt::testing::all_types()) {
    for (auto b : rdopt::testing::all_types()) {
      const CanonicalStructure s = rdopt::testing::paper_space().canonicalize({a, b});
      if (!canonical.insert(s.key()).second) continue;
      const int steps = 10;
      for (int i = 0; i <= steps; ++i) {
        for (int j = 0; j <= steps; ++j) {
          const model::Interval ba = rdopt::testing::length_bounds(s.types[0]),
                                bb = rdopt::testing::length_bounds(s.types[1]);
          const model::Design d{
              s.types,
              {ba.lower + (ba.upper - ba.lower) * i / steps * 0.6, bb.lower + (bb.upper - bb.lower) * j / steps * 0.6}};
          const DesignResult r = evaluate_design(p, d, {.max_starts = 20});
          brute.push_back({r.e_task, r.e_design});
        }
      }
    }
  }
  const double hv_brute = hypervolume(brute, p.reference_point);
  const SearchResult h =
      run_hybrid(p, {.budget = {.count = static_cast<long long>(canonical.size())}, .run = {.workers = 2, .seed = 3}});
  EXPECT_EQ(h.structures.size(), canonical.size());
  const double hv_hybrid = h.archive.hypervolume(p.reference_point);
  EXPECT_GE(hv_hybrid, hv_brute - 1e-3) << "hybrid " << hv_hybrid << " brute force " << hv_brute;
  // Every brute-force front point is matched within 0.01 in both objectives.
  ParetoArchive<int> bf;
  for (const Point2& q : brute) bf.offer(q, 0);
  for (const auto& e : bf.entries()) {
    bool matched = false;
    for (const Point2& f : h.archive.points())
      matched = matched || (f[0] <= e.point[0] + 0.01 && f[1] <= e.point[1] + 0.01);
    EXPECT_TRUE(matched) << e.point[0] << ", " << e.point[1];
  }
  const VerifyReport rep = verify(h.to_run_result(p, "hybrid", 3), p);
  EXPECT_TRUE(rep.ok()) << (rep.ok() ? "" : rep.problems.front());
}

TEST(Hybrid, SameSeedSameFrontWithOneOrTwoWorkers) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  // 48 structures: generations 0-3, so the pre-screen of all three levels,
  // the screening of bred children, gap filling and polishing all take part.
  auto run = [&](int workers, std::uint64_t seed) {
    const SearchResult h = run_hybrid(arm, {.budget = {.count = 48}, .run = {.workers = workers, .seed = seed}});
    EXPECT_GT(h.screened, 2000);  // every canonical structure with 2..4 joints (2,418)
    EXPECT_GT(h.polished, 0);
    EXPECT_GT(h.gap_fills, 0);
    RunResult r = h.to_run_result(arm, "hybrid", seed);
    r.wall_time_s = 0;
    return to_json(r);
  };
  const std::string a = run(1, 4);
  EXPECT_EQ(a, run(2, 4));
  EXPECT_NE(a, run(2, 5));
}

// The front depends on the batch (structures per generation), not on the
// workers: by default the batch is 4 per worker (at least 8), so 1 and 3
// workers differ; given the same batch they agree.
TEST(Hybrid, TheSameBatchGivesTheSameFrontOnAnyNumberOfWorkers) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  auto run = [&](int workers, int batch) {
    HybridOptions o{.budget = {.count = 36}, .run = {.workers = workers, .seed = 6}};
    o.batch = batch;
    o.plan_ahead_from = 1;
    RunResult r = run_hybrid(arm, o).to_run_result(arm, "hybrid", 6);
    r.wall_time_s = 0;
    return to_json(r);
  };
  EXPECT_EQ(run(1, 12), run(3, 12));
  EXPECT_NE(run(1, 0), run(3, 0));  // batches 8 and 12
}

// Whenever the replies arrive, the front is the same: two workers that
// each take an arbitrary extra 0-24 ms per job (a loaded machine: replies
// come back out of job order, and generation g + 1's jobs run ahead of g's
// last ones) end with the front of one worker in this process.
TEST(Hybrid, TheFrontDoesNotDependOnWhenTheRepliesArrive) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  auto run = [&](WorkerPool* pool) {
    const int workers = pool ? pool->size() : 1;
    HybridOptions o{.budget = {.count = 48}, .run = {.workers = workers, .seed = 3, .pool = pool}};
    o.plan_ahead_from = 1;  // every generation but the first planned ahead
    SearchResult h = run_hybrid(arm, o);
    RunResult r = h.to_run_result(arm, "hybrid", 3);
    r.wall_time_s = 0;
    return std::make_pair(to_json(r), h.worker_busy_s);
  };
  ProcessPool loaded(2, [&arm](const std::string& job) {
    std::this_thread::sleep_for(std::chrono::milliseconds(stable_hash(job) % 25));
    return run_job(arm, job);
  });
  const auto [alone, alone_busy] = run(nullptr);
  const auto [jittered, jittered_busy] = run(&loaded);
  EXPECT_EQ(alone, jittered);
  EXPECT_GT(jittered_busy, alone_busy);  // the delays were taken
}

// The pre-screen's starts on a DOF level above prescreen_relative_max_dof
// follow its pose budget: ARM's 4-DOF level (at most 1,783 structures, three
// scales, 7 targets: 37,443 pose solves a start) takes all 6 starts within
// 224,658 and is then not re-screened; within 100,000 it takes 2, as with
// no budget. The 2- and 3-DOF levels keep 2 starts and their re-screen.
TEST(Hybrid, APrescreenLevelTakesTheStartsItsPoseBudgetPaysFor) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  auto run = [&](long long level_pose_solves) {
    HybridOptions o{.budget = {.count = 48}, .run = {.seed = 2}};
    o.prescreen_level_pose_solves = level_pose_solves;
    const SearchResult h = run_hybrid(arm, o);
    RunResult r = h.to_run_result(arm, "hybrid", 2);
    r.wall_time_s = 0;
    return std::make_pair(h.screened, to_json(r));
  };
  const auto two = run(0);
  const auto six = run(224'658);
  EXPECT_EQ(six.first, two.first - 16);  // no re-screen of the 4-DOF level
  EXPECT_NE(six.second, two.second);
  EXPECT_EQ(run(1'000'000'000), six);
  EXPECT_EQ(run(100'000), two);
}

// A work budget gives the same front on any machine: with the clock running
// 100x fast (every solve looks 100x slower: a 50-ms solve would pass the 5-s
// cap a timed run gives a structure), a structure-budget run ends with the
// front of a run at the machine's own speed.
TEST(Hybrid, AStructureBudgetsFrontDoesNotDependOnTheClock) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  // The 100x clock would make the workers' 20-min silence limit 12 s, which
  // a job of a sanitizer build can take: the limit is no budget, lift it.
  const HybridOptions o{.budget = {.count = 40}, .run = {.workers = 2, .seed = 7, .worker_silence_limit_s = 1e7}};
  const SearchResult normal = run_hybrid(arm, o);
  Clock::set_rate(100.0);
  const SearchResult slow = run_hybrid(arm, o);
  // The rate does bite where a wall-clock limit is meant: a timed structure
  // solve (on Ipopt's path, ~130 ms here, which the fast clock makes 13 s).
  const StructureSolveOptions ipopt{.nlp = NlpPath::kIpopt};
  const StructureFront capped =
      solve_structure(arm, rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("O S P F Y F")),
                      ipopt, {}, {.seed = 1, .time_budget = std::chrono::duration<double>(2.0)});
  Clock::set_rate(1.0);
  EXPECT_TRUE(capped.summary.timed_out);
  ASSERT_EQ(normal.archive.size(), slow.archive.size());
  for (std::size_t i = 0; i < normal.archive.size(); ++i) {
    const auto& a = normal.archive.entries()[i];
    const auto& b = slow.archive.entries()[i];
    ASSERT_EQ(a.point, b.point) << i;
    EXPECT_EQ(a.value.design.lengths, b.value.design.lengths) << i;
    for (std::size_t t = 0; t < a.value.targets.size(); ++t) EXPECT_EQ(a.value.targets[t].q, b.value.targets[t].q);
  }
  EXPECT_EQ(normal.trials.size(), slow.trials.size());
}

// A worker that stops answering (SIGSTOP after the first generation) is
// killed at the silence limit: the search throws WorkerHung, its store keeps
// every generation before, and the resumed search ends with the front of a
// run that was never interrupted.
TEST(Hybrid, AHungWorkerEndsTheRunResumably) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const HybridOptions plain{.budget = {.count = 40}, .run = {.workers = 2, .seed = 7}};
  const SearchResult whole = run_hybrid(arm, plain);
  testing::MapStore store;
  HybridOptions o = plain;
  o.run.store = &store;
  // A limit well above the slowest job of the whole run (a sanitizer build's
  // jobs are ~20x slower), so only the stopped worker passes it.
  double slowest = 0;
  for (const StructureRecord& r : whole.structures) slowest = std::max(slowest, r.solve_s);
  o.run.worker_silence_limit_s = std::max(3.0, 4 * slowest);
  o.run.on_progress = [](const SearchProgress&) {
    std::ifstream in("/proc/" + std::to_string(::getpid()) + "/task/" + std::to_string(::getpid()) + "/children");
    pid_t worker = 0;
    if (in >> worker) ::kill(worker, SIGSTOP);
    return true;
  };
  EXPECT_THROW(run_hybrid(arm, o), WorkerHung);
  EXPECT_FALSE(store.rows.empty());
  o.run.on_progress = nullptr;
  o.run.worker_silence_limit_s = plain.run.worker_silence_limit_s;
  const SearchResult resumed = run_hybrid(arm, o);
  EXPECT_GT(resumed.from_store, 0);
  ASSERT_EQ(resumed.archive.size(), whole.archive.size());
  for (std::size_t i = 0; i < whole.archive.size(); ++i) {
    EXPECT_EQ(resumed.archive.entries()[i].point, whole.archive.entries()[i].point) << i;
  }
}

// A timed run extended by a little replays its whole store first, however
// long the replay takes: with the stored replies taking 0.6 s or more to
// read, a 0.3-s extension still takes every one and keeps every
// point of the run's front, up to the archive's ties (the clock stood while
// it replayed).
TEST(Hybrid, AnExtendedTimedRunReplaysItsWholeStoreFirst) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  testing::MapStore store;
  HybridOptions o{.budget = {.seconds = 2.0}, .run = {.workers = 2, .seed = 5}};
  o.run.store = &store;
  const SearchResult first = run_hybrid(arm, o);
  const auto stored = static_cast<long long>(store.rows.size());
  ASSERT_GT(stored, 20);
  // Each reply 3 ms or more to read, 0.6 s or more in all (against 0.3 s).
  testing::SlowStore slow(store, std::chrono::microseconds(std::max<long long>(3000, 600000 / stored)));
  o.run.store = &slow;
  o.budget.seconds = first.wall_time_s + 0.3;
  o.run.elapsed_offset_s = first.wall_time_s;
  const SearchResult extended = run_hybrid(arm, o);
  EXPECT_EQ(extended.from_store, stored);
  const Point2 tol = extended.archive.tolerance();  // E_task values below the IK's precision are ties
  for (const auto& e : first.archive.entries()) {
    const bool kept =
        std::any_of(extended.archive.entries().begin(), extended.archive.entries().end(),
                    [&](const auto& x) { return ties(x.point, e.point, tol) || dominates(x.point, e.point, tol); });
    EXPECT_TRUE(kept) << e.point[0] << " " << e.point[1];
  }
}

}  // namespace
}  // namespace rdopt::solver
