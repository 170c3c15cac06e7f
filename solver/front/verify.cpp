#include "rdopt/solver/front/verify.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <cmath>
#include <memory>
#include <cstdio>
#include <map>
#include <optional>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/solver/pareto/pareto.hpp"

namespace rdopt::solver {

namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

// Checks each target's joint values (count, limits) and recomputes its error
// by FK; returns the sum of errors, or nothing when a target's q is unusable.
std::optional<double> verify_targets(const model::Chain& chain, const DesignResult& d, const problems::Problem& problem,
                                     double tolerance, const std::string& where, VerifyReport& rep) {
  auto fail = [&](const std::string& s) { rep.problems.push_back(s); };
  model::KinematicsData kd(chain);
  double e_task = 0;
  bool usable = true;
  for (std::size_t t = 0; t < d.targets.size(); ++t) {
    const Eigen::VectorXd& q = d.targets[t].q;
    const std::string tw = where + " target " + std::to_string(t + 1);
    if (q.size() != chain.num_joints()) {
      fail(tw + ": " + std::to_string(q.size()) + " joint values, the design has " +
           std::to_string(chain.num_joints()) + " joints");
      usable = false;
      continue;
    }
    if (!chain.within_limits(q, tolerance)) {
      for (int j = 0; j < q.size(); ++j) {
        if (!(q[j] >= chain.q_lower()[j] - tolerance && q[j] <= chain.q_upper()[j] + tolerance)) {
          fail(tw + ": q[" + std::to_string(j) + "] = " + num(q[j]) + " is outside [" + num(chain.q_lower()[j]) + ", " +
               num(chain.q_upper()[j]) + "]");
        }
      }
    }
    model::compute_pose_error(chain, q, problem.targets[t], kd);
    const double err = kd.e.norm();
    const double diff = std::abs(err - d.targets[t].error);
    rep.max_error_difference = std::max(rep.max_error_difference, diff);
    if (!(diff <= tolerance)) {
      fail(tw + ": error " + num(d.targets[t].error) + " reported, " + num(err) + " by FK");
    }
    e_task += problem.targets[t].counted(err);
  }
  if (!usable) return std::nullopt;
  return e_task;
}

// The torque that holds q still, by virtual work rather than the solver's
// moment sums (model::static_torques): the gradient of the potential energy
// V(q) = -sum_b m_b g . c_b(q) over the exported bodies, by central
// differences (step 1e-6: ~1e-9 relative).
Eigen::VectorXd energy_torques(const model::RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const auto energy = [&](const Eigen::VectorXd& at) {
    const std::vector<Eigen::Isometry3d> X = robot.body_poses(at);
    double V = 0;
    for (std::size_t b = 0; b < robot.bodies.size(); ++b)
      V -= robot.bodies[b].mass * g.dot(X[b] * robot.bodies[b].com());
    return V;
  };
  Eigen::VectorXd tau(q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    Eigen::VectorXd qp = q, qm = q;
    const double h = 1e-6 * std::max(1.0, std::abs(q[j]));
    qp[j] += h;
    qm[j] -= h;
    tau[j] = (energy(qp) - energy(qm)) / (2 * h);
  }
  return tau;
}

// Every limited joint holds its torque (energy_torques) within its effort
// at every target, to 1e-6 relative (docs/spec.md, "Loads").
void verify_loads(const model::Chain& chain, const DesignResult& d, const problems::Problem& problem,
                  const std::string& where, VerifyReport& rep) {
  const model::RobotModel robot = model::robot_model(chain, problem.robot_options());
  for (std::size_t t = 0; t < d.targets.size(); ++t) {
    if (d.targets[t].q.size() != chain.num_joints()) continue;  // verify_targets names it
    const Eigen::VectorXd tau = energy_torques(robot, d.targets[t].q, problem.gravity);
    for (const model::RobotBody& b : robot.bodies) {
      if (b.q_index < 0) continue;
      const int m = chain.joint_module(b.q_index);
      const model::ModuleSpec& spec = chain.module(m);
      const auto& effort = spec.steps[spec.joint_steps()[b.q_index - chain.first_joint(m)]].effort;
      if (!effort) continue;
      const double load = std::abs(tau[b.q_index]) / *effort;
      rep.max_load = std::max(rep.max_load, load);
      if (!(load <= 1.0 + 1e-6)) {
        rep.problems.push_back(where + " target " + std::to_string(t + 1) + ": " + b.joint_name + " holds " +
                               num(tau[b.q_index]) + " beyond its effort " + num(*effort));
      }
    }
  }
}

// The clearance a check allows below the problem's, m.
constexpr double kClearanceSlack = 1e-7;

using Solid = std::shared_ptr<fcl::CollisionGeometryd>;

Solid obstacle_solid(const model::Obstacle& o) {
  using Shape = model::Obstacle::Shape;
  switch (o.shape) {
    case Shape::kBox:
      return std::make_shared<fcl::Boxd>(o.size);
    case Shape::kCylinder:
      return std::make_shared<fcl::Cylinderd>(o.radius, o.length);
    case Shape::kSphere:
      return std::make_shared<fcl::Sphered>(o.radius);
    case Shape::kCapsule:
      return std::make_shared<fcl::Capsuled>(o.radius, o.length);
    case Shape::kPlane:
      return std::make_shared<fcl::Halfspaced>(o.normal, o.offset);
    case Shape::kMesh: {
      auto mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> triangles;
      for (const auto& t : o.triangles) triangles.emplace_back(t[0], t[1], t[2]);
      mesh->beginModel();
      mesh->addSubModel(o.vertices, triangles);
      mesh->endModel();
      return mesh;
    }
  }
  return nullptr;
}

// A link of the mass model as the check sees it: its body, its segment in
// the body's frame, and how much of it (from its start) obstacles must clear.
struct CheckedLink {
  int body;
  Eigen::Vector3d end;  // from the body's origin; zero for a joint housing
  double radius;
  double obstacle_part;  // 1: all of it; 0: none (within tool_contact of E)
};

// A capsule (a sphere for no length) of `radius` over the body's segment
// from 0 to `end`, at the body's pose.
std::pair<Solid, fcl::Transform3d> capsule_at(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& end,
                                              double radius) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = X_WB * (0.5 * end);
  if (end.norm() < 1e-12) return {std::make_shared<fcl::Sphered>(radius), X};
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), X_WB.linear() * end).toRotationMatrix();
  return {std::make_shared<fcl::Capsuled>(radius, end.norm()), X};
}

