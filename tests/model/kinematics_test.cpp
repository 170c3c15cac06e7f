#include "rdopt/model/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rdopt/model/rotation.hpp"
#include "fixtures/designs.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

constexpr double kHalfPi = M_PI / 2;

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

struct HandCase {
  const char* modules;
  ChainAxis axis;
  std::vector<double> q;
  Eigen::Vector3d p;  // worked out by hand from docs/spec.md
  Eigen::Matrix3d R;
};

// One module of length 0.4 at q = pi/2 (S: q = 0.1), root at the origin.
TEST(ForwardKinematics, MatchesHandComputedPosesForEveryModuleAndBothAxes) {
  Eigen::Matrix3d Rxy;  // Rx(pi/2) Ry(pi/2), columns x = (0,1,0), y = (0,0,1), z = (1,0,0)
  Rxy << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const std::vector<HandCase> cases = {
      {"R", ChainAxis::kPlusZ, {kHalfPi}, {0, -0.2, 0.2}, Rx(kHalfPi)},
      {"P", ChainAxis::kPlusZ, {kHalfPi}, {0.2, 0, 0.2}, Ry(kHalfPi)},
      {"Y", ChainAxis::kPlusZ, {kHalfPi}, {0, 0, 0.4}, Rz(kHalfPi)},
      {"O", ChainAxis::kPlusZ, {kHalfPi, kHalfPi}, {0.2, 0, 0.2}, Rxy},
      {"S", ChainAxis::kPlusZ, {0.1}, {0, 0, 0.5}, I},
      {"F", ChainAxis::kPlusZ, {}, {0, 0, 0.4}, I},
      {"R", ChainAxis::kMinusZ, {kHalfPi}, {0, 0.2, -0.2}, Rx(kHalfPi)},
      {"P", ChainAxis::kMinusZ, {kHalfPi}, {-0.2, 0, -0.2}, Ry(kHalfPi)},
      {"Y", ChainAxis::kMinusZ, {kHalfPi}, {0, 0, -0.4}, Rz(kHalfPi)},
      {"O", ChainAxis::kMinusZ, {kHalfPi, kHalfPi}, {-0.2, 0, -0.2}, Rxy},
      {"S", ChainAxis::kMinusZ, {0.1}, {0, 0, -0.5}, I},
      {"F", ChainAxis::kMinusZ, {}, {0, 0, -0.4}, I},
  };
  for (const HandCase& c : cases) {
    SCOPED_TRACE(std::string(c.modules) + " " + to_string(c.axis));
    const Chain chain(rdopt::testing::paper(), rdopt::testing::make_design(c.modules, {0.4}),
                      Eigen::Isometry3d::Identity(), c.axis);
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(c.q.data(), c.q.size());
    const Eigen::Isometry3d X = end_effector_pose(chain, q);
    EXPECT_LT((X.translation() - c.p).norm(), 1e-15);
    EXPECT_LT((X.linear() - c.R).norm(), 1e-15);
  }
}

TEST(ForwardKinematics, AtZeroTheLinksFormOneStraightLine) {
  const Chain up(rdopt::testing::paper(), rdopt::testing::make_design("R P Y O S F", {0.1, 0.2, 0.3, 0.4, 0.5, 0.06}));
  const Chain down(rdopt::testing::paper(), rdopt::testing::make_design("R P Y O S F", {0.1, 0.2, 0.3, 0.4, 0.5, 0.06}),
                   Eigen::Isometry3d::Identity(), ChainAxis::kMinusZ);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6);
  EXPECT_LT((end_effector_pose(up, q0).translation() - Eigen::Vector3d(0, 0, 1.56)).norm(), 1e-15);
  EXPECT_LT((end_effector_pose(down, q0).translation() - Eigen::Vector3d(0, 0, -1.56)).norm(), 1e-15);
  EXPECT_TRUE(end_effector_pose(down, q0).linear().isIdentity(0));
}

// Planar two-link arm P F P: the textbook formula.
TEST(ForwardKinematics, PlanarTwoLinkArmMatchesTheTextbookFormula) {
  const Chain chain(rdopt::testing::paper(), rdopt::testing::make_design("P F P", {0.2, 0.3, 0.2}));
  for (double t1 : {-2.0, -0.3, 0.0, 0.7, 2.2}) {
    for (double t2 : {-1.9, 0.0, 0.4, 2.3}) {
      const Eigen::Vector3d d1(std::sin(t1), 0, std::cos(t1));
      const Eigen::Vector3d d2(std::sin(t1 + t2), 0, std::cos(t1 + t2));
      const Eigen::Vector3d p = Eigen::Vector3d(0, 0, 0.1) + 0.5 * d1 + 0.1 * d2;
      const Eigen::Isometry3d X = end_effector_pose(chain, Eigen::Vector2d(t1, t2));
      EXPECT_LT((X.translation() - p).norm(), 1e-15);
      EXPECT_LT((X.linear() - Ry(t1 + t2)).norm(), 1e-14);
    }
  }
}

TEST(ForwardKinematics, RespectsTheRootPose) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(1, 2, 3);
  X_WB.linear() = Rz(kHalfPi);
  const Chain chain(rdopt::testing::paper(), rdopt::testing::make_design("P Y", {0.2, 0.1}), X_WB, ChainAxis::kPlusZ);
  const Eigen::Isometry3d X = end_effector_pose(chain, Eigen::Vector2d(kHalfPi, kHalfPi));
  // By hand: up 0.1 to the pitch joint, which turns the link onto the root's x
  // axis = world +y; 0.1 further, then the 0.1 yaw module along world +y.
  EXPECT_LT((X.translation() - Eigen::Vector3d(1, 2.2, 3.1)).norm(), 1e-15);
  EXPECT_LT((X.linear() - Rz(kHalfPi) * Ry(kHalfPi) * Rz(kHalfPi)).norm(), 1e-15);
}

