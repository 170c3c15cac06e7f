#include "fixtures/paper_space.hpp"
#include "rdopt/solver/inner/joint_nlp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures/problems.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/inner/ik.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

using testing::reachable_problem;

TEST(JointNlp, ABatchSolvesEachInstanceAsAloneWould) {
  const model::Chain D(rdopt::testing::paper(),
                       rdopt::testing::make_design("P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}),
                       Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
  const problems::Problem p = reachable_problem(D, 4, 5);
  const CanonicalStructure s = rdopt::testing::paper_space().canonicalize(D.types());
  model::Design rd{s.reduced, {}};
  for (auto t : s.reduced) rd.lengths.push_back(rdopt::testing::length_bounds(t).lower);
  const model::Chain chain = rdopt::testing::paper_chain(rd, p.X_WB, p.axis);
  const auto targets = p.target_poses();
  const JointProblem jp{&chain, targets, s.reduced_bounds};
  // Start from D's lengths and the joint values near the truth: the NLP must reach zero.
  const TaskSolution ik = solve_task(D, targets, {.seed = 1});
  const std::vector<double> L = reduce_lengths(s, D.lengths());
  JointNlpOptions o;
  const JointSolution alone = solve_joint_nlp(jp, L, ik.q, o);
  EXPECT_LT(alone.objective, 1e-12);
  const std::vector<JointSolution> both =
      solve_joint_nlp_batch(jp, {JointStart{L, ik.q, o.length_budget, {}}, JointStart{L, ik.q, 0.5, {}}}, o);
  ASSERT_EQ(both.size(), 2u);
  double sum = 0;
  for (double l : both[1].lengths) sum += l;
  EXPECT_LE(sum, 0.5 + 1e-6);  // the budget holds
  for (std::size_t m = 0; m < L.size(); ++m) EXPECT_NEAR(both[0].lengths[m], alone.lengths[m], 1e-3);
}

// A large target set (300 FK targets, a batch of 4 instances: 6,024
// variables): each instance, started from the generating joint values with
// its lengths 1-4 % off, goes back to zero error. (From 5 % off the batch
// found a local minimum: ~8e-6 per instance, every target a little off.)
TEST(JointNlp, LargeTargetSetsConvergeInABatch) {
  const model::Chain D(rdopt::testing::paper(),
                       rdopt::testing::make_design("P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}),
                       Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
  Rng rng(7);
  std::vector<Eigen::VectorXd> q_true;
  std::vector<Eigen::Isometry3d> targets;
  for (int t = 0; t < 300; ++t) {
    q_true.push_back(rng.uniform(D.q_lower(), D.q_upper()));
    targets.push_back(model::end_effector_pose(D, q_true.back()));
  }
  const CanonicalStructure s = rdopt::testing::paper_space().canonicalize(D.types());
  model::Design rd{s.reduced, {}};
  for (auto t : s.reduced) rd.lengths.push_back(rdopt::testing::length_bounds(t).lower);
  const model::Chain chain = rdopt::testing::paper_chain(rd, D.X_WB(), D.axis());
  const std::vector<model::Target> ts = as_targets(targets);
  const JointProblem jp{&chain, ts, s.reduced_bounds};
  const std::vector<double> L = reduce_lengths(s, D.lengths());
  std::vector<JointStart> starts;
  for (int k = 0; k < 4; ++k) {
    std::vector<double> Lk = L;
    for (std::size_t m = 0; m < Lk.size(); ++m) Lk[m] *= 1.0 + 0.01 * (k + 1) * ((m % 2 == 0) ? 1 : -1);
    starts.push_back(JointStart{Lk, q_true, std::numeric_limits<double>::infinity(), {}});
  }
  const std::vector<JointSolution> out = solve_joint_nlp_batch(jp, starts, JointNlpOptions{});
  ASSERT_EQ(out.size(), 4u);
  for (const JointSolution& sol : out) {
    // A batch reports no per-instance objective: FK at each solution must
    // reach every target (position and orientation).
    model::Design sd{s.reduced, sol.lengths};
    const model::Chain at = rdopt::testing::paper_chain(sd, D.X_WB(), D.axis());
    double worst = 0;
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const Eigen::Isometry3d X = model::end_effector_pose(at, sol.q[t]);
      worst = std::max({worst, (X.translation() - targets[t].translation()).norm(),
                        Eigen::AngleAxisd(X.linear().transpose() * targets[t].linear()).angle()});
    }
    EXPECT_LT(worst, 1e-6) << to_string(sol.status) << " after " << sol.iterations << " iterations";
  }
}

}  // namespace
}  // namespace rdopt::solver
