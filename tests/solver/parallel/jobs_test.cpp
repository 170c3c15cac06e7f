#include "fixtures/paper_space.hpp"
#include "rdopt/solver/parallel/jobs.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "fixtures/problems.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

// Screening under a deadline: a worker screens no structure once the deadline
// has passed and the reply holds the ones screened (none here); without one,
// every structure, each design's E_task that of its IK's joint vectors by FK
// and its E_design the catalog's; the store key ignores the deadline.
TEST(ScreenJob, ADeadlineStopsScreeningAndIsNotPartOfTheKey) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  ScreenJob job;
  for (const char* m : {"P F O F O F", "F P S F F P", "R F P F Y F"}) {
    const CanonicalStructure c = rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure(m));
    job.canonical.push_back(c.key());
    job.lengths.push_back({std::vector<double>(6, 0.1), std::vector<double>(6, 0.15)});
  }
  const auto all = decode_screen(run_job(arm, encode(job)), arm, job);
  ASSERT_EQ(all.size(), 3u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    ASSERT_EQ(all[i].size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const model::Design d{paper_space().parse(job.canonical[i]).types, job.lengths[i][k]};
      const TaskSolution ik = solve_task(arm.make_chain(d), arm.target_poses(), job.ik);
      EXPECT_EQ(all[i][k].design.lengths, d.lengths);
      EXPECT_EQ(all[i][k].e_task, recompute(arm, d, ik.q).e_task);
      EXPECT_NEAR(all[i][k].e_task, ik.e_task, 1e-12);  // the IK's own errors
      EXPECT_EQ(all[i][k].e_design, model::e_design(*arm.catalog, d));
      EXPECT_GT(all[i][k].e_task, 0.0);
    }
  }
  const std::string key = job_key(encode(job));
  job.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_TRUE(decode_screen(run_job(arm, encode(job)), arm, job).empty());
  EXPECT_EQ(job_key(encode(job)), key);
  job.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  const auto again = decode_screen(run_job(arm, encode(job)), arm, job);
  ASSERT_EQ(again.size(), 3u);
  EXPECT_EQ(again[2][1].e_task, all[2][1].e_task);  // same seed, same IK
}

// A structure job that waited past the run's end gets no time: it stops at
// its first check, timed out, whatever its own budget.
TEST(StructureJob, ARunsDeadlineCapsTheJobsBudget) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const CanonicalStructure c =
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("O S P F Y F"));
  StructureJob job{c.key(), {}, {}, {}, {.seed = 1, .time_budget = std::chrono::duration<double>(100.0)}};
  const std::string key = job_key(encode(job));
  const StructureFront free = decode_front(run_job(arm, encode(job)), arm, c);
  EXPECT_FALSE(free.summary.timed_out);
  job.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_EQ(job_key(encode(job)), key);
  const StructureFront late = decode_front(run_job(arm, encode(job)), arm, c);
  EXPECT_TRUE(late.summary.timed_out);
  EXPECT_LT(late.points.size(), free.points.size());
}

// Options with every field away from its default, as a caller could set them.
IkOptions unusual_ik() {
  return {.backend = IkBackend::kCeres,
          .tolerance = 3e-7,
          .max_iterations = 77,
          .max_starts = 5,
          .time_budget = std::chrono::nanoseconds(123456),
          .seed = 0xfeedULL,
          .start_from_zero = false};
}

void expect_same(const IkOptions& a, const IkOptions& b) {
  EXPECT_EQ(a.backend, b.backend);
  EXPECT_EQ(a.tolerance, b.tolerance);
  EXPECT_EQ(a.max_iterations, b.max_iterations);
  EXPECT_EQ(a.max_starts, b.max_starts);
  EXPECT_EQ(a.time_budget, b.time_budget);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.start_from_zero, b.start_from_zero);
}