TEST(ForwardKinematics, EqualsTheProductOfSpecTransformsOnRandomChains) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> type(0, 5);
  for (int trial = 0; trial < 200; ++trial) {
    Structure types;
    const int n = 1 + trial % 7;
    for (int m = 0; m < n; ++m) types.push_back(rdopt::testing::all_types()[type(rng)]);
    const Chain chain(rdopt::testing::paper(), testing::random_design(rng, types), testing::random_pose(rng),
                      trial % 2 ? ChainAxis::kPlusZ : ChainAxis::kMinusZ);
    const Eigen::VectorXd q = testing::random_q(rng, chain);
    const Eigen::Isometry3d expected = testing::spec_fk(chain, q);
    const Eigen::Isometry3d X = end_effector_pose(chain, q);
    EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-12);
    EXPECT_LT((X.linear() - expected.linear()).norm(), 1e-12);
    const auto frames = module_frames(chain, q);
    ASSERT_EQ(static_cast<int>(frames.size()), n);
    EXPECT_LT((frames.back().distal.matrix() - expected.matrix()).norm(), 1e-12);
    EXPECT_LT((frames.front().proximal.matrix() - chain.X_WB().matrix()).norm(), 1e-15);
    for (int m = 1; m < n; ++m) {
      EXPECT_LT((frames[m].proximal.matrix() - frames[m - 1].distal.matrix()).norm(), 1e-15);
    }
  }
}

TEST(Chain, JointLayoutAndLimits) {
  const Chain chain(rdopt::testing::paper(),
                    rdopt::testing::make_design("O S P F Y F", {0.2, 0.3, 0.1, 0.05, 0.2, 0.1}));
  EXPECT_EQ(chain.num_joints(), 5);
  EXPECT_EQ(chain.first_joint(0), 0);
  EXPECT_EQ(chain.first_joint(1), 2);
  EXPECT_EQ(chain.first_joint(3), -1);
  EXPECT_EQ(chain.joint_module(4), 4);
  EXPECT_DOUBLE_EQ(chain.q_upper()[2], 0.3);  // S: q in [0, L]
  EXPECT_DOUBLE_EQ(chain.q_lower()[2], 0.0);
  EXPECT_DOUBLE_EQ(chain.q_upper()[4], 2 * M_PI);
  EXPECT_TRUE(chain.within_limits(Eigen::VectorXd::Zero(5)));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q[2] = 0.31;
  EXPECT_FALSE(chain.within_limits(q));
  EXPECT_TRUE(chain.within_limits(chain.clamp(q)));
  EXPECT_THROW(Chain(rdopt::testing::paper(), Design{parse_structure("P"), {0.05}}), std::invalid_argument);
}

TEST(PoseError, NormsSplitPositionAndAngle) {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() = Eigen::Vector3d(0.3, 0, 0.4);
  const Vector6d e = pose_error(X_WT, Rz(0.5), Eigen::Vector3d::Zero());
  const PoseErrorNorms n = norms(e);
  EXPECT_NEAR(n.position, 0.5, 1e-15);
  EXPECT_NEAR(n.angle, 0.5, 1e-15);
  EXPECT_NEAR(n.total, std::sqrt(0.5), 1e-15);
  EXPECT_LT((e.tail<3>() - Eigen::Vector3d(0, 0, -0.5)).norm(), 1e-15);
}

TEST(LogSo3, IsTheInverseOfTheExponentialUpToPi) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (int i = 0; i < 500; ++i) {
    Eigen::Vector3d axis(n(rng), n(rng), n(rng));
    axis.normalize();
    const double angle = (i % 50 == 0) ? 1e-9 * i : M_PI * (i + 0.5) / 500.0;
    const Eigen::Vector3d r = angle * axis;
    const Eigen::Vector3d back = log_so3(Eigen::AngleAxisd(angle, axis).toRotationMatrix());
    EXPECT_LT((back - r).norm(), 1e-9) << "angle " << angle;
  }
  EXPECT_NEAR(log_so3(Rx(M_PI)).norm(), M_PI, 1e-12);
}

TEST(Rpy, RoundTripsAndFollowsFixedAxisConvention) {
  const Eigen::Vector3d rpy(0.3, -0.4, 2.0);
  EXPECT_LT((rotation_from_rpy(rpy) - Rz(2.0) * Ry(-0.4) * Rx(0.3)).norm(), 1e-15);
  EXPECT_LT((rpy_from_rotation(rotation_from_rpy(rpy)) - rpy).norm(), 1e-12);
  Eigen::Matrix3d arm;  // SPEC: rpy (0, -pi/2, 0) has x = world up, z = world -x
  arm << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  EXPECT_LT((rotation_from_rpy(Eigen::Vector3d(0, -kHalfPi, 0)) - arm).norm(), 1e-15);
  const Eigen::Matrix3d lock = rotation_from_rpy(Eigen::Vector3d(0, kHalfPi, 0.7));
  EXPECT_LT((rotation_from_rpy(rpy_from_rotation(lock)) - lock).norm(), 1e-12);
}

}  // namespace
}  // namespace rdopt::model
