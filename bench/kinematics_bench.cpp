// Google Benchmark: forward kinematics, pose error and Jacobians of a 6-module
// chain; evaluating a design on a task (IK of every target, default policy).
#include <benchmark/benchmark.h>
#include <cstdio>

#include "rdopt/problems/catalog_file.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/ik.hpp"

using namespace rdopt;

namespace {

struct Fixture {
  const char* modules;
  std::vector<double> lengths;
};
const Fixture kDesigns[] = {
    {"P F O F O F", {0.1, 0.05, 0.2, 0.1, 0.15, 0.045}},  // ARM (A)
    {"Y P P Y P Y", {0.1, 0.3, 0.3, 0.1, 0.1, 0.05}},
    {"O S P F Y F", {0.2, 0.1, 0.1, 0.01, 0.03, 0.01}},  // ARM (B) family
};

model::Chain chain_of(int i) {
  return model::Chain(problems::paper_catalog(),
                      model::make_design(*problems::paper_catalog(), kDesigns[i].modules, kDesigns[i].lengths),
                      Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
}

Eigen::Isometry3d some_target() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.3, 0.2, -0.1;
  X.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return X;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const model::Chain chain = chain_of(state.range(0));
  model::KinematicsData kd(chain);
  solver::Rng rng(1);
  const Eigen::VectorXd q = rng.uniform(chain.q_lower(), chain.q_upper());
  for (auto _ : state) {
    model::forward_kinematics(chain, q, kd);
    benchmark::DoNotOptimize(kd.p_WE);
  }
  state.SetLabel(kDesigns[state.range(0)].modules);
}
BENCHMARK(BM_ForwardKinematics)->DenseRange(0, 2);

void BM_PoseErrorAndBothJacobians(benchmark::State& state) {
  const model::Chain chain = chain_of(state.range(0));
  model::KinematicsData kd(chain);
  solver::Rng rng(1);
  const Eigen::VectorXd q = rng.uniform(chain.q_lower(), chain.q_upper());
  const Eigen::Isometry3d X_WT = some_target();
  for (auto _ : state) {
    model::compute_pose_error_derivatives(chain, q, X_WT, kd);
    benchmark::DoNotOptimize(kd.de_dq.data());
    benchmark::DoNotOptimize(kd.de_dL.data());
  }
  state.SetLabel(kDesigns[state.range(0)].modules);
}
BENCHMARK(BM_PoseErrorAndBothJacobians)->DenseRange(0, 2);

// One design on one task: every target's IK with the default policy.
void BM_EvaluateDesignOnTask(benchmark::State& state) {
  static const problems::Problem arm = problems::load_problem(RDOPT_SOURCE_DIR "/problems/arm.yaml");
  const model::Chain chain = chain_of(state.range(0));
  const auto targets = arm.target_poses();
  solver::IkSolver ik(chain);
  const double e_task = solver::solve_task(ik, targets).e_task;
  for (auto _ : state) {
    const solver::TaskSolution s = solver::solve_task(ik, targets);
    benchmark::DoNotOptimize(s.e_task);
  }
  char label[96];
  std::snprintf(label, sizeof label, "%s on arm, E_task %.4f", kDesigns[state.range(0)].modules, e_task);
  state.SetLabel(label);
}
BENCHMARK(BM_EvaluateDesignOnTask)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