bool touch(const Solid& a, const fcl::Transform3d& Xa, const Solid& b, const fcl::Transform3d& Xb) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.get(), Xa, b.get(), Xb, request, result);
  return result.isCollision();
}

// Every target's pose against the workcell by FCL's collision test, apart
// from the solver's distances (docs/spec.md, "Obstacles"): each link grown
// by the clearance (less kClearanceSlack) touches no obstacle, but over the
// last tool_contact metres before E; with self_collision, two links that
// are not neighbours (at most one joint between them, or joined through a
// joint housing), each grown by half the clearance, do not touch.
void verify_clearances(const model::Chain& chain, const DesignResult& d, const problems::Problem& problem,
                       const std::string& where, VerifyReport& rep) {
  const model::Workcell& cell = problem.workcell;
  const model::RobotModel robot = model::robot_model(chain, problem.robot_options());
  std::vector<CheckedLink> links;
  for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
    const model::RobotBody& body = robot.bodies[b];
    if (body.shape == model::RobotBody::Shape::kNone) continue;
    const Eigen::Vector3d end =
        body.shape == model::RobotBody::Shape::kCylinder ? body.segment : Eigen::Vector3d::Zero();
    links.push_back({static_cast<int>(b), end, body.radius, 1.0});
  }
  double exempt = cell.tool_contact;
  for (auto it = links.rbegin(); it != links.rend() && exempt > 0; ++it) {
    const double length = it->end.norm();
    it->obstacle_part = length <= exempt ? 0.0 : (length - exempt) / length;
    exempt -= length;
  }
  std::vector<std::pair<Solid, fcl::Transform3d>> obstacles;
  for (const model::Obstacle& o : cell.obstacles) {
    fcl::Transform3d X = fcl::Transform3d::Identity();
    if (o.shape != model::Obstacle::Shape::kPlane) X.matrix() = o.X_WO.matrix();
    obstacles.emplace_back(obstacle_solid(o), X);
  }
  const double grow = std::max(0.0, cell.clearance - kClearanceSlack);
  for (std::size_t t = 0; t < d.targets.size(); ++t) {
    const std::vector<Eigen::Isometry3d> X = robot.body_poses(d.targets[t].q);
    const std::string tw = where + " target " + std::to_string(t + 1) + ": ";
    for (const CheckedLink& l : links) {
      if (l.obstacle_part <= 0) continue;
      const auto [link, X_link] = capsule_at(X[l.body], l.obstacle_part * l.end, l.radius + grow);
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        if (touch(link, X_link, obstacles[o].first, obstacles[o].second)) {
          rep.problems.push_back(tw + robot.bodies[l.body].name + " comes within the clearance " + num(cell.clearance) +
                                 " of obstacle \"" + cell.obstacles[o].name + "\"");
        }
      }
    }
    if (!cell.self_collision) continue;
    for (std::size_t i = 0; i < links.size(); ++i) {
      for (std::size_t j = i + 1; j < links.size(); ++j) {
        if (j == i + 2 && robot.bodies[links[i + 1].body].shape == model::RobotBody::Shape::kSphere) continue;
        int joints = 0;
        for (int b = links[j].body; b > links[i].body; b = robot.bodies[b].parent)
          joints += robot.bodies[b].joint != model::RobotBody::Joint::kFixed;
        if (joints <= 1) continue;
        const auto [a, Xa] = capsule_at(X[links[i].body], links[i].end, links[i].radius + 0.5 * grow);
        const auto [b, Xb] = capsule_at(X[links[j].body], links[j].end, links[j].radius + 0.5 * grow);
        if (touch(a, Xa, b, Xb)) {
          rep.problems.push_back(tw + robot.bodies[links[i].body].name + " comes within the clearance of " +
                                 robot.bodies[links[j].body].name);
        }
      }
    }
  }
}

}  // namespace

