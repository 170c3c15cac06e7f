#include "fixtures/paper_space.hpp"
#include "rdopt/solver/search/search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fixtures/problems.hpp"
#include "fixtures/stores.hpp"
#include "rdopt/solver/inner/joint_nlp.hpp"
#include "rdopt/solver/search/blackbox.hpp"
#include "rdopt/solver/search/enumerate.hpp"
#include "rdopt/solver/search/hybrid.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

// `call` throws std::invalid_argument whose message names `field`.
template <typename F>
void expect_refused(F call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Budget, DefaultsAreWrittenOnceAndABudgetMustEnd) {
  EXPECT_EQ(default_budget(Method::kHybrid).seconds, 60.0);
  EXPECT_EQ(default_budget(Method::kHybrid).count, 0);
  EXPECT_FALSE(default_budget(Method::kBlackBox).seconds.has_value());
  EXPECT_EQ(default_budget(Method::kBlackBox).count, 70000);
  EXPECT_EQ(budget_or_default(Method::kHybrid, {}).seconds, 60.0);
  EXPECT_EQ(budget_or_default(Method::kHybrid, {.count = 150}).count, 150);
  EXPECT_FALSE(budget_or_default(Method::kHybrid, {.count = 150}).seconds.has_value());
  EXPECT_EQ(HybridOptions{}.budget.seconds, default_budget(Method::kHybrid).seconds);
  EXPECT_EQ(BlackBoxOptions{}.budget.count, default_budget(Method::kBlackBox).count);
  expect_refused([] { Budget{}.validate(); }, "time or a work limit");
  for (double bad : {0.0, -1.0, std::nan("")}) expect_refused([bad] { Budget{.seconds = bad}.validate(); }, "seconds");
  expect_refused([] { Budget{.count = -3}.validate(); }, "count");
  EXPECT_EQ(method_from_string("hybrid"), Method::kHybrid);
  EXPECT_EQ(method_from_string("blackbox"), Method::kBlackBox);
  EXPECT_FALSE(method_from_string("Hybrid").has_value());
  EXPECT_STREQ(to_string(Method::kBlackBox), "blackbox");
}

// Every options struct checks itself, whoever filled it in: a bad value is
// refused with the field's name; the defaults pass.
TEST(Options, EveryStructRefusesABadValueByName) {
  IkOptions{}.validate();
  StructureSolveOptions{}.validate();
  JointNlpOptions{}.validate();
  Nsga2Options{}.validate();
  HybridOptions{}.validate();
  BlackBoxOptions{}.validate();
  const EnumerateOptions enumerate;  // (not a temporary: GCC 12 takes its std::function for uninitialised)
  enumerate.validate();
  SearchOptions{}.validate();
  expect_refused([] { IkOptions{.tolerance = 0}.validate(); }, "tolerance");
  expect_refused([] { IkOptions{.max_starts = 0}.validate(); }, "max_starts");
  expect_refused([] { StructureSolveOptions{.sweep_points = 0}.validate(); }, "sweep_points");
  expect_refused([] { StructureSolveOptions{.large_task_starts = 0}.validate(); }, "large_task_starts");
  EXPECT_FALSE(StructureSolveOptions{.large_task_targets = 100}.large_task(99));
  EXPECT_TRUE(StructureSolveOptions{.large_task_targets = 100}.large_task(100));
  expect_refused([] { StructureSolveOptions{.ik = {.max_iterations = 0}}.validate(); }, "max_iterations");
  expect_refused([] { StructureSolveOptions{.ipopt_options = {"tol"}}.validate(); }, "name=value");
  // Against Ipopt's registry, whichever path the solve takes (the sparse one
  // may never call Ipopt).
  expect_refused([] { StructureSolveOptions{.ipopt_options = {"mumps_order=2"}}.validate(); }, "unknown Ipopt option");
  expect_refused([] { StructureSolveOptions{.ipopt_options = {"tol=abc"}}.validate(); }, "not allowed");
  StructureSolveOptions{.ipopt_options = {"tol=1e-7", "mumps_pivot_order=2"}}.validate();
  expect_refused([] { JointNlpOptions{.print_level = 13}.validate(); }, "print_level");
  expect_refused([] { Nsga2Options{.population_size = 1}.validate(); }, "population_size");
  expect_refused([] { Nsga2Options{.mutation_prob = 1.5}.validate(); }, "mutation_prob");
  expect_refused([] { HybridOptions{.run = {.workers = 0}}.validate(); }, "workers");
  expect_refused([] { HybridOptions{.crossover_prob = 2}.validate(); }, "crossover_prob");
  expect_refused([] { HybridOptions{.large_task_screen_starts = 0}.validate(); }, "large_task_screen_starts");
  expect_refused([] { HybridOptions{.prescreen_starts = -1}.validate(); }, "prescreen_starts");
  expect_refused([] { HybridOptions{.prescreen_rescreen = -1}.validate(); }, "prescreen_rescreen");
  expect_refused([] { HybridOptions{.prescreen_level_pose_solves = -1}.validate(); }, "prescreen_level_pose_solves");
  expect_refused([] { HybridOptions{.prescreen_relative_max_dof = -1}.validate(); }, "prescreen_relative_max_dof");
  expect_refused([] { HybridOptions{.fill = {.adaptive_points = -1}}.validate(); }, "adaptive_points");
  expect_refused([] { BlackBoxOptions{.budget = {}}.validate(); }, "time or a work limit");
  expect_refused(
      [] {
        EnumerateOptions o;  // (not a temporary, as above)
        o.batch = 0;
        o.validate();
      },
      "batch");
  expect_refused([] { SearchOptions{.run = {.workers = 257}}.validate(); }, "workers");
  expect_refused([] { SearchOptions{.ik_starts = 0}.validate(); }, "ik_starts");
  // The searches check before they start.
  const problems::Problem& arm = testing::shipped_problem("arm");
  expect_refused([&] { run_hybrid(arm, {.budget = {.seconds = -1.0}}); }, "seconds");
  expect_refused([&] { run_blackbox(arm, {.run = {.workers = -2}}); }, "workers");
  expect_refused([&] { run_search(arm, {.method = Method::kBlackBox, .budget = {.count = -1}}); }, "count");
}

