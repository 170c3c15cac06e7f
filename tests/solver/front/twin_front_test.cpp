// Another front held against a problem with actuator limits: its designs
// loaded by hand-worked torques, and on random designs of a shipped load
// task, in agreement with the verifier's torques (virtual work, apart from
// the solver's statics).
#include "rdopt/solver/front/twin_front.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/solver/front/verify.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::solver {
namespace {

DesignResult at_angle(double length, double theta, bool pareto = true) {
  DesignResult d;
  d.design = {{model::ModuleType{0}}, {length}};
  d.targets = {{Eigen::VectorXd::Constant(1, theta), 0.1, 0.1, 0, std::nullopt}};
  d.e_task = theta;
  d.e_design = 1 + length;
  d.pareto = pareto;
  return d;
}

// The pitch holding 1 kg at its tip (fixtures/problems.hpp) holds
// 2.4525 sin(theta) N m: under an effort of 1 N m the other front's pose at 30
// degrees breaks it (load 1.22625), the one at 20 degrees holds it (0.83880);
// its own effort (5 N m) does not count, and a design not marked Pareto is
// left out.
TEST(TwinFront, ItsDesignsAreLoadedByThisProblemsLimits) {
  const problems::Problem limited = testing::pitch_payload_problem(1.0);
  RunResult other = run_result_of(testing::pitch_payload_problem(5.0), "hybrid", 1);
  other.hypervolume = 2.5;
  const double deg = std::numbers::pi / 180;
  other.designs = {at_angle(0.4, 30 * deg), at_angle(0.4, 20 * deg), at_angle(0.4, 60 * deg, false)};
  const TwinFront twin = twin_front(limited, other, "free");
  ASSERT_EQ(twin.designs.size(), 2u);
  EXPECT_NEAR(*twin.designs[0].load, 2.4525 * 0.5, 1e-12);
  EXPECT_NEAR(*twin.designs[1].load, 2.4525 * std::sin(20 * deg), 1e-12);
  EXPECT_TRUE(twin.designs[0].breaks());
  EXPECT_FALSE(twin.designs[1].breaks());
  EXPECT_EQ(twin.designs[1].e_task, 20 * deg);
  EXPECT_EQ(twin.breaking(), 1u);
  EXPECT_NEAR(*twin.largest_load(), 1.22625, 1e-12);
  EXPECT_EQ(twin_summary(twin),
            "free's front: 2 designs, hypervolume 2.5000; 1 of them break this problem's limits (largest load 1.226)");
}

TEST(TwinFront, AFrontOfAnotherCatalogOrOtherTargetsIsRefusedByName) {
  const problems::Problem limited = testing::pitch_payload_problem(1.0);
  const problems::Problem& arm = testing::shipped_problem("arm");
  RunResult paper = run_result_of(arm, "hybrid", 1);
  DesignResult d;
  d.design = model::make_design(*arm.catalog, "P F", {0.1, 0.1});
  d.targets.resize(1);
  paper.designs = {d};
  try {
    (void)twin_front(limited, paper, "runs/arm");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "runs/arm: module 'P' is not in this problem's catalog");
  }
  RunResult two = run_result_of(limited, "hybrid", 1);
  two.designs = {at_angle(0.4, 0.1)};
  two.designs[0].targets.resize(2);
  EXPECT_THROW((void)twin_front(limited, two, "two"), std::invalid_argument);
}

// 40 random designs of servo-pick-load at random joint vectors: a design
// breaks the limits by twin_front exactly where the verifier finds a joint
// beyond its effort, and about half of them do.
TEST(TwinFront, WhatBreaksAgreesWithTheVerifierOnAShippedLoadTask) {
  const problems::Problem& p = testing::shipped_problem("servo-pick-load");
  std::mt19937_64 rng(7);
  RunResult other = run_result_of(p, "hybrid", 1);
  for (int k = 0; k < 40; ++k) {
    DesignResult d;
    for (int m = 0; m < p.num_modules; ++m) {
      const model::ModuleType t = p.types[std::uniform_int_distribution<std::size_t>(0, p.types.size() - 1)(rng)];
      const model::Interval b = (*p.catalog)[t].length;
      d.design.types.push_back(t);
      d.design.lengths.push_back(std::uniform_real_distribution<double>(b.lower, b.upper)(rng));
    }
    const model::Chain chain = p.make_chain(d.design);
    for (std::size_t t = 0; t < p.targets.size(); ++t)
      d.targets.push_back({testing::random_q(rng, chain), 0, 0, 0, std::nullopt});
    other.designs.push_back(d);
  }
  const TwinFront twin = twin_front(p, other, "random");
  ASSERT_EQ(twin.designs.size(), 40u);
  std::size_t breaking = 0;
  for (std::size_t k = 0; k < 40; ++k) {
    RunResult one = run_result_of(p, "hybrid", 1);
    one.designs = {other.designs[k]};
    bool beyond = false;
    for (const std::string& line : verify(one, p).problems) beyond |= line.find("beyond its effort") != line.npos;
    EXPECT_EQ(twin.designs[k].breaks(), beyond) << k;
    breaking += beyond;
  }
  EXPECT_EQ(twin.breaking(), breaking);
  EXPECT_GT(breaking, 5u);
  EXPECT_LT(breaking, 35u);
}

}  // namespace
}  // namespace rdopt::solver
