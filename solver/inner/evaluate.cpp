#include "rdopt/solver/inner/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/model/statics.hpp"
#include "rdopt/solver/inner/pose_constraints.hpp"

namespace rdopt::solver {

DesignResult recompute(const problems::Problem& problem, const model::Design& design,
                       const std::vector<Eigen::VectorXd>& q) {
  const model::Chain chain = problem.make_chain(design);
  if (q.size() != problem.targets.size()) {
    throw std::invalid_argument("design \"" + problem.format(design.types) + "\" gives " + std::to_string(q.size()) +
                                " joint vectors for " + std::to_string(problem.targets.size()) + " targets");
  }
  DesignResult r;
  r.design = design;
  r.e_design = model::e_design(*problem.catalog, design);
  model::KinematicsData kd(chain);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i].size() != chain.num_joints()) {
      throw std::invalid_argument("target " + std::to_string(i + 1) + ": joint vector has " +
                                  std::to_string(q[i].size()) + " values, \"" + problem.format(design.types) +
                                  "\" has " + std::to_string(chain.num_joints()) + " joints");
    }
    model::compute_pose_error(chain, q[i], problem.targets[i], kd);
    const model::PoseErrorNorms n = model::norms(kd.e, problem.targets[i].angle_weight);
    r.targets.push_back({q[i], n.total, n.position, n.angle, std::nullopt});
    r.e_task += problem.targets[i].counted(n.total);
  }
  if (has_loads(problem)) r.loads = joint_loads(problem, design, q);
  // A joint vector its actuators cannot hold is no pose of the design.
  if (const std::optional<double> load = max_load(problem, r); load && *load > 1.0 + kLoadTolerance)
    r.e_task = std::numeric_limits<double>::infinity();
  // Nor is one that passes a link through an obstacle or another link.
  const std::vector<ClosestPair> closest = closest_pairs(problem, design, q);
  for (std::size_t t = 0; t < closest.size(); ++t) r.targets[t].closest = closest[t];
  if (r.clearance() && *r.clearance() < problem.workcell.clearance - kConstraintTolerance * kClearanceUnit)
    r.e_task = std::numeric_limits<double>::infinity();
  return r;
}

std::vector<JointLoad> joint_loads(const problems::Problem& problem, const model::Design& design,
                                   const std::vector<Eigen::VectorXd>& q) {
  const model::Chain chain = problem.make_chain(design);
  const model::RobotModel robot = model::robot_model(chain, problem.robot_options());
  std::vector<JointLoad> out(static_cast<std::size_t>(chain.num_joints()));
  for (std::size_t t = 0; t < q.size(); ++t) {
    const Eigen::VectorXd tau = model::static_torques(robot, q[t], problem.gravity);
    for (std::size_t j = 0; j < out.size(); ++j) {
      if (t == 0 || std::abs(tau[j]) > std::abs(out[j].torque)) out[j].torque = tau[j], out[j].target = t;
    }
  }
  for (int j = 0; j < chain.num_joints(); ++j) {
    const int m = chain.joint_module(j);
    const model::ModuleSpec& spec = chain.module(m);
    const model::Step& step = spec.steps[spec.joint_steps()[j - chain.first_joint(m)]];
    JointLoad& l = out[j];
    l.effort = step.effort;
    l.load = l.effort ? std::abs(l.torque) / *l.effort : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

std::optional<double> max_load(const problems::Problem& problem, const DesignResult& design) {
  std::vector<JointLoad> loads = design.loads;
  if (loads.empty() && problem.has_torque_limits()) {
    std::vector<Eigen::VectorXd> q;
    for (const TargetResult& t : design.targets) q.push_back(t.q);
    loads = joint_loads(problem, design.design, q);
  }
  std::optional<double> largest;
  for (const JointLoad& l : loads) {
    if (l.effort) largest = std::max(largest.value_or(0.0), l.load);
  }
  return largest;
}

std::vector<ClosestPair> closest_pairs(const problems::Problem& problem, const model::Design& design,
                                       const std::vector<Eigen::VectorXd>& q) {
  std::vector<ClosestPair> out;
  if (const std::optional<Clearances> c = Clearances::of(problem, problem.make_chain(design))) {
    for (const Eigen::VectorXd& qt : q) out.push_back(c->closest(qt));
  }
  return out;
}

bool has_loads(const problems::Problem& problem) { return problem.payload || problem.has_torque_limits(); }

}  // namespace rdopt::solver