// Every field of a structure job survives the codec (the field lists name
// every member: ByteCodec.EveryFieldListNamesEveryMember), and re-encoding
// what was read gives the same bytes.
TEST(StructureJob, EveryFieldRoundTrips) {
  StructureJob job;
  job.canonical = "O S P F Y F";
  job.warm = {{{0.1, 0.2, 0.3, 0.15, 0.05, 0.05}, {Eigen::Vector4d(0.1, -0.2, 0.3, 0.4), Eigen::Vector4d::Zero()}}};
  job.length_sums = {0.5, std::numeric_limits<double>::infinity()};
  StructureSolveOptions& o = job.options;
  o = {.sweep_points = 3,
       .adaptive_points = 2,
       .reweight_rounds = 4,
       .top_reweight_rounds = 5,
       .reweight_stop = 0.25,
       .reweight_delta = 2e-3,
       .random_candidates = 7,
       .top_starts = 2,
       .branch_rounds = 1,
       .branch_targets = 3,
       .branch_alternatives = 6,
       .branch_threshold = 0.5,
       .nlp_max_iterations = 55,
       .nlp_tolerance = 2e-5,
       .top_tolerance = 3e-11,
       .ik = unusual_ik(),
       .rigid_points = 17,
       .ipopt_print_level = 3,
       .ipopt_options = {"mumps_pivot_order=2", "tol=1e-7"}};
  job.run = {.seed = 99, .time_budget = std::chrono::duration<double>(1.5)};
  job.deadline = std::chrono::steady_clock::now();
  const std::string bytes = encode(job);
  ASSERT_EQ(job_kind(bytes), JobKind::kStructure);
  const StructureJob back = decode_structure_job(bytes);
  EXPECT_EQ(back.canonical, job.canonical);
  ASSERT_EQ(back.warm.size(), 1u);
  EXPECT_EQ(back.warm[0].lengths, job.warm[0].lengths);
  ASSERT_EQ(back.warm[0].q.size(), 2u);
  EXPECT_EQ(back.warm[0].q[0], job.warm[0].q[0]);
  EXPECT_EQ(back.length_sums, job.length_sums);
  const StructureSolveOptions& b = back.options;
  EXPECT_EQ(b.sweep_points, 3);
  EXPECT_EQ(b.adaptive_points, 2);
  EXPECT_EQ(b.reweight_rounds, 4);
  EXPECT_EQ(b.top_reweight_rounds, 5);
  EXPECT_EQ(b.reweight_stop, 0.25);
  EXPECT_EQ(b.reweight_delta, 2e-3);
  EXPECT_EQ(b.random_candidates, 7);
  EXPECT_EQ(b.top_starts, 2);
  EXPECT_EQ(b.branch_rounds, 1);
  EXPECT_EQ(b.branch_targets, 3);
  EXPECT_EQ(b.branch_alternatives, 6);
  EXPECT_EQ(b.branch_threshold, 0.5);
  EXPECT_EQ(b.nlp_max_iterations, 55);
  EXPECT_EQ(b.nlp_tolerance, 2e-5);
  EXPECT_EQ(b.top_tolerance, 3e-11);
  expect_same(b.ik, o.ik);
  EXPECT_EQ(b.rigid_points, 17);
  EXPECT_EQ(b.ipopt_print_level, 3);
  EXPECT_EQ(b.ipopt_options, o.ipopt_options);
  EXPECT_EQ(back.run.seed, 99u);
  EXPECT_EQ(back.run.time_budget, job.run.time_budget);
  EXPECT_EQ(back.deadline, job.deadline);
  EXPECT_EQ(encode(back), bytes);
  // The store key leaves out the time limits, nothing else.
  StructureJob timeless = job;
  timeless.run.time_budget = std::nullopt;
  timeless.deadline = std::nullopt;
  EXPECT_EQ(job_key(bytes), encode(timeless));
  // Jobs are told apart by their kind, not by their contents.
  EXPECT_THROW(decode_screen_job(bytes), std::runtime_error);
  EXPECT_THROW(decode_structure_job(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
}

TEST(ScreenJob, EveryFieldRoundTrips) {
  ScreenJob job;
  job.canonical = {"P F O F O F", "F P S F F P"};
  job.lengths = {{{0.1, 0.1, 0.1, 0.1, 0.1, 0.1}}, {{0.2, 0.1, 0.2, 0.1, 0.1, 0.1}, {0.3, 0.1, 0.2, 0.1, 0.1, 0.1}}};
  job.ik = unusual_ik();
  job.deadline = std::chrono::steady_clock::now();
  const std::string bytes = encode(job);
  ASSERT_EQ(job_kind(bytes), JobKind::kScreen);
  const ScreenJob back = decode_screen_job(bytes);
  EXPECT_EQ(back.canonical, job.canonical);
  EXPECT_EQ(back.lengths, job.lengths);
  expect_same(back.ik, job.ik);
  EXPECT_EQ(back.deadline, job.deadline);
  EXPECT_EQ(encode(back), bytes);
  ScreenJob timeless = job;
  timeless.deadline = std::nullopt;
  EXPECT_EQ(job_key(bytes), encode(timeless));
  EXPECT_THROW(decode_structure_job(bytes), std::runtime_error);
}

// A reply carries the points' lengths and joints and what the solve did; the
// reader recomputes every error by FK.
TEST(FrontReply, CarriesThePointsAndTheSummary) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const CanonicalStructure c =
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("O S P F Y F"));
  const StructureFront f = solve_structure(arm, c, {.sweep_points = 2, .adaptive_points = 0}, {}, {.seed = 4});
  const StructureFront back = decode_front(encode(f), arm, c);
  ASSERT_EQ(back.points.size(), f.points.size());
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    EXPECT_EQ(back.points[i].design.lengths, f.points[i].design.lengths);
    EXPECT_EQ(back.points[i].e_task, f.points[i].e_task);
    EXPECT_EQ(back.points[i].targets.back().q, f.points[i].targets.back().q);
  }
  EXPECT_EQ(back.reaches_all, f.reaches_all);
  EXPECT_EQ(back.summary.nlp_solves, f.summary.nlp_solves);
  EXPECT_EQ(back.summary.nlp_iterations, f.summary.nlp_iterations);
  EXPECT_EQ(back.summary.nlp_time_s, f.summary.nlp_time_s);
  EXPECT_EQ(back.summary.ik_time_s, f.summary.ik_time_s);
  EXPECT_EQ(back.summary.wall_time_s, f.summary.wall_time_s);
  EXPECT_EQ(back.summary.timed_out, f.summary.timed_out);
}