// The command line's and the Python module's way in: the method's default
// budget when none is given, and the same front as the search called directly.
TEST(RunSearch, IsTheSearchWithTheUsersSettings) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const SearchResult a = run_search(arm, {.method = Method::kBlackBox, .budget = {.count = 200}, .run = {.seed = 4}});
  const SearchResult b = run_blackbox(arm, {.budget = {.count = 200}, .run = {.seed = 4}});
  ASSERT_EQ(a.trials.size(), 200u);
  ASSERT_EQ(a.archive.size(), b.archive.size());
  for (std::size_t i = 0; i < a.archive.size(); ++i) {
    EXPECT_EQ(a.archive.entries()[i].point, b.archive.entries()[i].point);
  }
}

// The hybrid branch: the user's settings reach the hybrid's options (its IK
// starts capped at its own), and the store is the one given.
TEST(RunSearch, TheHybridBranchIsTheHybridWithTheUsersSettings) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  testing::MapStore store;
  const SearchResult a = run_search(arm, {.method = Method::kHybrid,
                                          .budget = {.count = 12},
                                          .run = {.seed = 4, .store = &store},
                                          .ik_starts = 2,
                                          .nlp = NlpPath::kIpopt});
  HybridOptions h{.budget = {.count = 12}, .run = {.seed = 4}};
  h.ik.max_starts = 2;
  h.nlp = NlpPath::kIpopt;  // every structure solve's
  const SearchResult b = run_hybrid(arm, h);
  EXPECT_FALSE(store.rows.empty());
  const auto points = [](const SearchResult& r) {
    std::vector<Point2> p;
    for (const auto& e : r.archive.entries()) p.push_back(e.point);
    return p;
  };
  EXPECT_EQ(points(a), points(b));
  // More IK starts than the hybrid's own policy are its own.
  const SearchResult many =
      run_search(arm, {.method = Method::kHybrid, .budget = {.count = 12}, .run = {.seed = 4}, .ik_starts = 50});
  const SearchResult own = run_search(arm, {.method = Method::kHybrid, .budget = {.count = 12}, .run = {.seed = 4}});
  EXPECT_EQ(points(many), points(own));
  EXPECT_NE(points(a), points(own));  // 2 starts and Ipopt's path do change it: the settings arrived
}

}  // namespace
}  // namespace rdopt::solver
