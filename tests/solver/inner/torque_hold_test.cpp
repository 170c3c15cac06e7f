// The physical check of the torque limits (docs/spec.md, "Loads"): the
// exported MJCF's servos hold every keyframe of a design of servo-pick-load
// (Dynamixel efforts, a 0.5 kg part) under gravity for 2 s of simulated time,
// the tool within 1 mm of its pose and every actuator force within its
// limit; the same design at the joint vectors an IK that ignores the limits
// finds does not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures/mujoco.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/model/statics.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/inner/ik.hpp"

namespace rdopt::solver {
namespace {

struct Hold {
  double tool_drift = 0;   // largest distance of the tool from its keyframe pose, m
  double force_ratio = 0;  // largest |actuator force| / its effort
};

// Each keyframe simulated 2 s (1000 steps of 2 ms) from rest.
std::vector<Hold> simulate(const problems::Problem& p, const model::Design& d, const std::vector<Eigen::VectorXd>& q) {
  const model::Chain chain = p.make_chain(d);
  std::vector<model::NamedState> keys;
  for (std::size_t t = 0; t < q.size(); ++t) keys.push_back({p.targets[t].name, q[t]});
  testing::MujocoModel mj(model::to_mjcf(chain, keys, p.export_options("hold")));
  EXPECT_TRUE(mj.ok()) << mj.error();
  mjModel& m = mj.mutable_model();
  mjData& data = mj.data();
  const int ee = mj_name2id(&m, mjOBJ_SITE, "ee");
  std::vector<Hold> out;
  for (std::size_t t = 0; t < q.size(); ++t) {
    mj_resetDataKeyframe(&m, &data, static_cast<int>(t));
    const Eigen::Vector3d wanted = model::end_effector_pose(chain, q[t]).translation();
    Hold h;
    for (int step = 0; step < 1000; ++step) {
      mj_step(&m, &data);
      const Eigen::Vector3d at(data.site_xpos[3 * ee], data.site_xpos[3 * ee + 1], data.site_xpos[3 * ee + 2]);
      h.tool_drift = std::max(h.tool_drift, (at - wanted).norm());
      for (int u = 0; u < m.nu; ++u)
        h.force_ratio = std::max(h.force_ratio, std::abs(data.actuator_force[u]) / m.actuator_forcerange[2 * u + 1]);
    }
    out.push_back(h);
  }
  return out;
}

const model::Design kDesign(const problems::Problem& p) {
  // The most accurate design of servo-pick-load's front without the limits
  // (--structures 100, seed 1): at its own joint vectors 5 of the 6 targets
  // need more than the small servo's 3.4 N m at its second joint.
  return {p.catalog->parse("TwL Hy K HyL HyL"), {0.1, 0.065, 0.309, 0.085, 0.085}};
}

// MuJoCo's gravity forces (qfrc_bias at rest, the payload body included) of
// the exported MJCF against rdopt's torques on 20 random designs and joint
// vectors of the shipped payload task.
TEST(TorqueHold, MujocosGravityForcesAreRdoptsTorquesOnTheShippedPayloadTask) {
  const problems::Problem& p = testing::shipped_problem("servo-pick-load");
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    model::Design d;
    for (int m = 0; m < p.num_modules; ++m) {
      const model::ModuleType t = p.types[rng() % p.types.size()];
      const model::Interval L = (*p.catalog)[t].length;
      d.types.push_back(t);
      d.lengths.push_back(L.lower + u(rng) * (L.upper - L.lower));
    }
    const model::Chain chain = p.make_chain(d);
    if (chain.num_joints() == 0) continue;
    Eigen::VectorXd q(chain.num_joints());
    for (int j = 0; j < q.size(); ++j) q[j] = chain.q_lower()[j] + u(rng) * (chain.q_upper()[j] - chain.q_lower()[j]);
    testing::MujocoModel mj(model::to_mjcf(chain, {}, p.export_options("bias")));
    ASSERT_TRUE(mj.ok()) << mj.error();
    ASSERT_GE(mj_name2id(&mj.model(), mjOBJ_BODY, "payload"), 0);
    mjData& data = mj.data();
    for (int j = 0; j < q.size(); ++j) data.qpos[j] = q[j], data.qvel[j] = 0.0;
    mj_forward(&mj.mutable_model(), &data);
    const Eigen::VectorXd tau = model::static_torques(model::robot_model(chain, p.robot_options()), q, p.gravity);
    for (int j = 0; j < q.size(); ++j, ++compared)
      EXPECT_NEAR(tau[j], data.qfrc_bias[j], 1e-9 * std::max(1.0, std::abs(tau[j]))) << p.format(d.types) << " " << j;
  }
  EXPECT_GT(compared, 40);
}

TEST(TorqueHold, EveryKeyframeOfADesignWithinItsLimitsHoldsInMujoco) {
  const problems::Problem& p = testing::shipped_problem("servo-pick-load");
  const DesignResult r = evaluate_design(p, kDesign(p), {.seed = 1});
  ASSERT_LE(*max_load(p, r), 1.0 + 1e-7);
  std::vector<Eigen::VectorXd> q;
  for (const TargetResult& t : r.targets) q.push_back(t.q);
  const std::vector<Hold> held = simulate(p, kDesign(p), q);
  for (std::size_t t = 0; t < held.size(); ++t) {
    EXPECT_LT(held[t].tool_drift, 1e-3) << p.targets[t].name;
    EXPECT_LE(held[t].force_ratio, 1.0 + 1e-6) << p.targets[t].name;
  }
}

TEST(TorqueHold, AKeyframeBeyondItsLimitsSinksInMujoco) {
  const problems::Problem& p = testing::shipped_problem("servo-pick-load");
  const model::Chain chain = p.make_chain(kDesign(p));
  IkSolver free(chain, {.seed = 1});  // no limits: the poses of the unconstrained problem
  const auto limits = TorqueLimits::of(p, chain);
  std::vector<Eigen::VectorXd> q;
  int beyond = 0;
  for (const problems::Target& t : p.targets) {
    q.push_back(free.solve_pose(t).q);
    beyond += limits->violation(q.back()) > 1e-3;
  }
  ASSERT_GT(beyond, 0) << "the unconstrained poses must break a limit somewhere";
  const std::vector<Hold> held = simulate(p, kDesign(p), q);
  int sank = 0;
  for (std::size_t t = 0; t < held.size(); ++t) {
    if (limits->violation(q[t]) > 1e-3) {
      EXPECT_GT(held[t].tool_drift, 1e-3) << p.targets[t].name << ": beyond its limit, it cannot be held";
      sank += held[t].tool_drift > 1e-3;
    }
  }
  EXPECT_EQ(sank, beyond);
}

}  // namespace
}  // namespace rdopt::solver
