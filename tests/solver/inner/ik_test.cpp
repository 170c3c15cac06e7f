#include "fixtures/paper_space.hpp"
#include "rdopt/solver/inner/ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/model/kinematics.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

using model::Chain;
using model::ChainAxis;
using model::make_design;

// Designs with a known answer: FK of a design at random joint values, so every
// target is reachable (E = 0) by construction.
using testing::KnownDesign;
using testing::reachable_targets;
const std::vector<KnownDesign> kCatalog = {
    {"P F O F O F", {0.1, 0.05, 0.2, 0.1, 0.15, 0.045}, ChainAxis::kMinusZ},  // ARM (A), 5 DOF
    {"O F F O F O", {0.2, 0.1, 0.1, 0.2, 0.1, 0.12}, ChainAxis::kMinusZ},     // LEG (A), 6 DOF
    {"Y P P Y P Y", {0.1, 0.2, 0.3, 0.1, 0.2, 0.05}, ChainAxis::kPlusZ},      // industrial 6R
    {"Y P S P F P", {0.1, 0.15, 0.2, 0.2, 0.05, 0.1}, ChainAxis::kPlusZ},     // WIDE (B), prismatic
    {"R P Y O S F", {0.1, 0.2, 0.1, 0.2, 0.2, 0.05}, ChainAxis::kMinusZ},     // every type
};

double error_at(const Chain& chain, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WT) {
  model::KinematicsData kd(chain);
  model::compute_pose_error(chain, q, X_WT, kd);
  return kd.e.norm();
}

TEST(Ik, SolvesTheReachableCatalogWithBothBackends) {
  for (IkBackend backend : {IkBackend::kLevenbergMarquardt, IkBackend::kCeres}) {
    for (const KnownDesign& c : kCatalog) {
      SCOPED_TRACE(std::string(c.modules) + (backend == IkBackend::kCeres ? " ceres" : " lm"));
      const Chain chain(rdopt::testing::paper(), rdopt::testing::make_design(c.modules, c.lengths),
                        Eigen::Isometry3d::Identity(), c.axis);
      const auto targets = reachable_targets(chain, 100, 42);
      IkSolver solver(chain, {.backend = backend, .max_starts = 60, .seed = 1});
      int solved = 0;
      for (std::size_t i = 0; i < targets.size(); ++i) {
        const IkResult r = solver.solve_pose(targets[i], {}, i);
        ASSERT_TRUE(chain.within_limits(r.q)) << r.q.transpose();
        // The reported error is the true error of the reported q.
        EXPECT_NEAR(r.error, error_at(chain, r.q, targets[i]), 1e-12);
        solved += r.converged;
      }
      EXPECT_GE(solved, 97) << "of 100";
    }
  }
}

TEST(Ik, ConvergesLocallyFromANearbyStartToTheTolerance) {
  const Chain chain(rdopt::testing::paper(),
                    rdopt::testing::make_design("Y P P Y P Y", {0.1, 0.2, 0.3, 0.1, 0.2, 0.05}));
  std::vector<Eigen::VectorXd> truth;
  const auto targets = reachable_targets(chain, 50, 9, &truth);
  for (IkBackend backend : {IkBackend::kLevenbergMarquardt, IkBackend::kCeres}) {
    IkSolver solver(chain, {.backend = backend});
    for (std::size_t i = 0; i < targets.size(); ++i) {
      Eigen::VectorXd q0 = chain.clamp(truth[i] + Eigen::VectorXd::Constant(6, 0.05));
      const IkLocalResult r = solver.solve_local(targets[i], q0);
      EXPECT_EQ(r.status, IkStatus::kConverged) << i;
      EXPECT_LT(r.error, 1e-6);
      EXPECT_LT(r.iterations, 30);
    }
  }
}

// Unreachable targets: the true minimum of ||e|| over a fine grid of a
// two-joint chain bounds what IK must find.
TEST(Ik, FindsTheGlobalMinimumOfUnreachableTargetsOnATwoJointChain) {
  const Chain chain(rdopt::testing::paper(), rdopt::testing::make_design("P F R", {0.2, 0.3, 0.2}),
                    Eigen::Isometry3d::Identity(), ChainAxis::kMinusZ);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  model::KinematicsData kd(chain);
  for (int t = 0; t < 6; ++t) {
    Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
    X_WT.translation() = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.3;
    X_WT.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    double grid_min = 1e9;
    const int steps = 700;
    for (int a = 0; a <= steps; ++a) {
      for (int b = 0; b <= steps; ++b) {
        const Eigen::Vector2d q(chain.q_lower()[0] + (chain.q_upper()[0] - chain.q_lower()[0]) * a / steps,
                                chain.q_lower()[1] + (chain.q_upper()[1] - chain.q_lower()[1]) * b / steps);
        model::compute_pose_error(chain, q, X_WT, kd);
        grid_min = std::min(grid_min, kd.e.norm());
      }
    }
    const IkResult r = IkSolver(chain, {.max_starts = 12}).solve_pose(X_WT);
    EXPECT_FALSE(r.converged);
    EXPECT_LE(r.error, grid_min + 1e-12) << "target " << t;
    EXPECT_GE(r.error, grid_min - 0.02) << "target " << t;  // the grid is within its spacing
  }
}

