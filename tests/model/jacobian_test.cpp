// Every analytic derivative against central finite differences, swept over
// every module type x its position in the chain x chain axis x random states.
#include <gtest/gtest.h>

#include "rdopt/model/kinematics.hpp"
#include "fixtures/designs.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

constexpr double kStep = 1e-6;
constexpr double kTol = 2e-7;

struct Numeric {
  Matrix6Xd J;  // [dp/dq; w] by differences of FK
  Eigen::Matrix3Xd dp_dL;
  Matrix6Xd de_dq, de_dL;
};

Numeric finite_differences(const Chain& chain, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WT) {
  KinematicsData a(chain), b(chain);
  const int nq = chain.num_joints(), nm = chain.num_modules();
  Numeric out{Matrix6Xd(6, nq), Eigen::Matrix3Xd(3, nm), Matrix6Xd(6, nq), Matrix6Xd(6, nm)};
  std::vector<double> L = chain.lengths();
  for (int j = 0; j < nq; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += kStep;
    qm[j] -= kStep;
    compute_pose_error(chain, qp, X_WT, a);
    compute_pose_error(chain, qm, X_WT, b);
    out.J.col(j).head<3>() = (a.p_WE - b.p_WE) / (2 * kStep);
    out.J.col(j).tail<3>() = log_so3(a.R_WE * b.R_WE.transpose()) / (2 * kStep);
    out.de_dq.col(j) = (a.e - b.e) / (2 * kStep);
  }
  for (int m = 0; m < nm; ++m) {
    std::vector<double> Lp = L, Lm = L;
    Lp[m] += kStep;
    Lm[m] -= kStep;
    compute_pose_error(chain, Lp, q, X_WT, a);
    compute_pose_error(chain, Lm, q, X_WT, b);
    out.dp_dL.col(m) = (a.p_WE - b.p_WE) / (2 * kStep);
    out.de_dL.col(m) = (a.e - b.e) / (2 * kStep);
  }
  return out;
}

TEST(Jacobian, MatchesFiniteDifferencesForEveryTypePositionAndAxis) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> other(0, 5);
  int checked = 0, large_rotation_errors = 0;
  for (ModuleType type : rdopt::testing::all_types()) {
    for (int position = 0; position < 3; ++position) {
      for (ChainAxis axis : {ChainAxis::kPlusZ, ChainAxis::kMinusZ}) {
        for (int state = 0; state < 6; ++state) {
          Structure types(3);
          for (int m = 0; m < 3; ++m) types[m] = m == position ? type : rdopt::testing::all_types()[other(rng)];
          const Chain chain =
              rdopt::testing::paper_chain(testing::random_design(rng, types), testing::random_pose(rng), axis);
          const Eigen::VectorXd q = testing::random_q(rng, chain);
          // A target whose rotation error stays away from pi, where log is not smooth.
          Eigen::Isometry3d X_WT;
          KinematicsData kd(chain);
          do {
            X_WT = testing::random_pose(rng);
            compute_pose_error(chain, q, X_WT, kd);
          } while (kd.e.tail<3>().norm() > M_PI - 0.2);
          SCOPED_TRACE(format_structure(types) + " " + to_string(axis) + " state " + std::to_string(state));
          compute_pose_error_derivatives(chain, q, X_WT, kd);
          const Numeric num = finite_differences(chain, q, X_WT);
          if (chain.num_joints() > 0) {
            EXPECT_LT((kd.J_WE - num.J).lpNorm<Eigen::Infinity>(), kTol);
            EXPECT_LT((kd.de_dq - num.de_dq).lpNorm<Eigen::Infinity>(), kTol);
            // The small-angle approximation de_rot/dq = -J_w would be off here.
            if ((kd.de_dq.bottomRows<3>() + kd.J_WE.bottomRows<3>()).lpNorm<Eigen::Infinity>() > 1e-2) {
              ++large_rotation_errors;
            }
          }
          EXPECT_LT((kd.dp_WE_dL - num.dp_dL).lpNorm<Eigen::Infinity>(), kTol);
          EXPECT_LT((kd.de_dL - num.de_dL).lpNorm<Eigen::Infinity>(), kTol);
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 6 * 3 * 2 * 6);
  EXPECT_GT(large_rotation_errors, checked / 2);
}

TEST(Jacobian, LengthOverloadsEqualAChainBuiltWithThoseLengths) {
  const Chain chain(rdopt::testing::paper(),
                    rdopt::testing::make_design("O S P F Y F", {0.2, 0.3, 0.1, 0.05, 0.2, 0.1}));
  const std::vector<double> other = {0.3, 0.15, 0.4, 0.2, 0.02, 0.3};
  const Chain rebuilt = chain.with_lengths(other);
  Eigen::VectorXd q(5);
  q << 0.3, -0.7, 0.1, 1.2, -2.5;
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() << 0.2, 0.1, 0.5;
  KinematicsData a(chain), b(rebuilt);
  compute_pose_error_derivatives(chain, other, q, X_WT, a);
  compute_pose_error_derivatives(rebuilt, q, X_WT, b);
  EXPECT_EQ(a.e, b.e);
  EXPECT_EQ(a.de_dq, b.de_dq);
  EXPECT_EQ(a.de_dL, b.de_dL);
}

TEST(So3RightJacobianInverse, MatchesFiniteDifferencesOfTheLogMap) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d axis(n(rng), n(rng), n(rng));
    axis.normalize();
    const double angle = i < 10 ? 1e-5 * i : (M_PI - 0.05) * (i + 0.5) / 200.0;
    const Eigen::Vector3d r = angle * axis;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    Eigen::Matrix3d numeric;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k] = kStep;
      const Eigen::Matrix3d Rp = R * Eigen::AngleAxisd(kStep, d.normalized()).toRotationMatrix();
      const Eigen::Matrix3d Rm = R * Eigen::AngleAxisd(-kStep, d.normalized()).toRotationMatrix();
      numeric.col(k) = (log_so3(Rp) - log_so3(Rm)) / (2 * kStep);
    }
    EXPECT_LT((so3_right_jacobian_inverse(r) - numeric).lpNorm<Eigen::Infinity>(), 1e-7) << "angle " << angle;
  }
}

}  // namespace
}  // namespace rdopt::model
