// Catalogs: the paper's as docs/spec.md fixes it, and random catalogs whose forward
// kinematics and derivatives are checked against an independent product of
// transforms and finite differences.
#include "rdopt/model/catalog.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "fixtures/catalogs.hpp"
#include "fixtures/designs.hpp"
#include "rdopt/model/kinematics.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

TEST(Catalog, ThePapersSixAreSpecsModules) {
  const Catalog& c = *paper();
  EXPECT_EQ(c.names(), "R P Y O S F");
  const double pi = std::numbers::pi;
  for (const char* n : {"R", "P", "O"}) {
    const ModuleSpec& m = c[*c.find(n)];
    EXPECT_EQ(m.length.lower, 0.1);
    EXPECT_EQ(m.length.upper, 0.5);
    for (int k = 0; k < m.dof(); ++k) {
      EXPECT_EQ(m.joint_range(k, 0.3).lower, -0.75 * pi);
      EXPECT_EQ(m.joint_range(k, 0.3).upper, 0.75 * pi);
      EXPECT_TRUE(m.is_revolute(k));
    }
  }
  EXPECT_EQ(c[*c.find("O")].dof(), 2);
  EXPECT_EQ(c[*c.find("F")].dof(), 0);
  EXPECT_EQ(c[*c.find("Y")].joint_range(0, 0.2).upper, 2 * pi);
  EXPECT_EQ(c[*c.find("Y")].length.lower, 0.01);
  const ModuleSpec& s = c[*c.find("S")];
  EXPECT_FALSE(s.is_revolute(0));
  EXPECT_TRUE(s.is_proportional(0));
  EXPECT_EQ(s.joint_range(0, 0.37).lower, 0.0);
  EXPECT_EQ(s.joint_range(0, 0.37).upper, 0.37);
  for (ModuleType t : c.types()) {
    EXPECT_EQ(c[t].joint_cost, 1.0);
    EXPECT_EQ(c[t].length_cost, 1.0);
  }
  EXPECT_EQ(c.find("R"), kRoll);
  EXPECT_EQ(c.find("F"), kFixed);
}

TEST(Catalog, ParsesAndFormatsStructuresByName) {
  EXPECT_EQ(paper()->format(paper()->parse("PFOFOF")), "P F O F O F");
  EXPECT_EQ(paper()->format(paper()->parse("P, F O")), "P F O");
  std::vector<ModuleSpec> specs(2);
  specs[0].name = "servo";
  specs[0].steps = {Step{.kind = Step::Kind::kTranslate, .fraction = 1.0}};
  specs[1].name = "S2";
  specs[1].steps = specs[0].steps;
  const Catalog c(specs, "two");
  EXPECT_FALSE(c.single_letter_names());
  EXPECT_EQ(c.format(c.parse("servo S2 servo")), "servo S2 servo");
  try {
    (void)c.parse("servo X");
    FAIL();
  } catch (const std::invalid_argument& e) {
    // Counted in modules, not characters.
    EXPECT_NE(std::string(e.what()).find("unknown module type 'X' (module 2 of \"servo X\""), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("servo S2"), std::string::npos);
  }
}

TEST(Catalog, RefusesMalformedModules) {
  const auto refuses = [](ModuleSpec m, const std::string& what) {
    try {
      (void)Catalog({m}, "t");
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  ModuleSpec ok;
  ok.name = "A";
  ok.steps = {Step{.kind = Step::Kind::kTranslate, .fraction = 1.0}};
  ModuleSpec m = ok;
  m.length = {0.0, 0.5};
  refuses(m, "lower bound must be positive");
  m = ok, m.length = {0.4, 0.3};
  refuses(m, "above its upper bound");
  m = ok, m.steps.push_back(Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::Zero(), .range = {-1, 1}});
  refuses(m, "non-zero vector");
  m = ok, m.steps.push_back(Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitX(), .range = {1, -1}});
  refuses(m, "above its upper end");
  m = ok,
  m.steps.push_back(Step{.kind = Step::Kind::kPrismatic, .vector = Eigen::Vector3d::UnitZ(), .range = {0.2, 0.2}});
  refuses(m, "makes no motion");
  m = ok, m.steps.clear();
  refuses(m, "at least one step");
  m = ok, m.name = "a b";
  refuses(m, "blanks");
  EXPECT_THROW((void)Catalog({ok, ok}, "t"), std::invalid_argument);  // a name twice
}