// A target so far that every error overflows to infinity still gets a joint
// vector of the chain's size (the first start's): callers index it.
TEST(Ik, ATargetWhoseErrorOverflowsStillGetsAJointVector) {
  const Chain chain(rdopt::testing::paper(),
                    rdopt::testing::make_design("P F O F O F", {0.1, 0.05, 0.2, 0.1, 0.15, 0.045}),
                    Eigen::Isometry3d::Identity(), ChainAxis::kMinusZ);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 1e308, 0, 1e308;
  IkSolver solver(chain, {.max_starts = 3});
  const IkResult r = solver.solve_pose(far);
  EXPECT_FALSE(std::isfinite(r.error));
  EXPECT_EQ(r.q.size(), chain.num_joints());
  EXPECT_EQ(r.starts, 3);
}

TEST(Ik, SameSeedSameResultAndSeedsAreUsed) {
  const Chain chain(rdopt::testing::paper(),
                    rdopt::testing::make_design("O F F O F O", {0.2, 0.1, 0.1, 0.2, 0.1, 0.12}),
                    Eigen::Isometry3d::Identity(), ChainAxis::kMinusZ);
  const auto targets = reachable_targets(chain, 20, 5);
  const TaskSolution a = solve_task(chain, as_targets(targets), {.seed = 3});
  const TaskSolution b = solve_task(chain, as_targets(targets), {.seed = 3});
  ASSERT_EQ(a.q.size(), b.q.size());
  for (std::size_t i = 0; i < a.q.size(); ++i) EXPECT_EQ(a.q[i], b.q[i]);
  EXPECT_EQ(a.e_task, b.e_task);
  // A seed equal to the answer is taken right after q = 0.
  IkSolver solver(chain);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.4);
  const IkResult r = solver.solve_pose(model::end_effector_pose(chain, q), std::vector{q});
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.starts, 2);
}

TEST(Ik, SolversRunInParallelThreadsWithTheSequentialResults) {
  const Chain chain(rdopt::testing::paper(),
                    rdopt::testing::make_design("Y P S P F P", {0.1, 0.15, 0.2, 0.2, 0.05, 0.1}));
  const auto targets = reachable_targets(chain, 40, 8);
  const TaskSolution sequential = solve_task(chain, as_targets(targets), {.seed = 2});
  std::vector<TaskSolution> parallel(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] { parallel[t] = solve_task(chain, as_targets(targets), {.seed = 2}); });
  }
  for (auto& th : threads) th.join();
  for (const TaskSolution& p : parallel) {
    for (std::size_t i = 0; i < targets.size(); ++i) EXPECT_EQ(p.q[i], sequential.q[i]);
  }
}

TEST(Ik, TaskSolutionSumsTheErrors) {
  const Chain chain(rdopt::testing::paper(), rdopt::testing::make_design("P F", {0.2, 0.2}),
                    Eigen::Isometry3d::Identity(), ChainAxis::kMinusZ);
  std::vector<Eigen::Isometry3d> targets(3, Eigen::Isometry3d::Identity());
  targets[0].translation() << 0.5, 0, 0;
  targets[1].translation() << 0, 0, -0.4;
  targets[2].translation() << 0, 0.3, -0.1;
  const TaskSolution s = solve_task(chain, as_targets(targets));
  EXPECT_NEAR(s.errors[1], 0.0, 1e-6);  // straight down, reachable at q = 0
  double sum = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.errors[i], error_at(chain, s.q[i], targets[i]), 1e-12);
    sum += s.errors[i];
  }
  EXPECT_DOUBLE_EQ(s.e_task, sum);
}

}  // namespace
}  // namespace rdopt::solver

namespace rdopt::solver {
namespace {

// Targets of each kind made by FK of a chain with just enough joints for the kind
// (3 for a position, 5 for a position and an axis, 6 for a pose): both backends reach them.
TEST(Ik, ReachesFkTargetsOfEachKind) {
  using model::TargetKind;
  struct Case {
    TargetKind kind;
    const char* modules;
  };
  for (const Case c : {Case{TargetKind::kPosition, "Y P F P F F"}, Case{TargetKind::kAxis, "Y P F P Y P"},
                       Case{TargetKind::kPose, "Y P P Y P Y"}}) {
    const model::Chain chain(rdopt::testing::paper(),
                             rdopt::testing::make_design(c.modules, {0.1, 0.2, 0.1, 0.2, 0.1, 0.1}),
                             Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
    std::mt19937_64 rng(83);
    for (IkBackend backend : {IkBackend::kLevenbergMarquardt, IkBackend::kCeres}) {
      IkSolver solver(chain, {.backend = backend, .seed = 5});
      int reached = 0;
      for (int i = 0; i < 40; ++i) {
        const Eigen::VectorXd q = rdopt::testing::random_q(rng, chain);
        model::Target t(model::end_effector_pose(chain, q));
        t.kind = c.kind;
        t.axis = chain.sign() * t.X_WT.linear().col(2);
        t.X_WT.linear() = rdopt::testing::random_pose(rng).linear();  // what the kind frees must not matter
        if (c.kind == TargetKind::kPose) t.X_WT.linear() = model::end_effector_pose(chain, q).linear();
        const IkResult r = solver.solve_pose(t, {}, static_cast<std::uint64_t>(i));
        reached += r.error < 1e-6;
      }
      EXPECT_GE(reached, 38) << c.modules << " of 40";
    }
  }
}

}  // namespace
}  // namespace rdopt::solver
