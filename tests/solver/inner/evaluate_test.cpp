// A design's joint loads (docs/spec.md, "Loads") worked out by hand: P F on
// the paper's catalog (2 kg per metre of link), standing on +z, L = (0.4,
// 0.1), a 0.5 kg payload, g = 9.81 down. With the pitch at q the distal
// part swings out by sin q: P's distal link (0.4 kg, centre 0.1 m from the
// joint), F (0.2 kg, centre 0.25 m) and the payload (0.3 m) pull about +y
// with (0.04 + 0.05 + 0.15) sin(q) g N m.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {
namespace {

problems::Problem loaded(model::CatalogPtr catalog) {
  problems::Problem p = testing::two_module_problem();
  p.catalog = std::move(catalog);
  p.types = p.catalog->types();
  p.targets.resize(2);
  p.payload = model::Payload{.mass = 0.5};
  return p;
}

std::vector<Eigen::VectorXd> poses(double q1, double q2) {
  Eigen::VectorXd a(1), b(1);
  a << q1;
  b << q2;
  return {a, b};
}

TEST(JointLoads, TheLargestTorqueOverThePosesAndWhereAreWorkedOutByHand) {
  const problems::Problem p = loaded(testing::paper());
  const model::Design d = testing::make_design("P F", {0.4, 0.1});
  const std::vector<JointLoad> l = joint_loads(p, d, poses(std::numbers::pi / 4, std::numbers::pi / 2));
  ASSERT_EQ(l.size(), 1u);
  EXPECT_NEAR(l[0].torque, -0.24 * 9.81, 1e-12);
  EXPECT_EQ(l[0].target, 1u);  // the arm held level
  EXPECT_FALSE(l[0].effort.has_value());
  EXPECT_TRUE(std::isnan(l[0].load));
  EXPECT_TRUE(has_loads(p));
  EXPECT_FALSE(has_loads(testing::two_module_problem()));
}

// The same arm with a 2 N m pitch actuator: at 45 degrees it carries
// 0.24 sin(pi/4) g / 2 of its limit, level 0.24 g / 2 (over its limit).
TEST(JointLoads, ALoadIsTheTorqueOverTheStepsEffort) {
  std::vector<model::ModuleSpec> specs;
  for (model::ModuleType t : testing::paper()->types()) specs.push_back((*testing::paper())[t]);
  for (model::ModuleSpec& m : specs)
    if (m.name == "P") m.steps[static_cast<std::size_t>(m.joint_steps()[0])].effort = 2.0;
  const auto catalog = std::make_shared<const model::Catalog>(specs, "efforts");
  const problems::Problem p = loaded(catalog);
  const model::Design d = model::make_design(*catalog, "P F", {0.4, 0.1});
  const std::vector<JointLoad> tilted = joint_loads(p, d, poses(std::numbers::pi / 4, std::numbers::pi / 4));
  ASSERT_EQ(tilted.size(), 1u);
  EXPECT_EQ(tilted[0].effort, 2.0);
  EXPECT_NEAR(tilted[0].load, 0.24 * std::sin(std::numbers::pi / 4) * 9.81 / 2.0, 1e-12);
  EXPECT_NEAR(joint_loads(p, d, poses(0.0, std::numbers::pi / 2))[0].load, 0.24 * 9.81 / 2.0, 1e-12);
  problems::Problem unloaded = p;
  unloaded.payload.reset();
  EXPECT_TRUE(has_loads(unloaded));  // an effort on a type the search uses
}

}  // namespace
}  // namespace rdopt::solver
