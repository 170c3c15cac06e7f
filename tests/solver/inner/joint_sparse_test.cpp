#include "rdopt/solver/inner/joint_sparse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <thread>

#include "fixtures/paper_space.hpp"
#include "solver/inner/ceres_sparse_reference.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/inner/joint_tnlp.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

constexpr double kInf = std::numeric_limits<double>::infinity();

// rdopt's minimiser, or the Ceres reference with one of its linear solvers.
enum class Backend { kProjectedLm, kCeresSparse, kCeresDense, kCeresIterative };
constexpr Backend kEveryBackend[] = {Backend::kProjectedLm, Backend::kCeresSparse, Backend::kCeresDense,
                                     Backend::kCeresIterative};
constexpr Backend kRdoptAndCeres[] = {Backend::kProjectedLm, Backend::kCeresSparse};

JointSolution solve(Backend b, const JointProblem& problem, const JointStart& start) {
  using testing_reference::CeresSchur;
  const auto ceres = [&](CeresSchur schur) {
    return testing_reference::solve_joint_sparse_ceres(problem, start, {.linear_solver = schur});
  };
  switch (b) {
    case Backend::kCeresSparse:
      return ceres(CeresSchur::kSparse);
    case Backend::kCeresDense:
      return ceres(CeresSchur::kDense);
    case Backend::kCeresIterative:
      return ceres(CeresSchur::kIterative);
    case Backend::kProjectedLm:
      break;
  }
  return solve_joint_sparse(problem, start);
}

// FK targets of a design with a slide (S: q <= L) and a length run (F P ...):
// the reduced chain, its targets and the generating lengths and joints.
struct Fixture {
  model::Chain D;
  CanonicalStructure s;
  model::Chain chain;
  std::vector<model::Target> targets;
  std::vector<Eigen::VectorXd> q_true;
  std::vector<double> L_true;

  explicit Fixture(int count)
      : D(rdopt::testing::paper(), rdopt::testing::make_design("Y P S P F P", {0.1, 0.2, 0.2, 0.2, 0.05, 0.1}),
          Eigen::Isometry3d::Identity(), model::ChainAxis::kPlusZ),
        s(rdopt::testing::paper_space().canonicalize(D.types())),
        chain(reduced_chain()) {
    targets = as_targets(reachable_targets(D, count, 17, &q_true));
    L_true = reduce_lengths(s, D.lengths());
  }
  model::Chain reduced_chain() const {
    model::Design rd{s.reduced, {}};
    for (auto t : s.reduced) rd.lengths.push_back(rdopt::testing::length_bounds(t).lower);
    return rdopt::testing::paper_chain(rd, D.X_WB(), D.axis());
  }
  JointProblem problem(std::vector<double> costs = {}) const { return {&chain, targets, s.reduced_bounds, costs}; }
  // Every length in its bounds, every joint in its limits at its module's length.
  void expect_feasible(const JointSolution& sol) const {
    for (std::size_t m = 0; m < sol.lengths.size(); ++m) {
      EXPECT_GE(sol.lengths[m], s.reduced_bounds[m].lower);
      EXPECT_LE(sol.lengths[m], s.reduced_bounds[m].upper);
    }
    for (const Eigen::VectorXd& q : sol.q) {
      for (int j = 0; j < chain.num_joints(); ++j) {
        const model::Interval lim = joint_limits_at(chain, s.reduced_bounds, j, sol.lengths[chain.joint_module(j)]);
        EXPECT_GE(q[j], lim.lower);
        EXPECT_LE(q[j], lim.upper);
      }
    }
  }
  // The largest pose error of a solution, by FK of the full design.
  double worst_error(const JointSolution& sol) const {
    const model::Chain at = rdopt::testing::paper_chain(model::Design{s.reduced, sol.lengths}, D.X_WB(), D.axis());
    double worst = 0;
    model::KinematicsData kd(at);
    for (std::size_t t = 0; t < targets.size(); ++t) {
      model::compute_pose_error(at, sol.q[t], targets[t], kd);
      worst = std::max(worst, kd.e.norm());
    }
    return worst;
  }
};

// 300 FK targets; lengths 3 % off the generating ones, joints at the truth:
// back to zero error.
TEST(JointSparse, FkTargetsAreReachedFromNearbyLengths) {
  const Fixture f(300);
  std::vector<double> L = f.L_true;
  for (std::size_t m = 0; m < L.size(); ++m) L[m] *= m % 2 ? 0.97 : 1.03;
  for (const Backend b : kEveryBackend) {
    SCOPED_TRACE(static_cast<int>(b));
    const JointSolution sol = solve(b, f.problem(), JointStart{L, f.q_true, kInf, {}});
    EXPECT_EQ(sol.status, JointStatus::kSolved);
    EXPECT_LT(sol.objective, 1e-16);
    EXPECT_LT(f.worst_error(sol), 1e-8);
    f.expect_feasible(sol);
  }
}

