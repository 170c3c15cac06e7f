// The MJCF and URDF exports read by MuJoCo, a second parser unrelated to
// rdopt: they compile (every moving body has mass and inertia), and MuJoCo's
// forward kinematics at random joint vectors is rdopt's.
#include <gtest/gtest.h>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/model/statics.hpp"
#include "rdopt/model/urdf.hpp"
#include "fixtures/catalogs.hpp"
#include "fixtures/designs.hpp"
#include "fixtures/mujoco.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

std::vector<Chain> chains(std::mt19937_64& rng) {
  std::vector<Chain> out;
  std::uniform_int_distribution<int> type(0, 5);
  for (int trial = 0; trial < 24; ++trial) {
    Structure types;
    for (int m = 0; m < 6; ++m) types.push_back(all_types()[trial < 6 ? trial : type(rng)]);
    out.push_back(
        paper_chain(random_design(rng, types), random_pose(rng), trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ));
  }
  for (int trial = 0; trial < 16; ++trial) {
    out.push_back(
        random_catalog_chain(rng, random_catalog(rng, 4), 5, trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ));
  }
  for (int trial = 0; trial < 8; ++trial) {  // catalog masses, each link's centre where link_com puts it
    std::vector<ModuleSpec> specs;
    const CatalogPtr base = random_catalog(rng, 4);
    for (ModuleType t : base->types()) {
      ModuleSpec s = (*base)[t];
      s.mass = 0.3;
      s.link_com = random_link_com(rng, s);
      specs.push_back(std::move(s));
    }
    out.push_back(random_catalog_chain(rng, std::make_shared<const Catalog>(std::move(specs), "com"), 5,
                                       trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ));
  }
  return out;
}

void expect_same_pose(const Eigen::Isometry3d& X, const Eigen::Isometry3d& expected, const std::string& what) {
  EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-9) << what;
  EXPECT_LT((X.linear() - expected.linear()).norm(), 1e-9) << what;
}

TEST(Mjcf, MujocoCompilesItAndItsFkIsRdopts) {
  std::mt19937_64 rng(17);
  for (const Chain& chain : chains(rng)) {
    const std::string what = chain.catalog().format(chain.types());
    std::vector<NamedState> states;
    for (int k = 0; k < 3; ++k) states.push_back({"state" + std::to_string(k), random_q(rng, chain)});
    MujocoModel mj(to_mjcf(chain, states));
    ASSERT_TRUE(mj.ok()) << what << ": " << mj.error();
    ASSERT_EQ(mj.model().nq, chain.num_joints()) << what;
    ASSERT_EQ(mj.model().nkey, chain.num_joints() > 0 ? 3 : 0);
    ASSERT_EQ(mj.model().nu, chain.num_joints());  // a position servo per joint
    for (int b = 1; b < mj.model().nbody; ++b) {
      if (mj.model().body_dofnum[b] == 0) continue;
      EXPECT_GT(mj.model().body_mass[b], mjMINVAL) << what;
    }
    for (int k = 0; k < 3; ++k) {
      if (mj.model().nkey > 0) {
        EXPECT_EQ(mj.key_qpos(k), states[k].q) << what;
      }
      expect_same_pose(mj.body_pose("ee_link", states[k].q), end_effector_pose(chain, states[k].q), what);
    }
  }
}

