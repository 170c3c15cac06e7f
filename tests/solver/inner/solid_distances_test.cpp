// The exact distances of a link capsule to a convex primitive and to another
// link (solid_distances.hpp) against FCL's GJK, the library MoveIt measures
// with, on random poses apart; their derivatives in the segment ends against
// central differences, apart and overlapping; and a capsule through a box,
// whose depth is worked out by hand.
#include "rdopt/solver/inner/solid_distances.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <memory>
#include <random>

namespace rdopt::solver {
namespace {

using model::Obstacle;

Eigen::Isometry3d random_pose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  X.translation() = spread * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

// One of the four convex primitives, at a random pose.
Obstacle primitive(int kind, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> size(0.02, 0.2);
  Obstacle o;
  o.name = "o";
  o.X_WO = random_pose(rng, 0.05);
  o.shape = std::array{Obstacle::Shape::kBox, Obstacle::Shape::kCylinder, Obstacle::Shape::kSphere,
                       Obstacle::Shape::kCapsule}[kind];
  o.size = Eigen::Vector3d(size(rng), size(rng), size(rng));
  o.radius = size(rng);
  o.length = 2 * size(rng);
  return o;
}

std::shared_ptr<fcl::CollisionGeometryd> fcl_solid(const Obstacle& o) {
  switch (o.shape) {
    case Obstacle::Shape::kBox:
      return std::make_shared<fcl::Boxd>(o.size);
    case Obstacle::Shape::kCylinder:
      return std::make_shared<fcl::Cylinderd>(o.radius, o.length);
    case Obstacle::Shape::kSphere:
      return std::make_shared<fcl::Sphered>(o.radius);
    default:
      return std::make_shared<fcl::Capsuled>(o.radius, o.length);
  }
}

// A capsule's FCL solid and pose: along z, centred.
std::pair<std::shared_ptr<fcl::CollisionGeometryd>, fcl::Transform3d> fcl_capsule(const WorldSegment& s) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = s.centre();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), s.B - s.A).toRotationMatrix();
  return {std::make_shared<fcl::Capsuled>(s.radius, (s.B - s.A).norm()), X};
}

double fcl_distance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& Xa, const fcl::CollisionGeometryd& b,
                    const fcl::Transform3d& Xb) {
  fcl::DistanceRequestd request(false, false, 0.0, 0.0, 1e-12);
  fcl::DistanceResultd result;
  fcl::distance(&a, Xa, &b, Xb, request, result);
  return result.min_distance;
}

WorldSegment random_segment(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1, 1), r(0.005, 0.03);
  const Eigen::Vector3d A = spread * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return {A, A + 0.25 * Eigen::Vector3d(u(rng), u(rng), u(rng)), r(rng)};
}

// The derivatives of f(segment) in its two ends by central differences.
template <class F>
void differences(const WorldSegment& s, const F& f, Eigen::Vector3d& gA, Eigen::Vector3d& gB) {
  const double h = 1e-6;
  for (int end = 0; end < 2; ++end) {
    for (int k = 0; k < 3; ++k) {
      WorldSegment plus = s, minus = s;
      (end == 0 ? plus.A : plus.B)[k] += h;
      (end == 0 ? minus.A : minus.B)[k] -= h;
      (end == 0 ? gA : gB)[k] = (f(plus) - f(minus)) / (2 * h);
    }
  }
}

TEST(SolidDistances, APrimitivesDistanceIsFclsAndItsDerivativesAreDifferences) {
  std::mt19937_64 rng(11);
  int apart = 0, overlapping = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Obstacle o = primitive(trial % 4, rng);
    const ObstacleShape shape = shapes_of(o).front();
    const WorldSegment s = random_segment(rng, 0.3);
    Eigen::Vector3d gA, gB, nA, nB, scratchA, scratchB;
    const double d = obstacle_distance(s, shape, gA, gB);
    const auto [capsule, X] = fcl_capsule(s);
    const double reference = fcl_distance(*capsule, X, *fcl_solid(o), fcl::Transform3d(o.X_WO.matrix()));
    if (reference > 1e-4) {
      ++apart;
      EXPECT_NEAR(d, reference, 1e-7) << trial;  // GJK's tolerance
    } else {
      ++overlapping;
    }
    differences(
        s, [&](const WorldSegment& x) { return obstacle_distance(x, shape, scratchA, scratchB); }, nA, nB);
    EXPECT_LT((gA - nA).norm() + (gB - nB).norm(), 1e-5) << trial << " at " << d;
  }
  EXPECT_GT(apart, 100);
  EXPECT_GT(overlapping, 20);
}

TEST(SolidDistances, TwoLinksDistanceIsFclsAndItsDerivativesAreDifferences) {
  std::mt19937_64 rng(12);
  int apart = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const WorldSegment s1 = random_segment(rng, 0.2), s2 = random_segment(rng, 0.2);
    Eigen::Vector3d g[4], n[4], scratch[4];
    const double d = link_distance(s1, s2, g);
    const auto [c1, X1] = fcl_capsule(s1);
    const auto [c2, X2] = fcl_capsule(s2);
    const double reference = fcl_distance(*c1, X1, *c2, X2);
    if (reference > 1e-4) {
      ++apart;
      EXPECT_NEAR(d, reference, 1e-9) << trial;
    }
    differences(
        s1, [&](const WorldSegment& x) { return link_distance(x, s2, scratch); }, n[0], n[1]);
    differences(
        s2, [&](const WorldSegment& x) { return link_distance(s1, x, scratch); }, n[2], n[3]);
    for (int e = 0; e < 4; ++e) EXPECT_LT((g[e] - n[e]).norm(), 1e-5) << trial << " end " << e << " at " << d;
  }
  EXPECT_GT(apart, 100);
}

// A capsule of radius r through a box 0.4 x 0.2 x 0.1 along its x axis at
// height z: its segment is deepest where it is inside, 0.05 - |z| below the
// nearer face, so the signed distance is |z| - 0.05 - r, and it grows by 1
// per metre the segment is lifted (z > 0).
TEST(SolidDistances, ACapsuleThroughABoxIsAsDeepAsWorkedOut) {
  Obstacle o;
  o.name = "block";
  o.shape = Obstacle::Shape::kBox;
  o.size = Eigen::Vector3d(0.4, 0.2, 0.1);
  o.X_WO.translation() = Eigen::Vector3d(1, 2, 3);
  const ObstacleShape shape = shapes_of(o).front();
  for (double z : {0.01, 0.02, 0.035}) {
    const WorldSegment s{{0.5, 2, 3 + z}, {1.5, 2, 3 + z}, 0.02};
    Eigen::Vector3d gA, gB;
    EXPECT_NEAR(obstacle_distance(s, shape, gA, gB), z - 0.05 - 0.02, 1e-12) << z;
    EXPECT_NEAR((gA + gB).z(), 1.0, 1e-6) << z;
  }
}

}  // namespace
}  // namespace rdopt::solver