// A budget below the generating lengths binds: the lengths' cost ends on it
// to rounding, every bound holds, and the objective is Ipopt's from the same
// start (Ipopt's interior point with the exact Hessian), with unequal length
// costs as well. Equal to 1e-5, not to rounding: at five targets the two end
// on different joint vectors of nearly equal error (the problem is not
// convex; 1.3e-6 apart here), where a budget handled wrongly is 80 % off.
TEST(JointSparse, ABindingBudgetHoldsExactlyAtIpoptsOptimum) {
  const Fixture f(12);
  for (const Backend b : kRdoptAndCeres)
    for (const std::vector<double>& costs :
         {std::vector<double>{}, std::vector<double>{1.0, 2.0, 0.5, 1.0, 3.0, 1.5}}) {
      SCOPED_TRACE(static_cast<int>(b) * 10 + static_cast<int>(costs.size()));
      ASSERT_TRUE(costs.empty() || costs.size() == f.s.reduced.size());
      const auto c = [&](std::size_t m) { return costs.empty() ? 1.0 : costs[m]; };
      double full = 0;
      for (std::size_t m = 0; m < f.L_true.size(); ++m) full += c(m) * f.L_true[m];
      const double budget = 0.6 * full;
      const JointSolution sparse = solve(b, f.problem(costs), JointStart{f.L_true, f.q_true, budget, {}});
      JointNlpOptions no;
      no.length_budget = budget;
      no.tolerance = 1e-12;
      no.max_iterations = 500;
      const JointSolution ipopt = solve_joint_nlp(f.problem(costs), f.L_true, f.q_true, no);
      double spent = 0;
      for (std::size_t m = 0; m < sparse.lengths.size(); ++m) spent += c(m) * sparse.lengths[m];
      EXPECT_LE(spent, budget + 1e-12);
      EXPECT_GT(spent, budget - 1e-9);
      EXPECT_EQ(sparse.status, JointStatus::kSolved);
      EXPECT_NEAR(sparse.objective, ipopt.objective, 1e-5 * ipopt.objective + 1e-12);
      f.expect_feasible(sparse);
    }
}

// A budget above what the unconstrained optimum needs does not bind: the
// solve ends off it, at zero error (FK targets, generating lengths within it).
TEST(JointSparse, ASlackBudgetIsLeft) {
  const Fixture f(20);
  std::vector<double> L = f.L_true;
  for (double& l : L) l *= 1.02;
  const double budget = 1.5 * std::accumulate(f.L_true.begin(), f.L_true.end(), 0.0);
  for (const Backend b : kRdoptAndCeres) {
    SCOPED_TRACE(static_cast<int>(b));
    const JointSolution sol = solve(b, f.problem(), JointStart{L, f.q_true, budget, {}});
    EXPECT_LT(sol.objective, 1e-16);
    EXPECT_LT(std::accumulate(sol.lengths.begin(), sol.lengths.end(), 0.0), budget - 1e-3);
    f.expect_feasible(sol);
  }
}

// A solve gives the same bits on any thread (the main thread's allocator and
// a worker's differ): nothing in it depends on where its buffers lie.
TEST(JointSparse, SameResultOnAnyThread) {
  const Fixture f(300);
  std::vector<double> L = f.L_true;
  for (double& l : L) l *= 0.8;
  const JointStart js{L, f.q_true, 0.7 * std::accumulate(f.L_true.begin(), f.L_true.end(), 0.0), {}};
  const JointSolution here = solve_joint_sparse(f.problem(), js);
  JointSolution a, b;
  std::thread ta([&] { a = solve_joint_sparse(f.problem(), js); });
  std::thread tb([&] { b = solve_joint_sparse(f.problem(), js); });
  ta.join();
  tb.join();
  for (const JointSolution* other : {&a, &b}) {
    EXPECT_EQ(other->objective, here.objective);
    EXPECT_EQ(other->lengths, here.lengths);
    EXPECT_EQ(other->iterations, here.iterations);
  }
}

// A chain without joints (a gap fill of a rigid structure): the lengths
// alone, fitted to a reachable target in the least squares sense.
TEST(JointSparse, ARigidChainFitsItsLengthsAlone) {
  const model::Chain D(rdopt::testing::paper(), rdopt::testing::make_design("F F", {0.1, 0.2}),
                       Eigen::Isometry3d::Identity(), model::ChainAxis::kPlusZ);
  const CanonicalStructure s = rdopt::testing::paper_space().canonicalize(D.types());
  model::Design rd{s.reduced, {}};
  for (auto t : s.reduced) rd.lengths.push_back(rdopt::testing::length_bounds(t).lower);
  const model::Chain chain = rdopt::testing::paper_chain(rd, D.X_WB(), D.axis());
  ASSERT_EQ(chain.num_joints(), 0);
  const std::vector<model::Target> targets = as_targets(reachable_targets(D, 1, 3));
  const JointProblem problem{&chain, targets, s.reduced_bounds, {}};
  const std::vector<double> L0(s.reduced.size(), 0.15);
  for (const Backend b : kRdoptAndCeres) {
    SCOPED_TRACE(static_cast<int>(b));
    const JointSolution sol = solve(b, problem, JointStart{L0, {Eigen::VectorXd(0)}, kInf, {}});
    EXPECT_LT(sol.objective, 1e-16);
    EXPECT_NEAR(std::accumulate(sol.lengths.begin(), sol.lengths.end(), 0.0), 0.3, 1e-8);
  }
}

TEST(JointSparse, BadSizesAndOptionsAreRefused) {
  const Fixture f(3);
  EXPECT_THROW(solve_joint_sparse(f.problem(), JointStart{{0.1}, f.q_true, kInf, {}}), std::invalid_argument);
  EXPECT_THROW(solve_joint_sparse(f.problem({1.0}), JointStart{f.L_true, f.q_true, kInf, {}}), std::invalid_argument);
  EXPECT_THROW(solve_joint_sparse(f.problem(), JointStart{f.L_true, f.q_true, kInf, {}}, {.max_iterations = 0}),
               std::invalid_argument);
  EXPECT_THROW(solve_joint_sparse(f.problem(), JointStart{f.L_true, f.q_true, kInf, {}}, {.budget_tolerance = 0}),
               std::invalid_argument);
  EXPECT_THROW(solve_joint_sparse(f.problem(), JointStart{f.L_true, f.q_true, kInf, {}}, {.decrease_tolerance = -1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace rdopt::solver
