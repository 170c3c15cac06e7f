// The workcell as constraints: distances of a one-joint arm worked out by
// hand for every shape, the pairs self-collision checks, the tool's
// exemption, and the derivatives in q and in reduced lengths against
// finite differences.
#include "rdopt/solver/inner/clearances.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/inner/joint_nlp.hpp"
#include "rdopt/solver/inner/pose_constraints.hpp"

namespace rdopt::solver {
namespace {

using model::Obstacle;

Obstacle box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  Obstacle o;
  o.name = name;
  o.shape = Obstacle::Shape::kBox;
  o.size = size;
  o.X_WO.translation() = centre;
  return o;
}

Obstacle sphere(const std::string& name, double radius, const Eigen::Vector3d& centre) {
  Obstacle o;
  o.name = name;
  o.shape = Obstacle::Shape::kSphere;
  o.radius = radius;
  o.X_WO.translation() = centre;
  return o;
}

Obstacle plane(const std::string& name, const Eigen::Vector3d& normal, double offset) {
  Obstacle o;
  o.name = name;
  o.shape = Obstacle::Shape::kPlane;
  o.normal = normal;
  o.offset = offset;
  return o;
}

// The box as a mesh of 12 triangles.
Obstacle box_mesh(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  Obstacle o;
  o.name = name;
  o.shape = Obstacle::Shape::kMesh;
  o.X_WO.translation() = centre;
  for (int i = 0; i < 8; ++i) {
    o.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                            (i & 4 ? 0.5 : -0.5) * size.z());
  }
  o.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                 {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  return o;
}

// The paper's catalog: a P module of length 0.4 is a link up z to its joint
// at 0.2 (about y), then 0.2 more: at theta the distal link runs from
// (0, 0, 0.2) to (0, 0, 0.2) + 0.2 (sin theta, 0, cos theta); both links are
// capsules of radius 0.015.
problems::Problem one_pitch(std::vector<Obstacle> obstacles, double clearance = 0) {
  problems::Problem p;
  p.num_modules = 1;
  p.workcell.obstacles = std::move(obstacles);
  p.workcell.clearance = clearance;
  return p;
}

Eigen::VectorXd at(double theta) { return Eigen::VectorXd::Constant(1, theta); }

// Meshes of two boxes, one stacked on the other, as a cell's walls are
// built (tests/problems/workcell_test.cpp's enclosure): sharing a whole
// face (its two triangles dropped, inside their union) they are one closed
// solid; touching along part of a face and one edge (the four triangles
// at that edge join neither) two closed parts. Either way a point inside
// either box is inside the mesh, one above is not, and every distance of
// the one-joint arm is the two primitive boxes' least (to 1e-7 m, FCL's GJK
// on triangles against on boxes).
Obstacle stacked(const Eigen::Vector3d& upper_size, const Eigen::Vector3d& upper_centre) {
  Obstacle pair = box_mesh("pair", {0.1, 0.2, 0.1}, {0.3, 0, 0.05});
  const Obstacle upper = box_mesh("pair", upper_size, upper_centre);
  for (const auto& t : upper.triangles) pair.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  for (const Eigen::Vector3d& v : upper.vertices) pair.vertices.push_back(v + upper_centre - pair.X_WO.translation());
  return pair;
}

TEST(Clearances, AMeshOfTwoTouchingBoxesHoldsTheirInsidesAndMeasuresAsThem) {
  const model::Design arm = testing::make_design("P", {0.4});
  for (const auto& [size, centre] : {std::pair{Eigen::Vector3d(0.1, 0.2, 0.1), Eigen::Vector3d(0.3, 0, 0.15)},
                                     std::pair{Eigen::Vector3d(0.1, 0.1, 0.1), Eigen::Vector3d(0.3, 0.05, 0.15)}}) {
    model::Workcell cell;
    cell.obstacles = {stacked(size, centre)};
    EXPECT_EQ(obstacles_at(cell, {0.3, -0.05, 0.04}), std::vector<std::string>{"pair"});
    EXPECT_EQ(obstacles_at(cell, {0.32, 0.02, 0.17}), std::vector<std::string>{"pair"});
    EXPECT_TRUE(obstacles_at(cell, {0.3, 0.05, 0.25}).empty());
    const problems::Problem meshed = one_pitch(cell.obstacles);
    const problems::Problem boxes = one_pitch({box("low", {0.1, 0.2, 0.1}, {0.3, 0, 0.05}), box("high", size, centre)});
    for (double theta : {0.0, 0.4, 0.9, 1.3, 1.7, 2.2}) {
      const double d = Clearances::of(meshed, meshed.make_chain(arm))->closest(at(theta)).distance;
      EXPECT_NEAR(d, Clearances::of(boxes, boxes.make_chain(arm))->closest(at(theta)).distance, 1e-7)
          << theta;  // GJK's tolerance
    }
  }
}

TEST(Clearances, AOneJointArmsDistancesAreWorkedOutByHand) {
  const model::Design arm = testing::make_design("P", {0.4});
  // A block right of the base, x in [0.05, 0.5], z in [-0.1, 0.1]: the
  // proximal link (x = 0, z up to 0.2) is 0.05 - 0.015 from its side; the
  // distal link pointing along x at z = 0.2 is 0.1 - 0.015 above its top.
  for (const Obstacle& block :
       {box("block", {0.45, 0.4, 0.2}, {0.275, 0, 0}), box_mesh("block", {0.45, 0.4, 0.2}, {0.275, 0, 0})}) {
    const problems::Problem p = one_pitch({block});
    const auto c = Clearances::of(p, p.make_chain(arm));
    ASSERT_TRUE(c.has_value());
    ASSERT_EQ(c->size(), 2);
    const Eigen::VectorXd g = c->gaps(at(std::numbers::pi / 2));
    EXPECT_NEAR(g[0] * kClearanceUnit, 0.035, 1e-9) << model::shape_name(block.shape);
    EXPECT_NEAR(g[1] * kClearanceUnit, kClearanceMargin, 1e-12) << "0.085 is beyond the margin";
    const ClosestPair closest = c->closest(at(std::numbers::pi / 2));
    EXPECT_NEAR(closest.distance, 0.035, 1e-9);
    EXPECT_EQ(closest.link, "m1_proximal");
    EXPECT_EQ(closest.other, "block");
  }
  // A ball of radius 0.05 at (0.1, 0, 0.3) with clearance 0.01: upright, the
  // distal link passes 0.1 from its centre, the proximal link's top is
  // sqrt(0.02) from it.
  {
    const problems::Problem p = one_pitch({sphere("ball", 0.05, {0.1, 0, 0.3})}, 0.01);
    const auto c = Clearances::of(p, p.make_chain(arm));
    const Eigen::VectorXd g = c->gaps(at(0));
    EXPECT_NEAR(g[1] * kClearanceUnit, 0.1 - 0.05 - 0.015 - 0.01, 1e-9);
    EXPECT_NEAR(g[0] * kClearanceUnit, kClearanceMargin, 1e-12);
    EXPECT_NEAR(c->closest(at(0)).distance, 0.035, 1e-9);
    EXPECT_EQ(c->closest(at(0)).link, "m1_distal");
    // Turned towards it by theta, the distal link's tip nears the ball.
    const double theta = 0.4;
    const Eigen::Vector3d tip(0.2 * std::sin(theta), 0, 0.2 + 0.2 * std::cos(theta)), centre(0.1, 0, 0.3);
    const Eigen::Vector3d axis(std::sin(theta), 0, std::cos(theta));
    const double s = std::clamp((centre - Eigen::Vector3d(0, 0, 0.2)).dot(axis), 0.0, 0.2);
    const double d = (centre - Eigen::Vector3d(0, 0, 0.2) - s * axis).norm() - 0.065;
    EXPECT_NEAR(c->gaps(at(theta))[1] * kClearanceUnit, d - 0.01, 1e-9);
    EXPECT_LT(d, 0.0) << "the case overlaps: the gap is negative";
    EXPECT_NEAR(c->violation(at(theta)), (0.01 - d) / kClearanceUnit, 1e-7);
  }
  // The half-space x <= -0.05: turned back by 0.3, the distal tip is at
  // x = -0.2 sin 0.3, inside it by its radius and more.
  {
    const problems::Problem p = one_pitch({plane("wall", {1, 0, 0}, -0.05)});
    const auto c = Clearances::of(p, p.make_chain(arm));
    EXPECT_NEAR(c->gaps(at(-0.3))[1] * kClearanceUnit, -0.2 * std::sin(0.3) + 0.05 - 0.015, 1e-12);
    EXPECT_NEAR(c->gaps(at(-0.3))[0] * kClearanceUnit, 0.05 - 0.015, 1e-12);
  }
}

TEST(Clearances, TheToolsLastLengthMayTouchAndSelfCollisionSkipsNeighbours) {
  const model::Design arm = testing::make_design("P", {0.4});
  // The distal link lies along x through a block at z = 0.2.
  problems::Problem p = one_pitch({box("shelf", {0.1, 0.1, 0.1}, {0.2, 0, 0.2})});
  EXPECT_LT(Clearances::of(p, p.make_chain(arm))->gaps(at(std::numbers::pi / 2))[1], 0);
  p.workcell.tool_contact = 0.25;  // the distal link and 0.05 of the proximal: exempt
  auto c = Clearances::of(p, p.make_chain(arm));
  EXPECT_NEAR(c->gaps(at(std::numbers::pi / 2))[1] * kClearanceUnit, kClearanceMargin, 1e-12);
  p.workcell.tool_contact = 0.05;  // the block's near face is 0.15 from the joint: still hit
  c = Clearances::of(p, p.make_chain(arm));
  EXPECT_LT(c->gaps(at(std::numbers::pi / 2))[1], 0);
  // Cut at 0.15 - 0.015 from the joint, the capsule's end cap just touches the face.
  p.workcell.tool_contact = 0.2 - 0.135;
  c = Clearances::of(p, p.make_chain(arm));
  EXPECT_NEAR(c->gaps(at(std::numbers::pi / 2))[1], 0, 1e-7);

  // Three P modules: six links p1 d1 p2 d2 p3 d3, joints between d_i and
  // p_i; pairs with two joints or more between them are checked: (p1, d2),
  // (p1, p3), (p1, d3), (d1, d3), (p2, d3).
  problems::Problem three;
  three.num_modules = 3;
  three.workcell.self_collision = true;
  const auto s = Clearances::of(three, three.make_chain(testing::make_design("P P P", {0.2, 0.2, 0.2})));
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->size(), 5);
  // Folded back at the second joint by 3 rad the third module lies along the
  // first: the closest pair is two links that are not neighbours.
  Eigen::VectorXd q(3);
  q << 0, 3.0, 0;
  const ClosestPair closest = s->closest(q);
  EXPECT_LT(closest.distance, 0);
  EXPECT_GT(s->violation(q), 0);
  const std::vector<std::string> links{"m1_proximal", "m1_distal",   "m2_proximal",
                                       "m2_distal",   "m3_proximal", "m3_distal"};
  const auto index = [&](const std::string& name) {
    return std::find(links.begin(), links.end(), name) - links.begin();
  };
  EXPECT_GE(index(closest.other) - index(closest.link), 2) << closest.link << " / " << closest.other;
  EXPECT_LT(index(closest.other), 6);
  three.workcell.self_collision = false;
  EXPECT_FALSE(Clearances::of(three, three.make_chain(testing::make_design("P P P", {0.2, 0.2, 0.2}))));
}