// rdopt's static torques are MuJoCo's: for random designs (the paper's
// catalog and random ones with masses, some with link_com), payloads, gravity directions and
// joint vectors, qfrc_bias of the exported MJCF at rest (the generalised
// gravity force, the payload body included) equals static_torques to 1e-9
// relative.
TEST(Mjcf, MujocosGravityForcesAtRestAreRdoptsStaticTorques) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (const Chain& chain : chains(rng)) {
    if (chain.num_joints() == 0) continue;
    ExportOptions o;
    o.robot.payload = Payload{.mass = 1.0 + u(rng), .offset = 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng))};
    o.gravity = 9.81 * Eigen::Vector3d(u(rng), u(rng), u(rng) - 1.0).normalized();
    const RobotModel robot = robot_model(chain, o.robot);
    MujocoModel mj(to_mjcf(chain, {}, o));
    ASSERT_TRUE(mj.ok()) << mj.error();
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd q = random_q(rng, chain);
      for (int i = 0; i < mj.model().nq; ++i) mj.data().qpos[i] = q[i];
      for (int i = 0; i < mj.model().nv; ++i) mj.data().qvel[i] = 0;
      mj_forward(&mj.mutable_model(), &mj.data());
      const Eigen::VectorXd tau = static_torques(robot, q, o.gravity);
      for (int j = 0; j < chain.num_joints(); ++j) {
        EXPECT_NEAR(tau[j], mj.data().qfrc_bias[j], 1e-9 * std::max(1.0, std::abs(tau[j])))
            << chain.catalog().format(chain.types()) << " joint " << j;
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 60);
}

// Each joint's servo force is bounded by its step's effort, or by
// RobotOptions::joint_effort where the step gives none.
TEST(Mjcf, AnActuatorsForceRangeIsItsJointsEffort) {
  MujocoModel mj(to_mjcf(effort_chain(), {}));
  ASSERT_TRUE(mj.ok()) << mj.error();
  ASSERT_EQ(mj.model().nu, 3);
  const double expected[] = {4.1, 40, RobotOptions{}.joint_effort};
  for (int u = 0; u < 3; ++u) {
    EXPECT_EQ(mj.model().actuator_forcerange[2 * u], -expected[u]) << u;
    EXPECT_EQ(mj.model().actuator_forcerange[2 * u + 1], expected[u]) << u;
  }
}

// Loading a keyframe (as MuJoCo's viewer does) holds its pose: every key
// carries the servos' setpoints q + tau(q) / kp (the static torque fed
// forward, kp = 10 x the effort); with gravity on, an arm whose torques are
// within its efforts stays where the key puts it (to 1e-6), one too heavy
// for them sinks but MuJoCo's default 2-ms step stays stable: no warning,
// the joints within their limits and no faster than 10 rad/s or 1 m/s;
// with gravity off the servos pull the joints towards their setpoints.
// 4 simulated seconds of each chain's keyframe.
TEST(Mjcf, AKeyframeHoldsItsPoseInSimulationAtTheDefaultStep) {
  std::mt19937_64 rng(23);
  int simulated = 0, held = 0;
  for (const Chain& chain : chains(rng)) {
    if (chain.num_joints() == 0) continue;
    const std::string what = chain.catalog().format(chain.types());
    const Eigen::VectorXd key = random_q(rng, chain);
    MujocoModel mj(to_mjcf(chain, {{"key", key}}));
    ASSERT_TRUE(mj.ok()) << what << ": " << mj.error();
    mjModel& m = mj.mutable_model();
    mjData& d = mj.data();
    ASSERT_EQ(m.opt.timestep, 0.002) << "MuJoCo's default step";
    const RobotModel robot = robot_model(chain);
    const Eigen::VectorXd tau = static_torques(robot, key, standard_gravity());
    const double effort = RobotOptions{}.joint_effort, kp = 10 * effort;
    const bool holdable = tau.cwiseAbs().maxCoeff() <= effort;
    const Eigen::VectorXd setpoint = (key + tau / kp)
                                         .cwiseMax(chain.q_lower() - Eigen::VectorXd::Constant(key.size(), 0.1))
                                         .cwiseMin(chain.q_upper() + Eigen::VectorXd::Constant(key.size(), 0.1));
    EXPECT_LT((mj.key_ctrl(0) - setpoint).cwiseAbs().maxCoeff(), 1e-12) << what;
    const mjtNum gravity[3] = {m.opt.gravity[0], m.opt.gravity[1], m.opt.gravity[2]};
    for (bool with_gravity : {false, true}) {
      for (int i = 0; i < 3; ++i) m.opt.gravity[i] = with_gravity ? gravity[i] : 0.0;
      mj_resetDataKeyframe(&m, &d, 0);
      for (int step = 0; step < 2000; ++step) mj_step(&m, &d);
      for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d.warning[w].number, 0) << what << ": MuJoCo warning " << w;
      const Eigen::Map<const Eigen::VectorXd> q(d.qpos, m.nq), v(d.qvel, m.nv);
      ASSERT_TRUE(q.allFinite() && v.allFinite()) << what;
      if (!with_gravity) {  // the servos pull each joint from the key towards its setpoint
        const Eigen::VectorXd target = setpoint.cwiseMax(chain.q_lower()).cwiseMin(chain.q_upper());
        EXPECT_LE((q - target).norm(), 0.5 * (key - target).norm() + 1e-12) << what;
        continue;
      }
      if (holdable) {
        EXPECT_LT((q - key).cwiseAbs().maxCoeff(), 1e-6) << what << ": within its efforts the key holds";
        ++held;
      }
      for (int j = 0; j < m.nq; ++j) {
        const double slack = 0.02;  // MuJoCo's soft limits let a joint pressed by gravity pass its range a little
        EXPECT_GE(q[j], m.jnt_range[2 * j] - slack) << what << " joint " << j;
        EXPECT_LE(q[j], m.jnt_range[2 * j + 1] + slack) << what << " joint " << j;
        EXPECT_LT(std::abs(v[j]), m.jnt_type[j] == mjJNT_SLIDE ? 1.0 : 10.0) << what << " joint " << j;
      }
    }
    ++simulated;
  }
  EXPECT_GT(simulated, 30);
  EXPECT_GT(held, 10);
}

