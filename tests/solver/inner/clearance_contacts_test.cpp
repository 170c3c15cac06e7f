// The exported MJCF's workcell against the solver's clearances
// (docs/spec.md, "Obstacles"): MuJoCo, loading the model with the
// obstacles as static geoms and the links as collision capsules, the
// clearance as every geom's margin and gap, reports a contact nearer than
// the clearance at a pose exactly when the solver's closest pair is nearer
// than it; and a design held clear by the solver has no such contact.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "fixtures/designs.hpp"
#include "fixtures/mujoco.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/inner/ik.hpp"

namespace rdopt::solver {
namespace {

TEST(ClearanceContacts, MujocoFindsAContactExactlyWhereTheSolverFindsAPairTooNear) {
  const problems::Problem p = testing::cluttered_problem();
  const model::Design d = testing::make_design("P P O S", {0.225, 0.225, 0.15, 0.2});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<model::NamedState> keys;
  std::vector<double> least;
  while (keys.size() < 150) {
    Eigen::VectorXd q(5);
    for (int j = 0; j < 4; ++j) q[j] = u(rng);
    q[4] = 0.1 + 0.06 * u(rng);
    const ClosestPair c = closest_pairs(p, d, {q}).front();
    // MuJoCo's convex collisions (libccd) are looser than FCL's: poses
    // within 1e-4 m of the clearance are not called; nor the first link's,
    // which MuJoCo, welded to the world, never tests against world geoms;
    // nor a link whose axis is inside an obstacle (deeper than its radius
    // 0.015), where MuJoCo's capsule-box test makes no contact (seen at a
    // link through the middle of the table).
    if (std::abs(c.distance - p.workcell.clearance) < 1e-4 || c.link == "m1_proximal" || c.distance < -0.015) continue;
    keys.push_back({"pose" + std::to_string(keys.size()) + " (" + c.link + " / " + c.other + ")", q});
    least.push_back(c.distance);
  }
  testing::MujocoModel mj(model::to_mjcf(p.make_chain(d), keys, p.export_options("cell")));
  ASSERT_TRUE(mj.ok()) << mj.error();
  int touching = 0;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::vector<std::string> near = mj.contacts_at_key(static_cast<int>(k), p.workcell.clearance);
    const bool too_near = least[k] < p.workcell.clearance;
    EXPECT_EQ(!near.empty(), too_near) << keys[k].name << ": solver's least " << least[k] << ", MuJoCo "
                                       << (near.empty() ? "none" : near.front());
    touching += too_near;
  }
  EXPECT_GT(touching, 20);
  EXPECT_LT(touching, 130);
}

// The blocked reach (fixtures/problems.hpp) as the solver holds it has no
// contact in MuJoCo; its unconstrained pose passes through the block.
TEST(ClearanceContacts, AHeldPoseHasNoContactAndTheUnconstrainedOneHitsTheBlock) {
  const problems::Problem p = testing::blocked_reach_problem();
  const model::Design d{p.types, {0.4}};
  problems::Problem open = p;
  open.workcell = {};
  const std::vector<model::NamedState> keys{{"held", solve_task(p, d, {}).q[0]},
                                            {"free", solve_task(open, d, {}).q[0]}};
  testing::MujocoModel mj(model::to_mjcf(p.make_chain(d), keys, p.export_options("reach")));
  ASSERT_TRUE(mj.ok()) << mj.error();
  EXPECT_TRUE(mj.contacts_at_key(0, 0.0).empty());
  const std::vector<std::string> hit = mj.contacts_at_key(1, 0.0);
  ASSERT_FALSE(hit.empty());
  EXPECT_NE(hit.front().find("block"), std::string::npos) << hit.front();
}

}  // namespace
}  // namespace rdopt::solver
