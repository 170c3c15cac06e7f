// The verifier against fronts with one planted fault each: every claim of a
// front file it checks is caught by name, and an honest front passes.
#include "rdopt/solver/front/verify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>

#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::solver {
namespace {

const problems::Problem& arm() { return testing::shipped_problem("arm"); }

// Two designs as a front of them would claim them: a jointed one at the
// joint vectors IK finds, a rigid one (its q empty) cheaper and less accurate.
RunResult honest_front() {
  RunResult run = run_result_of(arm(), "hybrid", 1);
  run.designs = {evaluate_design(arm(), testing::make_design("P F O F O F", {0.1, 0.05, 0.2, 0.1, 0.15, 0.045}), {}),
                 recompute(arm(), testing::make_design("F F F F F F", std::vector<double>(6, 0.05)),
                           std::vector<Eigen::VectorXd>(arm().targets.size()))};
  std::vector<Point2> points;
  for (const DesignResult& d : run.designs) points.push_back({d.e_task, d.e_design});
  run.hypervolume = hypervolume(points, arm().reference_point);
  return run;
}

// `fault` planted in an honest front: the report names it with `expected`.
void caught(const std::function<void(RunResult&)>& fault, const std::string& expected) {
  RunResult run = honest_front();
  fault(run);
  const VerifyReport rep = verify(run, arm());
  ASSERT_FALSE(rep.ok()) << expected;
  bool named = false;
  for (const std::string& p : rep.problems) named = named || p.find(expected) != std::string::npos;
  EXPECT_TRUE(named) << "'" << expected << "' not in: " << rep.problems.front();
}

// A one-design front of `d` at joint vectors q as a solver that ignored the
// problem's limits and obstacles would report it: E_task the sum of errors.
RunResult claimed_front(const problems::Problem& p, const model::Design& d, const std::vector<Eigen::VectorXd>& q) {
  RunResult run = run_result_of(p, "hybrid", 1);
  DesignResult r = recompute(p, d, q);
  r.e_task = 0;
  for (std::size_t t = 0; t < r.targets.size(); ++t) r.e_task += p.targets[t].counted(r.targets[t].error);
  run.designs = {r};
  run.hypervolume = hypervolume({{r.e_task, r.e_design}}, p.reference_point);
  return run;
}

TEST(Verify, AnHonestFrontPasses) {
  const RunResult run = honest_front();
  // The two are a front: the jointed one more accurate, the rigid one cheaper.
  ASSERT_LT(run.designs[0].e_task, run.designs[1].e_task);
  ASSERT_GT(run.designs[0].e_design, run.designs[1].e_design);
  const VerifyReport rep = verify(run, arm());
  EXPECT_TRUE(rep.ok()) << rep.problems.front();
  EXPECT_EQ(rep.designs, 2u);
  EXPECT_EQ(rep.pareto_designs, 2u);
  EXPECT_EQ(rep.max_error_difference, 0.0);
}

// With torque limits verify recomputes every limited joint's torque by
// virtual work: the pitch holding its payload at 30 degrees with half its
// largest torque as effort is exactly at its limit (load 1); at 60 degrees,
// the pose an unconstrained IK finds, it holds sqrt(3) times its effort.
TEST(Verify, RecomputesTheTorquesAndNamesAJointBeyondItsEffort) {
  const problems::Problem p = testing::pitch_payload_problem(2.4525 / 2);
  const model::Design arm{{model::ModuleType{0}}, {0.4}};
  const auto front_at = [&](double theta) { return claimed_front(p, arm, {Eigen::VectorXd::Constant(1, theta)}); };
  const VerifyReport held = verify(front_at(std::numbers::pi / 6), p);
  EXPECT_TRUE(held.ok()) << held.problems.front();
  EXPECT_NEAR(held.max_load, 1.0, 1e-8);
  const VerifyReport broken = verify(front_at(std::numbers::pi / 3), p);
  ASSERT_EQ(broken.problems.size(), 1u);
  EXPECT_NE(broken.problems[0].find("target 1: m1_joint holds -2.12"), std::string::npos) << broken.problems[0];
  EXPECT_NE(broken.problems[0].find("beyond its effort 1.22625"), std::string::npos) << broken.problems[0];
  EXPECT_NEAR(broken.max_load, std::sqrt(3.0), 1e-8);
}

// With a workcell verify re-checks every pose by FCL's collision test of the
// links grown by the clearance: the blocked reach (fixtures/problems.hpp)
// upright clears the block; pointed at its target it passes through it; 1 cm
// of clearance asked, the pose 5 mm from the block's top breaks it, and the
// last 0.3 m of the link exempt, the same pose holds again.
TEST(Verify, RechecksTheClearancesByFclAndNamesALinkInAnObstacle) {
  problems::Problem p = testing::blocked_reach_problem();
  const model::Design d{p.types, {0.4}};
  const auto front_at = [&](double theta) { return claimed_front(p, d, {Eigen::VectorXd::Constant(1, theta)}); };
  const VerifyReport upright = verify(front_at(0), p);
  EXPECT_TRUE(upright.ok()) << upright.problems.front();
  const VerifyReport through = verify(front_at(std::numbers::pi / 2), p);
  ASSERT_EQ(through.problems.size(), 1u);
  EXPECT_NE(through.problems[0].find("target 1: m1_distal comes within the clearance 0 of obstacle \"block\""),
            std::string::npos)
      << through.problems[0];
  // Tilted up by delta from its target, the link's axis passes 0.02 from
  // the block's near top edge (0.2, 0.05): 0.2 sin delta - 0.05 cos delta =
  // 0.02, the capsule 5 mm from the block.
  p.workcell.clearance = 0.01;
  const double delta = std::atan2(0.05, 0.2) + std::asin(0.02 / std::hypot(0.2, 0.05));
  const double theta = std::numbers::pi / 2 - delta;
  EXPECT_FALSE(verify(front_at(theta), p).ok());
  p.workcell.tool_contact = 0.3;
  EXPECT_TRUE(verify(front_at(theta), p).ok());
}

// The verifier's FCL collision test and the solver's distances
// (solver/inner/clearances.hpp) agree on random poses of a P P O S arm in
// the cluttered cell (fixtures/problems.hpp), with self-collision: a pose is
// flagged exactly when its closest pair is nearer than the clearance.
TEST(Verify, AgreesWithTheSolversDistancesOnRandomPoses) {
  const problems::Problem p = testing::cluttered_problem();
  const model::Design d = testing::make_design("P P O S", {0.225, 0.225, 0.15, 0.2});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int flagged = 0, clear = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(5);
    for (int j = 0; j < 4; ++j) q[j] = u(rng);
    q[4] = 0.1 + 0.06 * u(rng);
    const RunResult run = claimed_front(p, d, {q});
    const DesignResult& r = run.designs.front();
    const double least = *r.clearance();
    if (std::abs(least - p.workcell.clearance) < 1e-6) continue;  // too close to call
    const bool ok = verify(run, p).ok();
    EXPECT_EQ(ok, least > p.workcell.clearance) << trial << ": least " << least << " (" << r.targets[0].closest->link
                                                << ", " << r.targets[0].closest->other << ")";
    (ok ? clear : flagged) += 1;
  }
  EXPECT_GT(flagged, 20);
  EXPECT_GT(clear, 20);
}