// Every row's derivatives in q and in the reduced lengths (a run of two
// modules sharing one length) against central differences, at random poses
// of a P O S arm among every kind of obstacle, with self-collision on.
TEST(Clearances, DerivativesInQAndInReducedLengthsAreFiniteDifferences) {
  problems::Problem p;
  p.num_modules = 4;
  p.workcell.obstacles = {box("table", {0.6, 0.6, 0.05}, {0.2, 0.1, -0.05}), sphere("ball", 0.06, {0.1, -0.15, 0.25}),
                          plane("wall", {0, -1, 0}, -0.2), box_mesh("crate", {0.1, 0.2, 0.15}, {-0.15, 0.05, 0.2})};
  Obstacle post;
  post.name = "post";
  post.shape = Obstacle::Shape::kCylinder;
  post.radius = 0.03;
  post.length = 0.5;
  post.X_WO.translation() = Eigen::Vector3d(0.15, 0.15, 0.2);
  post.X_WO.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Obstacle rail = post;
  rail.name = "rail";
  rail.shape = Obstacle::Shape::kCapsule;
  rail.X_WO.translation() = Eigen::Vector3d(-0.1, -0.1, 0.35);
  rail.X_WO.linear() = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.workcell.obstacles.push_back(post);
  p.workcell.obstacles.push_back(rail);
  p.workcell.clearance = 0.005;
  p.workcell.self_collision = true;
  const model::Design d = testing::make_design("P P O S", {0.225, 0.225, 0.15, 0.2});
  const ClearanceModel m{&p, d.types, {2, 1, 1}, obstacle_geometry(p.workcell), std::nullopt};
  const std::vector<double> L{0.45, 0.15, 0.2};  // inside the bounds [0.1, 0.5]: differenced both ways
  const auto c = m.at(L);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->size(), m.size());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q(5);
    for (int j = 0; j < 4; ++j) q[j] = u(rng);
    q[4] = 0.1 + 0.06 * u(rng);
    Eigen::VectorXd g;
    Eigen::MatrixXd Dq, DL;
    c->evaluate(q, g, &Dq, &DL);
    // FCL's GJK meets the crate (a mesh) to ~2e-9 m: a step of 2e-5 keeps that noise
    // under 1e-4 of a gap unit per unit of q.
    const double h = 2e-5;
    Eigen::MatrixXd Nq(g.size(), q.size()), NL(g.size(), 3);
    for (int j = 0; j < q.size(); ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      Nq.col(j) = (c->gaps(qp) - c->gaps(qm)) / (2 * h);
    }
    for (int r = 0; r < 3; ++r) {
      std::vector<double> Lp = L, Lm = L;
      Lp[r] += h;
      Lm[r] -= h;
      NL.col(r) = (m.at(Lp)->gaps(q) - m.at(Lm)->gaps(q)) / (2 * h);
    }
    for (int k = 0; k < g.size(); ++k) {
      // A row at the margin's cap or crossing it within the step is not smooth there.
      if (g[k] > kClearanceMargin / kClearanceUnit - 1e-3) continue;
      ++checked;
      EXPECT_LT((Dq.row(k) - Nq.row(k)).norm(), 1e-4 * std::max(1.0, Nq.row(k).norm())) << trial << " row " << k;
      EXPECT_LT((DL.row(k) - NL.row(k)).norm(), 1e-4 * std::max(1.0, NL.row(k).norm())) << trial << " row " << k;
    }
  }
  EXPECT_GT(checked, 40) << "the poses should bring pairs within the margin";
}

}  // namespace
}  // namespace rdopt::solver

