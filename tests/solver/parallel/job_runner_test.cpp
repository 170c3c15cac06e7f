#include "fixtures/paper_space.hpp"
#include "rdopt/solver/parallel/job_runner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <thread>

#include "fixtures/problems.hpp"
#include "rdopt/solver/parallel/jobs.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

// What a store keeps, in memory.
class MapStore final : public EvaluationStore {
 public:
  std::optional<std::string> find(const std::string& key) override {
    const auto it = rows.find(key);
    return it == rows.end() ? std::nullopt : std::optional<std::string>(it->second);
  }
  void store(const std::vector<std::pair<std::string, std::string>>& batch) override {
    for (const auto& [k, v] : batch) rows[k] = v;
  }
  std::map<std::string, std::string> rows;
};

std::string job_of(const char* modules) {
  const CanonicalStructure c = paper_space().canonicalize(parse_structure(modules));
  return encode(StructureJob{c.key(), {}, {}, {}, {.seed = 1}});
}

// A reply's designs (E_task of each point; its timings aside).
std::vector<double> e_tasks(const problems::Problem& p, const std::string& job, const std::string& reply) {
  const CanonicalStructure c = paper_space().parse(decode_structure_job(job).canonical);
  std::vector<double> out;
  for (const DesignResult& d : decode_front(reply, p, c).points) out.push_back(d.e_task);
  return out;
}

// A batch stopped at its stop time hands over every reply that came back
// (each the reply the job gives alone, and stored), and none for the job
// still running: a timed search keeps what its workers finished.
TEST(JobRunner, AStoppedBatchHandsOverTheRepliesThatCameBack) {
  const problems::Problem& arm = shipped_problem("arm");
  const std::vector<std::string> jobs = {job_of("P F F F F F"), job_of("R F P F F F"), job_of("F P F F F F"),
                                         job_of("Y F P F F F")};
  const std::string slow = jobs[1];
  ProcessPool pool(2, [&](const std::string& job) {
    if (job == slow) std::this_thread::sleep_for(std::chrono::seconds(30));  // past the stop time
    return run_job(arm, job);
  });
  MapStore store;
  JobRunner runner(arm, 2, &store, ProcessPool::kDefaultSilenceLimitS, &pool);
  const auto t0 = Clock::now();
  const JobRunner::Batch stopped = runner.run_until(jobs, Clock::now() + std::chrono::seconds(3));
  EXPECT_TRUE(stopped.stopped);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 10.0);
  ASSERT_EQ(stopped.replies.size(), jobs.size());
  EXPECT_FALSE(stopped.replies[1].has_value());
  for (std::size_t i : {0u, 2u, 3u}) {
    ASSERT_TRUE(stopped.replies[i].has_value()) << i;
    EXPECT_EQ(e_tasks(arm, jobs[i], *stopped.replies[i]), e_tasks(arm, jobs[i], run_job(arm, jobs[i]))) << i;
    EXPECT_EQ(store.rows.at(job_key(jobs[i])), *stopped.replies[i]) << i;
  }
  EXPECT_EQ(store.rows.count(job_key(slow)), 0u);
}

}  // namespace
}  // namespace rdopt::solver
