// The rigid-body description the exports share: its bodies' frames compose to
// rdopt's forward kinematics, every moving body weighs something, and a
// module's catalog mass is all there.
#include "rdopt/model/robot_model.hpp"

#include <gtest/gtest.h>

#include "rdopt/model/kinematics.hpp"
#include "fixtures/catalogs.hpp"
#include "fixtures/designs.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

TEST(RobotModel, BodyFramesComposeToTheEndEffectorPose) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    const Chain chain = trial < 30 ? random_paper_chain(rng, trial)
                                   : random_catalog_chain(rng, random_catalog(rng, 4), 5,
                                                          trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ);
    const RobotModel robot = robot_model(chain);
    ASSERT_EQ(robot.bodies.front().name, "base_link");
    ASSERT_EQ(robot.bodies.back().name, "ee_link");
    int moving = 0;
    for (const RobotBody& b : robot.bodies) moving += b.joint != RobotBody::Joint::kFixed;
    ASSERT_EQ(moving, chain.num_joints());
    for (int s = 0; s < 3; ++s) {
      const Eigen::VectorXd q = random_q(rng, chain);
      const Eigen::Isometry3d X = robot.body_poses(q).back(), expected = step_fk(chain, q);
      EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-12);
      EXPECT_LT((X.linear() - expected.linear()).norm(), 1e-12);
    }
  }
}

TEST(RobotModel, EveryMovingBodyHasAPositiveMassAndInertia) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 60; ++trial) {
    const Chain chain = trial < 30 ? random_paper_chain(rng, trial)
                                   : random_catalog_chain(rng, random_catalog(rng, 4), 5, ChainAxis::kPlusZ);
    const RobotModel robot = robot_model(chain);
    for (const RobotBody& b : robot.bodies) {
      if (b.joint == RobotBody::Joint::kFixed) continue;
      EXPECT_GT(b.mass, 0.0) << b.name;
      EXPECT_GT(b.principal_inertia().minCoeff(), 0.0) << b.name;
    }
  }
}

// O's cross link has no extent: a housing sphere of the link radius, 2 radii
// of link at 2 kg/m, and the solid sphere's 2/5 m r^2.
TEST(RobotModel, AJointWithoutExtentGetsAHousingSphere) {
  const Chain chain(paper(), testing::make_design("O F", {0.2, 0.1}));
  RobotOptions o;
  const RobotModel robot = robot_model(chain, o);
  const RobotBody& cross = robot.bodies[robot.find("m1_cross")];
  EXPECT_EQ(cross.shape, RobotBody::Shape::kSphere);
  EXPECT_DOUBLE_EQ(cross.mass, 2.0 * 2 * 0.015);
  EXPECT_DOUBLE_EQ(cross.principal_inertia().x(), 0.4 * cross.mass * 0.015 * 0.015);
  const RobotBody& distal = robot.bodies[robot.find("m1_distal")];
  EXPECT_EQ(distal.shape, RobotBody::Shape::kCylinder);
  EXPECT_DOUBLE_EQ(distal.mass, 2.0 * 0.1);
  // A solid cylinder of length h about its centre: m (3 r^2 + h^2) / 12 across, m r^2 / 2 along.
  EXPECT_DOUBLE_EQ(distal.principal_inertia().x(), 0.2 * (3 * 0.015 * 0.015 + 0.01) / 12);
  EXPECT_DOUBLE_EQ(distal.principal_inertia().z(), 0.2 * 0.015 * 0.015 / 2);
  EXPECT_EQ(robot.find("nothing"), -1);
  // One material per module type in order of first use, the catalog's colour (problems/modules/paper.yaml).
  ASSERT_EQ(robot.materials.size(), 2u);
  EXPECT_EQ(robot.materials[0].name, "rdopt_O");
  EXPECT_EQ(robot.materials[0].colour, "#8e44ad");
  EXPECT_EQ(robot.materials[cross.material].name, "rdopt_O");
  EXPECT_EQ(robot.materials[robot.bodies[robot.find("m2_link")].material].name, "rdopt_F");
}

TEST(RobotModel, ACatalogMassIsSpreadOverTheModulesBodiesHousingIncluded) {
  std::vector<ModuleSpec> specs(1);
  specs[0].name = "K";  // a knuckle: two crossed joints at the proximal end, then a link
  specs[0].length = {0.3, 0.3};
  specs[0].mass = 0.5;
  specs[0].mass_per_metre = 2.0;
  specs[0].steps = {Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitX(), .range = {-1, 1}},
                    Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitY(), .range = {-1, 1}},
                    Step{.kind = Step::Kind::kTranslate, .fraction = 1.0}};
  const auto c = std::make_shared<const Catalog>(specs, "knuckle");
  const RobotModel robot = robot_model(Chain(c, Design{c->parse("K K"), {0.3, 0.3}}));
  double total = 0;
  for (const RobotBody& b : robot.bodies) total += b.mass;
  EXPECT_NEAR(total, 2 * (0.5 + 2.0 * 0.3), 1e-12);
  // Per module: the proximal link has no extent and no joint before it (no
  // shape), the cross link is a housing (2 radii), the distal link 0.3 m.
  const RobotBody& cross = robot.bodies[robot.find("m1_cross")];
  EXPECT_NEAR(cross.mass, 1.1 * 0.03 / 0.33, 1e-12);
  EXPECT_EQ(robot.bodies[robot.find("m1_proximal")].shape, RobotBody::Shape::kNone);
}

TEST(RobotModel, ColoursAreTheCatalogsElseAPalettesElseGreyForFixedModules) {
  EXPECT_EQ(module_colour(*paper(), kRoll), "#1f4fd8");  // problems/modules/paper.yaml
  std::mt19937_64 rng(3);
  const CatalogPtr c = random_catalog(rng, 3);
  for (ModuleType t : c->types()) {
    const std::string colour = module_colour(*c, t);
    EXPECT_EQ(colour.size(), 7u);
    if ((*c)[t].dof() == 0) {
      EXPECT_EQ(colour, "#888888");
    }
  }
}

TEST(RobotModel, OptionsAreValidated) {
  RobotOptions o;
  o.link_radius = 0;
  EXPECT_THROW(robot_model(Chain(paper(), testing::make_design("R F", {0.1, 0.1})), o), std::invalid_argument);
  o = RobotOptions{};
  o.density = std::nan("");
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(RobotModel, APayloadIsABodyOnTheToolFrameWithItsOwnMaterial) {
  const Chain chain(paper(), testing::make_design("P F", {0.2, 0.1}));
  RobotOptions o;
  o.payload = Payload{.mass = 0.5, .offset = {0, 0, 0.05}};
  const RobotModel robot = robot_model(chain, o);
  const RobotBody& p = robot.bodies.back();
  EXPECT_EQ(p.name, "payload");
  EXPECT_EQ(robot.bodies[p.parent].name, "ee_link");
  EXPECT_EQ(p.mass, 0.5);
  EXPECT_EQ(p.X_PB.translation(), Eigen::Vector3d(0, 0, 0.05));
  EXPECT_EQ(robot.materials[p.material].name, "rdopt_payload");
  o.payload->mass = -1;
  EXPECT_THROW(robot_model(chain, o), std::invalid_argument);
}

}  // namespace
}  // namespace rdopt::model
