#include "rdopt/solver/inner/ik_ceres.hpp"

#include <ceres/ceres.h>

#include <cmath>

#include "rdopt/model/kinematics.hpp"

namespace rdopt::solver {

namespace {

class PoseErrorCost final : public ceres::CostFunction {
 public:
  PoseErrorCost(const model::Chain& chain, const model::Target* X_WT) : chain_(chain), X_WT_(X_WT), kd_(chain) {
    set_num_residuals(6);
    mutable_parameter_block_sizes()->push_back(chain.num_joints());
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> q(parameters[0], chain_.num_joints());
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      model::compute_pose_error_derivatives(chain_, q, *X_WT_, kd_);
      Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>> J(jacobians[0], 6, chain_.num_joints());
      J = kd_.de_dq;
    } else {
      model::compute_pose_error(chain_, q, *X_WT_, kd_);
    }
    Eigen::Map<model::Vector6d> r(residuals);
    r = kd_.e;
    return true;
  }

 private:
  const model::Chain& chain_;
  const model::Target* X_WT_;
  mutable model::KinematicsData kd_;  // Ceres evaluates one problem on one thread here
};

class StopAtTolerance final : public ceres::IterationCallback {
 public:
  explicit StopAtTolerance(double cost) : cost_(cost) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    return s.cost < cost_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }
  double cost_;
};

}  // namespace

struct CeresLocalIk::Impl {
  explicit Impl(const model::Chain& chain) : chain(chain), q(chain.num_joints()), cost(chain, &X_WT), stop(0.0) {
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem = std::make_unique<ceres::Problem>(po);
    q.setZero();
    problem->AddResidualBlock(&cost, nullptr, q.data());
    for (int j = 0; j < chain.num_joints(); ++j) {
      problem->SetParameterLowerBound(q.data(), j, chain.q_lower()[j]);
      problem->SetParameterUpperBound(q.data(), j, chain.q_upper()[j]);
    }
    options.linear_solver_type = ceres::DENSE_QR;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    options.num_threads = 1;
    options.function_tolerance = 1e-12;
    options.gradient_tolerance = 1e-14;
    options.parameter_tolerance = 1e-12;
    options.update_state_every_iteration = false;
    options.callbacks.push_back(&stop);
  }
  const model::Chain& chain;
  model::Target X_WT;
  Eigen::VectorXd q;
  PoseErrorCost cost;
  StopAtTolerance stop;
  std::unique_ptr<ceres::Problem> problem;
  ceres::Solver::Options options;
};

CeresLocalIk::CeresLocalIk(const model::Chain& chain) : impl_(std::make_unique<Impl>(chain)) {}
CeresLocalIk::~CeresLocalIk() = default;

IkLocalResult CeresLocalIk::solve(const model::Target& X_WT, const Eigen::VectorXd& q0, double tolerance,
                                  int max_iterations) {
  Impl& im = *impl_;
  im.X_WT = X_WT;
  im.q = q0;
  im.stop.cost_ = 0.5 * tolerance * tolerance;
  im.options.max_num_iterations = max_iterations;
  ceres::Solver::Summary summary;
  ceres::Solve(im.options, im.problem.get(), &summary);
  IkLocalResult r;
  r.q = im.chain.clamp(im.q);
  model::KinematicsData kd(im.chain);
  model::compute_pose_error(im.chain, r.q, X_WT, kd);
  r.error = kd.e.norm();
  r.iterations = static_cast<int>(summary.iterations.size());
  r.status = r.error < tolerance                                 ? IkStatus::kConverged
             : summary.termination_type == ceres::NO_CONVERGENCE ? IkStatus::kMaxIterations
                                                                 : IkStatus::kLocalMinimum;
  return r;
}

}  // namespace rdopt::solver