TEST(Verify, CatchesEveryPlantedFault) {
  caught([](RunResult& r) { r.designs[0].targets[3].error += 1e-6; }, "target 4: error");
  caught([](RunResult& r) { r.designs[0].e_task += 1e-6; }, "sum of errors by FK");
  caught([](RunResult& r) { r.designs[1].e_design -= 0.01; }, "from the design");
  caught([](RunResult& r) { r.designs[0].targets[0].q[1] = 9.0; }, "is outside");
  caught([](RunResult& r) { r.designs[0].targets[2].q.resize(1); }, "joint values, the design has 5 joints");
  caught([](RunResult& r) { r.designs[1].targets.pop_back(); }, "6 targets, the problem has 7");
  caught([](RunResult& r) { r.designs.push_back(r.designs[0]); }, "the same design as designs[0]");
  caught([](RunResult& r) { r.designs[1].design.lengths[0] = 5.0; }, "designs[1]");
  caught([](RunResult& r) { r.hypervolume += 1e-6; }, "from the pareto designs");
  caught([](RunResult& r) { r.reference_point = {6.0, 9.0}; }, "differs from the problem's");
  // A pareto design that another one dominates: a copy of the rigid one
  // (its lengths 1e-13 longer) claiming an E_task 1e-10 worse (within the
  // tolerance of every other check).
  caught(
      [](RunResult& r) {
        r.designs.push_back(r.designs[1]);
        r.designs.back().design.lengths[0] += 1e-13;
        r.designs.back().e_task += 1e-10;
      },
      "dominates pareto design");
}

}  // namespace
}  // namespace rdopt::solver
