// The static torques of a robot model: worked out by hand on one- and
// two-body cases, their derivatives in q and in the lengths against finite
// differences (of the robot rebuilt at shifted lengths), and the fused call
// against the three separate ones.
#include "rdopt/model/statics.hpp"

#include <gtest/gtest.h>

#include "fixtures/catalogs.hpp"
#include "fixtures/designs.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

// Static torques worked out by hand (docs/spec.md, "Loads"). P (pitch at L/2)
// standing on +z, L = 0.4, 2 kg per metre of link (no catalog mass), a
// 0.5 kg payload at the tip, g = 9.81 down. At q = pi/2 the distal link
// (0.4 kg, its centre 0.1 m out along +x) and the payload (0.2 m out) pull
// about +y with (0.4 * 0.1 + 0.5 * 0.2) * 9.81 N m; the actuator holds them
// with the opposite torque. Straight up, nothing pulls.
TEST(Statics, StaticTorquesOfAPitchHoldingAPayloadAreWorkedOutByHand) {
  const Chain chain(paper(), testing::make_design("P", {0.4}));
  RobotOptions o;
  o.payload = Payload{.mass = 0.5};
  const RobotModel robot = robot_model(chain, o);
  Eigen::VectorXd q(1);
  q << M_PI / 2;
  EXPECT_NEAR(static_torques(robot, q, standard_gravity())[0], -(0.4 * 0.1 + 0.5 * 0.2) * 9.81, 1e-12);
  q << 0;
  EXPECT_NEAR(static_torques(robot, q, standard_gravity())[0], 0.0, 1e-12);
  // An offset along the tool's x moves the payload's lever arm: at q = 0 the
  // tool frame is the root's, so 0.05 m along +x pulls about +y by 0.5 * 0.05 g.
  o.payload->offset = {0.05, 0, 0};
  EXPECT_NEAR(static_torques(robot_model(chain, o), q, standard_gravity())[0], -0.5 * 0.05 * 9.81, 1e-12);
}

// A link's centre of mass where link_com puts it: the pitch of the hand
// case above (L = 0.4, 0.4 kg per link) with link_com [0.5, 0.9] holds at
// q = pi/2 its distal link 0.9 * 0.2 m out and the payload 0.2 m out; the
// proximal link (0.5) pulls nothing about the joint.
TEST(Statics, ALinksCentreOfMassIsWhereItsModuleSaysAlongIt) {
  std::vector<ModuleSpec> specs{(*paper())[kPitch]};
  specs[0].link_com = {0.5, 0.9};
  const auto catalog = std::make_shared<const Catalog>(std::move(specs), "pitch");
  const Chain chain(catalog, Design{{ModuleType{0}}, {0.4}});
  RobotOptions o;
  o.payload = Payload{.mass = 0.5};
  Eigen::VectorXd q(1);
  q << M_PI / 2;
  EXPECT_NEAR(static_torques(robot_model(chain, o), q, standard_gravity())[0], -(0.4 * 0.18 + 0.5 * 0.2) * 9.81, 1e-12);
  const std::vector<double> wrong_count = {0.5};
  std::vector<ModuleSpec> bad{(*paper())[kPitch]};
  bad[0].link_com = wrong_count;
  EXPECT_THROW(Catalog(std::move(bad), "bad"), std::invalid_argument);
}

// A slide standing on +z carries its rod (L at 2 kg/m, reaching back by its
// range) and the payload: the force it holds them with is (0.6 + 0.5) g up,
// whatever its extension; with gravity along x it holds nothing.
TEST(Statics, AStandingSlideHoldsEverythingAboveIt) {
  const Chain chain(paper(), testing::make_design("S", {0.3}));
  RobotOptions o;
  o.payload = Payload{.mass = 0.5};
  const RobotModel robot = robot_model(chain, o);
  for (double q0 : {0.0, 0.1, 0.3}) {
    Eigen::VectorXd q(1);
    q << q0;
    EXPECT_NEAR(static_torques(robot, q, standard_gravity())[0], (0.6 + 0.5) * 9.81, 1e-12) << q0;
    EXPECT_NEAR(static_torques(robot, q, Eigen::Vector3d(9.81, 0, 0))[0], 0.0, 1e-12) << q0;
  }
}

