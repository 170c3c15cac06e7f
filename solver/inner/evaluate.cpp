#include "rdopt/solver/inner/evaluate.hpp"

#include <stdexcept>
#include <string>

#include "rdopt/model/kinematics.hpp"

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
    r.targets.push_back({q[i], n.total, n.position, n.angle});
    r.e_task += problem.targets[i].counted(n.total);
  }
  return r;
}

}  // namespace rdopt::solver
