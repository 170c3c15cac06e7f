#include "fixtures/paper_space.hpp"
#include "solver/core/structure.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <set>
#include <string>

#include "model/kinematics.hpp"
#include "solver/core/random.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;



TEST(Canonicalize, OrdersYawSlideFixedRunsAndKeepsOtherModules) {
  EXPECT_EQ(rdopt::testing::paper_space().canonicalize(parse_structure("Y S P F Y")).key(), "S Y P Y F");
  EXPECT_EQ(rdopt::testing::paper_space().canonicalize(parse_structure("F Y P S F")).key(), "Y F P S F");
  EXPECT_EQ(rdopt::testing::paper_space().canonicalize(parse_structure("P R O")).key(), "P R O");
  EXPECT_EQ(rdopt::testing::paper_space().canonicalize(parse_structure("S Y")).key(), rdopt::testing::paper_space().canonicalize(parse_structure("Y S")).key());
  EXPECT_FALSE(rdopt::testing::paper_space().canonicalize(parse_structure("Y S P")).redundant);
}

TEST(Canonicalize, ReplacesRedundantYawsAndSlidesByFixedModules) {
  const CanonicalStructure yy = rdopt::testing::paper_space().canonicalize(parse_structure("P Y Y P"));
  EXPECT_TRUE(yy.redundant);
  EXPECT_EQ(yy.key(), "P Y F P");
  const CanonicalStructure ysy = rdopt::testing::paper_space().canonicalize(parse_structure("Y S Y"));  // Y S Y = Y Y S
  EXPECT_TRUE(ysy.redundant);
  EXPECT_EQ(ysy.key(), "S Y F");
  EXPECT_EQ(rdopt::testing::paper_space().canonicalize(parse_structure("S F S")).key(), "S F F");
}