TEST(Mjcf, MujocoReadsTheUrdfWithTheSameFk) {
  std::mt19937_64 rng(18);
  for (const Chain& chain : chains(rng)) {
    const std::string what = chain.catalog().format(chain.types());
    // As exported: its <mujoco> element keeps the fixed links (ee_link) as bodies.
    MujocoModel mj(to_urdf(chain), ".urdf");
    ASSERT_TRUE(mj.ok()) << what << ": " << mj.error();
    ASSERT_EQ(mj.model().nq, chain.num_joints()) << what;
    for (int s = 0; s < 3; ++s) {
      const Eigen::VectorXd q = random_q(rng, chain);
      expect_same_pose(mj.body_pose("ee_link", q), end_effector_pose(chain, q), what);
    }
  }
}

// The pre-change URDF, MuJoCo's rejection quoted in issue 27: a moving link
// without an inertial. The check above would catch its return.
TEST(Mjcf, MujocoRejectsAMovingLinkWithoutMassAsTheTestsAssume) {
  std::string urdf = to_urdf(Chain(paper(), testing::make_design("O F", {0.2, 0.1})));
  const std::size_t from = urdf.find("<link name=\"m1_cross\">");
  ASSERT_NE(from, std::string::npos);
  const std::size_t to = urdf.find("</link>", from) + 7;
  urdf.replace(from, to - from, "<link name=\"m1_cross\"/>");
  MujocoModel mj(urdf, ".urdf");
  EXPECT_FALSE(mj.ok());
  EXPECT_NE(mj.error().find("mass and inertia of moving bodies"), std::string::npos) << mj.error();
}

TEST(Mjcf, NamesAreEscapedAndStatesMustFitTheChain) {
  const Chain chain(paper(), testing::make_design("R F", {0.1, 0.1}));
  ExportOptions o;
  o.robot_name = "arm <v2> & \"B\"";
  MujocoModel mj(to_mjcf(chain, {{"a<b", Eigen::VectorXd::Constant(1, 0.5)}}, o));
  ASSERT_TRUE(mj.ok()) << mj.error();
  EXPECT_STREQ(mj.model().names + mj.model().name_keyadr[0], "a<b");
  EXPECT_THROW(to_mjcf(chain, {{"x", Eigen::VectorXd::Zero(2)}}), std::invalid_argument);
}

}  // namespace
}  // namespace rdopt::model
