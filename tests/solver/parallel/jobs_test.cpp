#include "solver/parallel/jobs.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "fixtures/problems.hpp"

namespace rdopt::solver {
namespace {

// Screening under a deadline: a worker screens no structure once the deadline
// has passed and the reply holds the ones screened (none here); without one,
// every structure, each design FK-recomputed; the store key ignores the
// deadline.
TEST(ScreenJob, ADeadlineStopsScreeningAndIsNotPartOfTheKey) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  ScreenJob job;
  for (const char* m : {"P F O F O F", "F P S F F P", "R F P F Y F"}) {
    const CanonicalStructure c = canonicalize(model::parse_structure(m));
    job.canonical.push_back(c.key());
    job.lengths.push_back({std::vector<double>(6, 0.1), std::vector<double>(6, 0.15)});
  }
  const auto all = decode_screen(run_structure_job(arm, encode(job)), arm, job);
  ASSERT_EQ(all.size(), 3u);
  for (const auto& per_structure : all) {
    ASSERT_EQ(per_structure.size(), 2u);
    EXPECT_GT(per_structure[0].e_task, 0.0);
  }
  const std::string key = job_key(encode(job));
  job.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_TRUE(decode_screen(run_structure_job(arm, encode(job)), arm, job).empty());
  EXPECT_EQ(job_key(encode(job)), key);
  job.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  const auto again = decode_screen(run_structure_job(arm, encode(job)), arm, job);
  ASSERT_EQ(again.size(), 3u);
  EXPECT_EQ(again[2][1].e_task, all[2][1].e_task);  // same seed, same IK
}

// A structure job that waited past the run's end gets no time: it stops at
// its first check, timed out, whatever its own budget.
TEST(StructureJob, ARunsDeadlineCapsTheJobsBudget) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const CanonicalStructure c = canonicalize(model::parse_structure("O S P F Y F"));
  StructureJob job{c.key(), {}, {}, StructureSolveOptions{.seed = 1}};
  job.options.time_budget = std::chrono::duration<double>(100.0);
  const std::string key = job_key(encode(job));
  const StructureFront free = decode_front(run_structure_job(arm, encode(job)), arm, c);
  EXPECT_FALSE(free.timed_out);
  job.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_EQ(job_key(encode(job)), key);
  const StructureFront late = decode_front(run_structure_job(arm, encode(job)), arm, c);
  EXPECT_TRUE(late.timed_out);
  EXPECT_LT(late.points.size(), free.points.size());
}

}  // namespace
}  // namespace rdopt::solver