// Black-box trials as a job (an MPI pool's): every design's result is
// evaluate_design's, to the bit (the reply's joint vectors, recomputed by
// FK); a passed deadline leaves the reply empty and is not in the key; every
// field crosses the codec.
TEST(TrialsJob, EachDesignIsEvaluateDesignsResultAndTheDeadlineIsNotInTheKey) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  TrialsJob job;
  job.ik = IkOptions{.max_starts = 3, .seed = 17};
  for (const char* m : {"P F O F O F", "F P S F F P", "R F P F Y F"}) {
    job.types.push_back(rdopt::testing::parse_structure(m));
    job.lengths.push_back({0.1, 0.12, 0.2, 0.1, 0.15, 0.1});
  }
  const std::string bytes = encode(job);
  ASSERT_EQ(job_kind(bytes), JobKind::kTrials);
  const TrialsJob back = decode_trials_job(bytes);
  EXPECT_EQ(back.types, job.types);
  EXPECT_EQ(back.lengths, job.lengths);
  expect_same(back.ik, job.ik);
  EXPECT_THROW(decode_screen_job(bytes), std::runtime_error);
  const std::vector<DesignResult> got = decode_trials(run_job(arm, bytes), arm, job);
  ASSERT_EQ(got.size(), 3u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    const DesignResult want = evaluate_design(arm, {job.types[i], job.lengths[i]}, job.ik);
    EXPECT_EQ(got[i].e_task, want.e_task);
    EXPECT_EQ(got[i].e_design, want.e_design);
    ASSERT_EQ(got[i].targets.size(), want.targets.size());
    for (std::size_t t = 0; t < want.targets.size(); ++t) EXPECT_EQ(got[i].targets[t].q, want.targets[t].q);
  }
  const std::string key = job_key(bytes);
  job.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_TRUE(decode_trials(run_job(arm, encode(job)), arm, job).empty());
  EXPECT_EQ(job_key(encode(job)), key);
  EXPECT_EQ(decode_trials_job(encode(job)).deadline, job.deadline);
}

}  // namespace
}  // namespace rdopt::solver
