// Target kinds (model/target.hpp): each kind's error against its definition
// computed independently, and its derivatives against finite differences, on
// the paper's modules and random catalogs, both chain axes, two angle weights.
#include "rdopt/model/target.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures/catalogs.hpp"
#include "fixtures/designs.hpp"
#include "rdopt/model/kinematics.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

Target random_target(std::mt19937_64& rng, TargetKind kind, double w) {
  Target t(random_pose(rng));
  t.kind = kind;
  t.axis = random_unit(rng);
  t.angle_weight = w;
  return t;
}

// The angle between the tool axis s R_E z and the target's axis, and the rotation angle to the target orientation.
double angle_of(const Chain& chain, const Target& t, const Eigen::Isometry3d& X_WE) {
  if (t.kind == TargetKind::kAxis) {
    const Eigen::Vector3d a = chain.sign() * X_WE.linear().col(2);
    return std::atan2(a.cross(t.axis).norm(), a.dot(t.axis));
  }
  return Eigen::AngleAxisd(t.X_WT.linear() * X_WE.linear().transpose()).angle();
}

TEST(Target, EachKindsErrorIsItsDefinition) {
  std::mt19937_64 rng(71);
  for (int trial = 0; trial < 300; ++trial) {
    const Chain chain =
        random_catalog_chain(rng, random_catalog(rng, 4), 5, trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ);
    const Eigen::VectorXd q = random_q(rng, chain);
    const Eigen::Isometry3d X_WE = end_effector_pose(chain, q);
    for (TargetKind kind : {TargetKind::kPose, TargetKind::kPosition, TargetKind::kAxis}) {
      const double w = trial % 3 == 0 ? 0.3 : 1.0;
      const Target t = random_target(rng, kind, w);
      KinematicsData kd(chain);
      compute_pose_error(chain, q, t, kd);
      const double dp = (t.X_WT.translation() - X_WE.translation()).norm();
      const double theta = kind == TargetKind::kPosition ? 0.0 : angle_of(chain, t, X_WE);
      EXPECT_NEAR(kd.e.norm(), std::sqrt(dp * dp + w * w * theta * theta), 1e-9) << static_cast<int>(kind);
      const PoseErrorNorms n = norms(kd.e, w);
      EXPECT_NEAR(n.position, dp, 1e-12);
      EXPECT_NEAR(n.angle, theta, 1e-9);
    }
  }
}

TEST(Target, EachKindsDerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(73);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 150; ++trial) {
    const bool paper_modules = trial % 2 == 0;
    const ChainAxis axis = trial % 4 < 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ;
    const Chain chain = paper_modules
                            ? paper_chain(random_design(rng, parse_structure("O S P F Y R")), random_pose(rng), axis)
                            : random_catalog_chain(rng, random_catalog(rng, 3), 4, axis);
    const Eigen::VectorXd q = random_q(rng, chain);
    for (TargetKind kind : {TargetKind::kPose, TargetKind::kPosition, TargetKind::kAxis}) {
      const Target t = random_target(rng, kind, trial % 3 == 0 ? 2.0 : 1.0);
      KinematicsData kd(chain), a(chain), b(chain);
      compute_pose_error_derivatives(chain, q, t, kd);
      for (int j = 0; j < chain.num_joints(); ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h, qm[j] -= h;
        compute_pose_error(chain, qp, t, a);
        compute_pose_error(chain, qm, t, b);
        EXPECT_LT((kd.de_dq.col(j) - (a.e - b.e) / (2 * h)).norm(), 2e-6) << static_cast<int>(kind) << " joint " << j;
      }
      for (int m = 0; m < chain.num_modules(); ++m) {
        std::vector<double> Lp = chain.lengths(), Lm = Lp;
        Lp[m] += h, Lm[m] -= h;
        compute_pose_error(chain, Lp, q, t, a);
        compute_pose_error(chain, Lm, q, t, b);
        EXPECT_LT((kd.de_dL.col(m) - (a.e - b.e) / (2 * h)).norm(), 2e-6) << static_cast<int>(kind) << " module " << m;
      }
    }
  }
}

TEST(Target, APoseIsAPoseTargetWithTheSameNumbers) {
  std::mt19937_64 rng(79);
  const Chain chain =
      paper_chain(random_design(rng, parse_structure("O S P F Y R")), random_pose(rng), ChainAxis::kMinusZ);
  const Eigen::VectorXd q = random_q(rng, chain);
  const Eigen::Isometry3d X = random_pose(rng);
  KinematicsData kd(chain);
  compute_pose_error_derivatives(chain, q, X, kd);
  const Vector6d e = kd.e;
  EXPECT_EQ(e, pose_error(X, kd.R_WE, kd.p_WE));  // bit for bit
  Target t(X);
  t.kind = TargetKind::kPosition;
  compute_pose_error(chain, q, t, kd);
  EXPECT_EQ(kd.e.head<3>(), e.head<3>());
  EXPECT_EQ(kd.e.tail<3>().norm(), 0.0);
}

}  // namespace
}  // namespace rdopt::model