namespace rdopt::solver {
namespace {

// The blocked reach's least miss (fixtures/problems.hpp): clear of the block
// the link passes its near edge (0.2, +-0.05) at its radius 0.015, with
// delta = pi/2 - theta, 0.2 sin delta - 0.05 cos delta = 0.015, and the tip
// misses by the chord 0.8 sin(delta / 2).
double blocked_miss() {
  const double phi = std::atan2(0.05, 0.2), delta = phi + std::asin(0.015 / std::hypot(0.2, 0.05));
  return 0.8 * std::sin(delta / 2);
}

TEST(Clearances, TheIkStopsAtTheBlocksEdgeAndMissesByTheWorkedOutChord) {
  const problems::Problem p = testing::blocked_reach_problem();
  const model::Design d{p.types, {0.4}};
  problems::Problem open = p;
  open.workcell = {};
  const TaskSolution free = solve_task(open, d, {});
  EXPECT_LT(free.errors[0], 1e-9) << "without the block the target is reached";
  const TaskSolution held = solve_task(p, d, {});
  EXPECT_NEAR(held.errors[0], blocked_miss(), 1e-6);
  const auto c = Clearances::of(p, p.make_chain(d));
  EXPECT_LE(c->violation(held.q[0]), kConstraintTolerance);
  EXPECT_NEAR(c->closest(held.q[0]).distance, 0, 1e-7) << "it touches the edge";
  const DesignResult r = recompute(p, d, held.q);
  EXPECT_NEAR(r.e_task, blocked_miss(), 1e-6);
  ASSERT_TRUE(r.clearance().has_value());
  EXPECT_EQ(r.targets[0].closest->other, "block");
  // The unconstrained pose passes through the block: no pose of the design.
  EXPECT_EQ(recompute(p, d, free.q).e_task, std::numeric_limits<double>::infinity());
}

TEST(Clearances, TheJointNlpStopsAtTheBlocksEdgeToo) {
  const problems::Problem p = testing::blocked_reach_problem();
  const model::Chain chain = p.make_chain({p.types, {0.4}});
  const PoseConstraintModel limits = PoseConstraintModel::of(p, p.types, {1});
  ASSERT_EQ(limits.size(), 1);
  const std::vector<model::Target> targets = p.target_poses();
  JointProblem jp{&chain, targets, {{0.4, 0.4}}};
  jp.limits = &limits;
  JointNlpOptions o;
  o.max_iterations = 300;
  const JointSolution s = solve_joint_nlp(jp, {0.4}, {Eigen::VectorXd::Constant(1, 0.3)}, o);
  const double error =
      (model::end_effector_pose(chain.with_lengths(s.lengths), s.q[0]).translation() - targets[0].X_WT.translation())
          .norm();
  EXPECT_NEAR(error, blocked_miss(), 1e-6);
  EXPECT_LE(limits.at(s.lengths)->violation(s.q[0]), 1e-6);
}

}  // namespace
}  // namespace rdopt::solver