VerifyReport verify(const RunResult& run, const problems::Problem& problem, double tolerance) {
  VerifyReport rep;
  rep.designs = run.designs.size();
  auto fail = [&](const std::string& s) { rep.problems.push_back(s); };
  if (run.reference_point != problem.reference_point) {
    fail("reference_point (" + num(run.reference_point[0]) + ", " + num(run.reference_point[1]) +
         ") differs from the problem's (" + num(problem.reference_point[0]) + ", " + num(problem.reference_point[1]) +
         ")");
  }
  std::vector<Point2> front;
  std::map<std::pair<std::string, std::vector<double>>, std::size_t> first_of;  // a design listed twice
  for (std::size_t i = 0; i < run.designs.size(); ++i) {
    const DesignResult& d = run.designs[i];
    const std::string where = "designs[" + std::to_string(i) + "] (" + problem.format(d.design.types) + ")";
    const auto [it, fresh] = first_of.emplace(std::pair(problem.format(d.design.types), d.design.lengths), i);
    if (!fresh) fail(where + ": the same design as designs[" + std::to_string(it->second) + "]");
    std::optional<model::Chain> chain;
    try {
      chain.emplace(problem.make_chain(d.design));
    } catch (const std::invalid_argument& e) {
      fail(where + ": " + e.what());
      continue;
    }
    if (d.targets.size() != problem.targets.size()) {
      fail(where + ": " + std::to_string(d.targets.size()) + " targets, the problem has " +
           std::to_string(problem.targets.size()));
      continue;
    }
    const std::optional<double> e_task = verify_targets(*chain, d, problem, tolerance, where, rep);
    if (problem.has_torque_limits()) verify_loads(*chain, d, problem, where, rep);
    if (!problem.workcell.empty() && e_task) verify_clearances(*chain, d, problem, where, rep);
    if (e_task && !(std::abs(*e_task - d.e_task) <= tolerance)) {
      fail(where + ": e_task " + num(d.e_task) + " reported, sum of errors by FK " + num(*e_task));
    }
    const double e_design = model::e_design(*problem.catalog, d.design);
    if (!(std::abs(e_design - d.e_design) <= tolerance)) {
      fail(where + ": e_design " + num(d.e_design) + " reported, " + num(e_design) + " from the design");
    }
    if (d.pareto) front.push_back({d.e_task, d.e_design});
  }
  rep.pareto_designs = front.size();
  for (std::size_t a = 0; a < front.size(); ++a) {
    for (std::size_t b = 0; b < front.size(); ++b) {
      if (a != b && dominates(front[a], front[b])) {
        fail("pareto design (" + num(front[a][0]) + ", " + num(front[a][1]) + ") dominates pareto design (" +
             num(front[b][0]) + ", " + num(front[b][1]) + ")");
      }
    }
  }
  const double hv = hypervolume(front, problem.reference_point);
  if (!(std::abs(hv - run.hypervolume) <= tolerance)) {
    fail("hypervolume " + num(run.hypervolume) + " reported, " + num(hv) + " from the pareto designs");
  }
  return rep;
}

}  // namespace rdopt::solver