// The analytic d tau / d q against central differences (step 1e-6) on
// random designs of the paper's and random catalogs, with payloads and
// gravity in random directions.
TEST(Statics, StaticTorqueDerivativesInQAreFiniteDifferences) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Chain chain = trial < 20 ? random_paper_chain(rng, trial)
                                   : random_catalog_chain(rng, random_catalog(rng, 4), 5,
                                                          trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ);
    if (chain.num_joints() == 0) continue;
    RobotOptions o;
    o.payload = Payload{.mass = 1.0 + u(rng), .offset = 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng))};
    const RobotModel robot = robot_model(chain, o);
    const Eigen::Vector3d g = 9.81 * Eigen::Vector3d(u(rng), u(rng), u(rng) - 1.0).normalized();
    const Eigen::VectorXd q = random_q(rng, chain);
    const Eigen::MatrixXd J = static_torque_jacobian(robot, q, g);
    const double h = 1e-6;
    for (int k = 0; k < chain.num_joints(); ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Eigen::VectorXd fd = (static_torques(robot, qp, g) - static_torques(robot, qm, g)) / (2 * h);
      for (int j = 0; j < chain.num_joints(); ++j)
        EXPECT_NEAR(J(j, k), fd[j], 1e-6 * std::max(1.0, std::abs(fd[j])))
            << "trial " << trial << " (" << j << ", " << k << ")";
    }
  }
}

// The analytic d tau / d L against central differences of the torques of
// the robot rebuilt at L +- h, on random designs whose catalogs carry masses
// (fixed and per metre, so the spread over the links moves with L; every
// fourth with random link_com), with payloads and gravity in random
// directions.
TEST(Statics, StaticTorqueDerivativesInTheLengthsAreFiniteDifferences) {
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const CatalogPtr base = trial < 20 ? paper() : random_catalog(rng, 4);
    std::vector<ModuleSpec> specs;
    for (ModuleType t : base->types()) {
      ModuleSpec s = (*base)[t];
      s.mass = trial % 3 == 0 ? 0.0 : 0.3 * (1 + u(rng));
      s.mass_per_metre = trial % 3 == 1 ? 0.0 : 2.0 * (1 + u(rng));
      s.length = {s.length.lower + 1e-3, s.length.upper + 0.1};  // room for L +- h
      if (trial % 4 == 3) s.link_com = random_link_com(rng, s);
      specs.push_back(std::move(s));
    }
    const auto massive = std::make_shared<const Catalog>(std::move(specs), "massive");
    const Chain random = random_catalog_chain(rng, massive, 5, trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ);
    if (random.num_joints() == 0) continue;
    RobotOptions o;
    o.payload = Payload{.mass = 1.0 + u(rng), .offset = 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng))};
    const Eigen::Vector3d g = 9.81 * Eigen::Vector3d(u(rng), u(rng), u(rng) - 1.0).normalized();
    const Eigen::VectorXd q = random_q(rng, random);
    const Eigen::MatrixXd J = static_torque_length_jacobian(robot_model(random, o), random.num_modules(), q, g);
    const double h = 1e-6;
    for (int m = 0; m < random.num_modules(); ++m) {
      std::vector<double> Lp = random.lengths(), Lm = random.lengths();
      Lp[m] += h;
      Lm[m] -= h;
      const Eigen::VectorXd fd = (static_torques(robot_model(random.with_lengths(Lp), o), q, g) -
                                  static_torques(robot_model(random.with_lengths(Lm), o), q, g)) /
                                 (2 * h);
      for (int j = 0; j < random.num_joints(); ++j, ++checked)
        EXPECT_NEAR(J(j, m), fd[j], 1e-6 * std::max(1.0, std::abs(fd[j])))
            << "trial " << trial << " (" << j << ", " << m << ")";
    }
  }
  EXPECT_GT(checked, 200);
}

// The walk's storage is reused from call to call: a long chain, a short one
// and the long one again give the same torques as each alone (its bodies
// and joints resized, nothing left over from the other).
TEST(Statics, AShortChainBetweenTwoLongOnesLeavesTheirTorquesAsTheyWere) {
  std::mt19937_64 rng(3);
  const Chain long_chain = random_paper_chain(rng, 6), short_chain(paper(), testing::make_design("P", {0.4}));
  const Eigen::VectorXd q_long = random_q(rng, long_chain);
  Eigen::VectorXd q_short(1);
  q_short << M_PI / 2;
  RobotOptions o;
  o.payload = Payload{.mass = 0.5};
  const RobotModel a = robot_model(long_chain, o), b = robot_model(short_chain, o);
  StaticTorques first, second, small;
  static_torques_into(a, q_long, standard_gravity(), {.d_q = true, .d_L_modules = 6}, first);
  static_torques_into(b, q_short, standard_gravity(), {.d_q = true, .d_L_modules = 1}, small);
  static_torques_into(a, q_long, standard_gravity(), {.d_q = true, .d_L_modules = 6}, second);
  EXPECT_EQ(first.tau, second.tau);
  EXPECT_EQ(first.d_q, second.d_q);
  EXPECT_EQ(first.d_L, second.d_L);
  ASSERT_EQ(small.tau.size(), 1);
  EXPECT_NEAR(small.tau[0], -(0.4 * 0.1 + 0.5 * 0.2) * 9.81, 1e-12);
  EXPECT_EQ(small.d_q.rows(), 1);
  EXPECT_EQ(small.d_L.cols(), 1);
}

}  // namespace
}  // namespace rdopt::model
