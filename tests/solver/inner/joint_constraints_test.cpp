// The joint NLP under torque limits (joint_constraints.hpp): its optimum against
// one worked out independently, and its Hessian term against differences.
#include "rdopt/solver/inner/joint_constraints.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures/problems.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/joint_nlp.hpp"
#include "rdopt/solver/inner/structure_front.hpp"

namespace rdopt::solver {
namespace {

constexpr double kG = 9.81;

// One pitch module "A", L in [0.2, 0.8], 2 kg/m (each half-link weighs L,
// the distal one's centre L/4 past the joint), a 1 kg payload at the tip:
// at angle theta the joint holds 9.81 |sin theta| (L^2 / 4 + L / 2) N m,
// limited to `effort`; the tip is at (L/2 sin theta, 0, L/2 + L/2 cos theta).
problems::Problem pitch_problem(double effort, const Eigen::Vector3d& target) {
  return testing::pitch_payload_problem(effort,
                                        {.length = {0.2, 0.8}, .mass = 0.0, .mass_per_metre = 2.0, .target = target});
}

// The least error under the limit, worked out apart from the NLP: at length
// L the joint may turn while |sin theta| <= s(L) = effort / (9.81 (L^2/4 +
// L/2)); the best angle points the tip at the target if that holds, else
// stops at asin(s(L)); then the best L on a grid of 200,001 lengths.
double least_error(double effort, const Eigen::Vector3d& target) {
  double best = 1e9;
  for (int k = 0; k <= 200000; ++k) {
    const double L = 0.2 + 0.6 * k / 200000.0, r = L / 2;
    const double s = std::min(1.0, effort / (kG * (L * L / 4 + L / 2)));
    double theta = std::atan2(target.x(), target.z() - r);
    if (std::abs(std::sin(theta)) > s) theta = std::asin(s);  // the target lies at +x, theta in (0, pi/2)
    const Eigen::Vector3d tip(r * std::sin(theta), 0, r + r * std::cos(theta));
    best = std::min(best, (tip - target).norm());
  }
  return best;
}

struct Solved {
  double L, theta, error, torque;
};

Solved solve(const problems::Problem& p, bool with_limits) {
  const model::Chain chain = p.make_chain({p.types, {0.5}});
  const PoseConstraintModel limits = PoseConstraintModel::of(p, p.types, {1});
  const std::vector<model::Target> targets = p.target_poses();
  JointProblem jp{&chain, targets, {{0.2, 0.8}}};
  if (with_limits) jp.limits = &limits;
  JointNlpOptions o;
  o.max_iterations = 300;
  const JointSolution s = solve_joint_nlp(jp, {0.5}, {Eigen::VectorXd::Zero(1)}, o);
  const model::Chain at = chain.with_lengths(s.lengths);
  const double error = (model::end_effector_pose(at, s.q[0]).translation() - p.targets[0].X_WT.translation()).norm();
  const double L = s.lengths[0], theta = s.q[0][0];
  return {L, theta, error, kG * std::abs(std::sin(theta)) * (L * L / 4 + L / 2)};
}

// Without the limit the target (0.3, 0, 0.45) is reached at L = 0.65,
// sin theta = 0.923, at 3.90 N m; with 2 N m the NLP stops on the limit at
// the error worked out above (and holds it), and a looser limit that still
// binds gives a smaller error.
TEST(JointLimits, TheJointNlpHoldsTheLimitAtTheWorkedOutOptimum) {
  const Eigen::Vector3d target(0.3, 0, 0.45);
  const Solved free = solve(pitch_problem(2.0, target), false);
  EXPECT_LT(free.error, 1e-6);
  EXPECT_NEAR(free.L, 0.65, 1e-6);
  EXPECT_NEAR(free.torque, kG * (0.3 / 0.325) * (0.65 * 0.65 / 4 + 0.65 / 2), 1e-6);
  double last = 1e9;
  for (double effort : {1.0, 2.0, 3.0}) {
    const Solved held = solve(pitch_problem(effort, target), true);
    const double expected = least_error(effort, target);
    EXPECT_LE(held.torque, effort * (1 + 1e-6)) << effort;
    EXPECT_NEAR(held.error, expected, 1e-6) << effort;
    EXPECT_GT(held.error, 1e-3) << effort;  // the limit binds
    EXPECT_LT(held.error, last);
    last = held.error;
  }
}

// The Hessian term sum lambda d^2 rho against second differences of the
// ratios themselves (not of the Jacobian it differences).
TEST(JointLimits, TheHessianTermIsSecondDifferencesOfTheRatios) {
  const problems::Problem p = pitch_problem(2.0, {0.3, 0, 0.45});
  const PoseConstraintModel model = PoseConstraintModel::of(p, p.types, {1});
  JointConstraintTerms terms(&model, 1, {{0.2, 0.8}});
  ASSERT_EQ(terms.size(), 1);
  const std::vector<double> L = {0.5};
  terms.set_lengths(0, L);
  const double lambda = 0.8;
  const Eigen::MatrixXd H = terms.weighted_hessians(0, L, {Eigen::VectorXd::Constant(1, 0.7)}, &lambda).front();
  const auto rho = [&](double l, double th) { return model.at({l})->values(Eigen::VectorXd::Constant(1, th))[0]; };
  const double h = 1e-4;
  const double dLL = (rho(0.5 + h, 0.7) - 2 * rho(0.5, 0.7) + rho(0.5 - h, 0.7)) / (h * h);
  const double dqq = (rho(0.5, 0.7 + h) - 2 * rho(0.5, 0.7) + rho(0.5, 0.7 - h)) / (h * h);
  const double dLq =
      (rho(0.5 + h, 0.7 + h) - rho(0.5 + h, 0.7 - h) - rho(0.5 - h, 0.7 + h) + rho(0.5 - h, 0.7 - h)) / (4 * h * h);
  EXPECT_NEAR(H(0, 0), lambda * dLL, 1e-5);
  EXPECT_NEAR(H(1, 1), lambda * dqq, 1e-5);
  EXPECT_NEAR(H(0, 1), lambda * dLq, 1e-5);
  // By hand: rho = -9.81 sin(theta) (L^2/4 + L/2) / 2, so d2 rho / dL2 = -9.81 sin(theta) / 4.
  EXPECT_NEAR(H(0, 0), lambda * -kG * std::sin(0.7) / 4, 1e-5);
}

// A structure solve under the limits on each least-squares path: the sparse
// minimiser first, Ipopt where its optimum breaks a limit (the default), and
// Ipopt alone. Where the limit binds both reach the worked-out least error
// and hold it; where it does not (10 N m), the sparse path reaches the target
// without an Ipopt solve.
TEST(JointLimits, AStructureSolveHoldsTheLimitOnEitherPath) {
  const Eigen::Vector3d target(0.3, 0, 0.45);
  for (NlpPath path : {NlpPath::kAuto, NlpPath::kIpopt}) {
    const problems::Problem bound = pitch_problem(2.0, target), loose = pitch_problem(10.0, target);
    StructureSolveOptions o;
    o.nlp = path;
    const StructureFront held =
        solve_structure_at_length(bound, StructureSpace::of(bound).canonicalize(bound.types), 0.8, o);
    ASSERT_EQ(held.points.size(), 1u);
    const DesignResult& d = held.points.front();
    EXPECT_NEAR(d.e_task, least_error(2.0, target), 1e-6);
    ASSERT_EQ(d.loads.size(), 1u);
    EXPECT_LE(d.loads.front().load, 1 + 1e-6);
    EXPECT_GT(held.summary.nlp_solves, 0);
    const StructureFront free =
        solve_structure_at_length(loose, StructureSpace::of(loose).canonicalize(loose.types), 0.8, o);
    ASSERT_EQ(free.points.size(), 1u);
    EXPECT_LT(free.points.front().e_task, 1e-6);
    if (path == NlpPath::kAuto) {
      EXPECT_EQ(free.summary.nlp_solves, 0);
    }
  }
}

}  // namespace
}  // namespace rdopt::solver