TEST(Catalog, RandomCatalogsFkEqualsTheProductOfTheirStepsOnBothAxes) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    const Chain chain =
        random_catalog_chain(rng, random_catalog(rng, 4), 5, trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ);
    const Eigen::VectorXd q = random_q(rng, chain);
    const Eigen::Isometry3d expected = step_fk(chain, q), X = end_effector_pose(chain, q);
    EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-12) << trial;
    EXPECT_LT((X.linear() - expected.linear()).norm(), 1e-12) << trial;
    const auto frames = module_frames(chain, q);
    EXPECT_LT((frames.back().distal.translation() - expected.translation()).norm(), 1e-12) << trial;
  }
}

TEST(Catalog, RandomCatalogsJacobiansMatchFiniteDifferences) {
  std::mt19937_64 rng(37);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Chain chain =
        random_catalog_chain(rng, random_catalog(rng, 3), 4, trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ);
    const Eigen::VectorXd q = random_q(rng, chain);
    const Eigen::Isometry3d X_WT = random_pose(rng);
    KinematicsData kd(chain), a(chain), b(chain);
    compute_pose_error_derivatives(chain, q, X_WT, kd);
    for (int j = 0; j < chain.num_joints(); ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h, qm[j] -= h;
      compute_pose_error(chain, qp, X_WT, a);
      compute_pose_error(chain, qm, X_WT, b);
      EXPECT_LT((kd.J_WE.col(j).head<3>() - (a.p_WE - b.p_WE) / (2 * h)).norm(), 1e-7) << trial;
      EXPECT_LT((kd.J_WE.col(j).tail<3>() - log_so3(a.R_WE * b.R_WE.transpose()) / (2 * h)).norm(), 1e-7) << trial;
      EXPECT_LT((kd.de_dq.col(j) - (a.e - b.e) / (2 * h)).norm(), 1e-6) << trial;
    }
    for (int m = 0; m < chain.num_modules(); ++m) {
      std::vector<double> Lp = chain.lengths(), Lm = Lp;
      Lp[m] += h, Lm[m] -= h;
      compute_pose_error(chain, Lp, q, X_WT, a);
      compute_pose_error(chain, Lm, q, X_WT, b);
      EXPECT_LT((kd.dp_WE_dL.col(m) - (a.p_WE - b.p_WE) / (2 * h)).norm(), 1e-7) << trial;
      EXPECT_LT((a.R_WE - b.R_WE).norm(), 1e-12) << "a rotation depends on a length";
    }
  }
}

TEST(Catalog, EDesignWeighsJointsAndMetresByTheirCosts) {
  std::vector<ModuleSpec> specs(1);
  specs[0].name = "A";
  specs[0].length = {0.1, 0.5};
  specs[0].joint_cost = 2.5;
  specs[0].length_cost = 3.0;
  specs[0].steps = {Step{.kind = Step::Kind::kTranslate, .fraction = 1.0},
                    Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitX(), .range = {-1, 1}},
                    Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitY(), .range = {-1, 1}}};
  const Catalog c(specs, "costs");
  const Design d{c.parse("A A"), {0.2, 0.3}};
  EXPECT_DOUBLE_EQ(e_design(c, d), 2 * 2 * 2.5 + 3.0 * 0.5);
  EXPECT_EQ(c.joint_count(d.types), 4);
}

}  // namespace
}  // namespace rdopt::model