TEST(Canonicalize, MergesFixedRunsIntoOneLengthVariable) {
  const CanonicalStructure c = rdopt::testing::paper_space().canonicalize(parse_structure("P F F F O F"));
  EXPECT_EQ(rdopt::testing::format_structure(c.reduced), "P F O F");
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
    for (int m = 0; m < 6; ++m) g.push_back(rdopt::testing::all_types()[rng.below(6)]);
    const CanonicalStructure c = rdopt::testing::paper_space().canonicalize(g);
    if (c.redundant) continue;  // replaced by a dominating structure by design
    std::vector<double> Lg;
    for (auto t : g) Lg.push_back(rng.uniform(rdopt::testing::length_bounds(t).lower, rdopt::testing::length_bounds(t).upper));
    std::vector<double> Lc;
    for (int i = 0; i < 6; ++i) Lc.push_back(Lg[c.source[i]]);
    const model::Chain cg = rdopt::testing::paper_chain(model::Design{g, Lg}, Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
    const model::Chain cc = rdopt::testing::paper_chain(model::Design{c.types, Lc}, Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
    const Eigen::VectorXd qg = rng.uniform(cg.q_lower(), cg.q_upper());
    Eigen::VectorXd qc(cc.num_joints());
    for (int m = 0; m < 6; ++m) {
      for (int k = 0; k < rdopt::testing::dof(c.types[m]); ++k) qc[cc.first_joint(m) + k] = qg[cg.first_joint(c.source[m]) + k];
    }
    const Eigen::Isometry3d a = model::end_effector_pose(cg, qg), b = model::end_effector_pose(cc, qc);
    EXPECT_LT((a.matrix() - b.matrix()).norm(), 1e-12) << rdopt::testing::format_structure(g) << " -> " << c.key();
    ++checked;
  }
  EXPECT_GT(checked, 250);
  // Reordering did happen in some of them.
  EXPECT_NE(rdopt::testing::paper_space().canonicalize(parse_structure("P Y S F O F")).source, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

// A sequence is canonical when every maximal run of Y, S and F modules reads S?, Y?, F* (at most one S and one Y,
// in that order): checked on every genome, independently of canonicalize.
bool reads_canonically(const model::Structure& g) {
  using model::ModuleType;
  for (std::size_t i = 0; i < g.size();) {
    std::size_t j = i;
    int stage = 0;  // 0: S may come, 1: Y may come, 2: only F
    bool ok = true;
    for (; j < g.size() && (g[j] == rdopt::testing::kSlide || g[j] == rdopt::testing::kYaw || g[j] == rdopt::testing::kFixed); ++j) {
      const int s = g[j] == rdopt::testing::kSlide ? 0 : g[j] == rdopt::testing::kYaw ? 1 : 2;
      if (s < stage || (s < 2 && s == stage && j > i && g[j - 1] == g[j])) ok = false;
      stage = s + (s < 2);
    }
    if (!ok) return false;
    i = j == i ? i + 1 : j;
  }
  return true;
}

TEST(CanonicalStructures, AreTheGenomesThatReadCanonicallyOrderedByDofThenLength) {
  for (int n = 1; n <= 5; ++n) {
    std::set<std::string> expected;
    model::Structure g(static_cast<std::size_t>(n));
    int total = 1;
    for (int m = 0; m < n; ++m) total *= 6;
    for (int i = 0; i < total; ++i) {
      for (int m = 0, x = i; m < n; ++m, x /= 6) g[static_cast<std::size_t>(m)] = rdopt::testing::all_types()[x % 6];
      if (reads_canonically(g)) expected.insert(rdopt::testing::format_structure(g));
    }
    const auto all = rdopt::testing::paper_space().all_canonical_structures(n);
    std::set<std::string> got;
    for (const auto& c : all) got.insert(c.key());
    EXPECT_EQ(got.size(), all.size()) << n;
    EXPECT_EQ(got, expected) << n;
    for (std::size_t k = 1; k < all.size(); ++k) {
      EXPECT_LE(rdopt::testing::joint_count(all[k - 1].types), rdopt::testing::joint_count(all[k].types));
    }
  }
  // docs/hybrid.md: 23,605 for six modules, 15 of them with at most one joint variable.
  EXPECT_EQ(rdopt::testing::paper_space().all_canonical_structures(6).size(), 23605u);
}

// The hybrid's first generation and pre-screen take the structures of few DOF for any module count: the same
// structures, in the same order and from the same genomes, as filtering the whole list.
TEST(CanonicalStructures, UpToADofAreAPrefixOfTheWholeList) {
  for (int n = 1; n <= 6; ++n) {
    const auto all = rdopt::testing::paper_space().all_canonical_structures(n);
    for (int d = 0; d <= 2 * n; ++d) {
      const auto few = rdopt::testing::paper_space().canonical_structures(n, d);
      std::size_t k = 0;
      while (k < all.size() && rdopt::testing::joint_count(all[k].types) <= d) ++k;
      ASSERT_EQ(few.size(), k) << n << " " << d;
      for (std::size_t i = 0; i < k; ++i) {
        EXPECT_EQ(few[i].types, all[i].types);
        EXPECT_EQ(few[i].source, all[i].source) << all[i].key();
        EXPECT_EQ(few[i].reduced, all[i].reduced);
        EXPECT_EQ(few[i].run_length, all[i].run_length);
      }
      EXPECT_EQ(rdopt::testing::paper_space().canonical_structure_count(n, d), static_cast<long long>(k)) << n << " " << d;
    }
  }
  // Twelve modules, at most one joint: all F, R or P at any of the 12 places, and Y or S (with F only, the whole
  // chain is one run: Y F ... F, S F ... F).
  const auto twelve = rdopt::testing::paper_space().canonical_structures(12, 1);
  EXPECT_EQ(twelve.size(), 1u + 2 * 12 + 2);
  EXPECT_EQ(rdopt::testing::paper_space().canonical_structure_count(12, 1), 27);
  EXPECT_EQ(rdopt::testing::paper_space().canonical_structure_count(64, 1000), LLONG_MAX);  // saturates
  EXPECT_LT(rdopt::testing::paper_space().canonical_structure_count(26, 52), LLONG_MAX);
  EXPECT_EQ(rdopt::testing::paper_space().canonical_structure_count(12, 3), static_cast<long long>(rdopt::testing::paper_space().canonical_structures(12, 3).size()));
  EXPECT_THROW(rdopt::testing::paper_space().all_canonical_structures(12), std::invalid_argument);
}

}  // namespace
}  // namespace rdopt::solver
