#include "solver/structure.hpp"

#include <gtest/gtest.h>

#include "model/kinematics.hpp"
#include "solver/random.hpp"

namespace rdopt::solver {
namespace {

using model::parse_structure;

TEST(Canonicalize, OrdersYawSlideFixedRunsAndKeepsOtherModules) {
  EXPECT_EQ(canonicalize(parse_structure("Y S P F Y")).key(), "S Y P Y F");
  EXPECT_EQ(canonicalize(parse_structure("F Y P S F")).key(), "Y F P S F");
  EXPECT_EQ(canonicalize(parse_structure("P R O")).key(), "P R O");
  EXPECT_EQ(canonicalize(parse_structure("S Y")).key(), canonicalize(parse_structure("Y S")).key());
  EXPECT_FALSE(canonicalize(parse_structure("Y S P")).redundant);
}

TEST(Canonicalize, ReplacesRedundantYawsAndSlidesByFixedModules) {
  const CanonicalStructure yy = canonicalize(parse_structure("P Y Y P"));
  EXPECT_TRUE(yy.redundant);
  EXPECT_EQ(yy.key(), "P Y F P");
  const CanonicalStructure ysy = canonicalize(parse_structure("Y S Y"));  // Y S Y = Y Y S
  EXPECT_TRUE(ysy.redundant);
  EXPECT_EQ(ysy.key(), "S Y F");
  EXPECT_EQ(canonicalize(parse_structure("S F S")).key(), "S F F");
}

TEST(Canonicalize, MergesFixedRunsIntoOneLengthVariable) {
  const CanonicalStructure c = canonicalize(parse_structure("P F F F O F"));
  EXPECT_EQ(model::format_structure(c.reduced), "P F O F");
  EXPECT_EQ(c.run_length, (std::vector<int>{1, 3, 1, 1}));
  EXPECT_DOUBLE_EQ(c.reduced_bounds[1].lower, 0.03);
  EXPECT_DOUBLE_EQ(c.reduced_bounds[1].upper, 1.5);
  const std::vector<double> L = {0.2, 0.9, 0.3, 0.05};
  const std::vector<double> full = expand_lengths(c, L);
  ASSERT_EQ(full.size(), 6u);
  EXPECT_DOUBLE_EQ(full[1] + full[2] + full[3], 0.9);
  const std::vector<double> back = reduce_lengths(c, full);
  for (std::size_t i = 0; i < L.size(); ++i) EXPECT_NEAR(back[i], L[i], 1e-15);
}

// The canonical structure reaches the same poses: with each module's length
// and joint values carried along by the reordering, its FK equals the
// genome's at every q.
TEST(Canonicalize, IsKinematicallyEquivalentToTheGenome) {
  Rng rng(3);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    model::Structure g;
    for (int m = 0; m < 6; ++m) g.push_back(model::kAllModuleTypes[rng.below(6)]);
    const CanonicalStructure c = canonicalize(g);
    if (c.redundant) continue;  // replaced by a dominating structure by design
    std::vector<double> Lg;
    for (auto t : g) Lg.push_back(rng.uniform(model::length_bounds(t).lower, model::length_bounds(t).upper));
    std::vector<double> Lc;
    for (int i = 0; i < 6; ++i) Lc.push_back(Lg[c.source[i]]);
    const model::Chain cg(model::Design{g, Lg}, Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
    const model::Chain cc(model::Design{c.types, Lc}, Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
    const Eigen::VectorXd qg = rng.uniform(cg.q_lower(), cg.q_upper());
    Eigen::VectorXd qc(cc.num_joints());
    for (int m = 0; m < 6; ++m) {
      for (int k = 0; k < model::dof(c.types[m]); ++k) qc[cc.first_joint(m) + k] = qg[cg.first_joint(c.source[m]) + k];
    }
    const Eigen::Isometry3d a = model::end_effector_pose(cg, qg), b = model::end_effector_pose(cc, qc);
    EXPECT_LT((a.matrix() - b.matrix()).norm(), 1e-12) << model::format_structure(g) << " -> " << c.key();
    ++checked;
  }
  EXPECT_GT(checked, 250);
  // Reordering did happen in some of them.
  EXPECT_NE(canonicalize(parse_structure("P Y S F O F")).source, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

}  // namespace
}  // namespace rdopt::solver
