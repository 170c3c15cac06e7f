// The MJCF and URDF exports read by MuJoCo, a second parser unrelated to
// rdopt: they compile (every moving body has mass and inertia), and MuJoCo's
// forward kinematics at random joint vectors is rdopt's.
#include <gtest/gtest.h>

#include "model/kinematics.hpp"
#include "model/urdf.hpp"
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
    out.push_back(paper_chain(random_design(rng, types), random_pose(rng), trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ));
  }
  for (int trial = 0; trial < 16; ++trial) {
    out.push_back(random_catalog_chain(rng, random_catalog(rng, 4), 5, trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ));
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

TEST(Mjcf, MujocoReadsTheUrdfWithTheSameFk) {
  std::mt19937_64 rng(18);
  for (const Chain& chain : chains(rng)) {
    const std::string what = chain.catalog().format(chain.types());
    const std::string urdf = to_urdf(chain);
    MujocoModel as_is(urdf, ".urdf");  // MuJoCo's defaults: fixed links fused into their parents
    ASSERT_TRUE(as_is.ok()) << what << ": " << as_is.error();
    MujocoModel mj(urdf_keeping_fixed_links(urdf), ".urdf");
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
