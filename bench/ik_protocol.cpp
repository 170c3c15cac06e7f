// IK success rate and time on random reachable targets, as TRAC-IK's README
// measures it: targets = FK of q uniform over the full joint ranges, a fixed
// tolerance on ||e||, a fixed wall-clock budget per target, and averages that
// include the failures.
//
//   ik_protocol [--targets 10000] [--budget-ms 5] [--backend lm|ceres] [--seed 1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "rdopt/problems/catalog_file.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/ik.hpp"

using namespace rdopt;

struct BenchDesign {
  const char* modules;
  std::vector<double> lengths;
  model::ChainAxis axis;
  const char* note;
};

int main(int argc, char** argv) {
  int targets = 10000;
  double budget_ms = 5.0;
  std::uint64_t seed = 1;
  solver::IkBackend backend = solver::IkBackend::kLevenbergMarquardt;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--targets")
      targets = std::stoi(v);
    else if (a == "--budget-ms")
      budget_ms = std::stod(v);
    else if (a == "--seed")
      seed = std::stoull(v);
    else if (a == "--backend")
      backend = v == "ceres" ? solver::IkBackend::kCeres : solver::IkBackend::kLevenbergMarquardt;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const std::vector<BenchDesign> designs = {
      {"Y P P Y P Y", {0.1, 0.3, 0.3, 0.1, 0.1, 0.05}, model::ChainAxis::kPlusZ, "industrial 6R"},
      {"O F F O F O", {0.2, 0.1, 0.1, 0.2, 0.1, 0.12}, model::ChainAxis::kMinusZ, "three O, 6 DOF"},
      {"O Y P Y P F", {0.15, 0.1, 0.25, 0.1, 0.1, 0.05}, model::ChainAxis::kMinusZ, "humanoid arm"},
      {"Y P S Y P Y", {0.1, 0.2, 0.2, 0.1, 0.1, 0.05}, model::ChainAxis::kPlusZ, "with prismatic"},
  };
  std::printf("backend %s, %d targets per design, tolerance 1e-6, budget %.3g ms per target\n",
              backend == solver::IkBackend::kCeres ? "ceres" : "lm", targets, budget_ms);
  std::printf("%-13s %-16s %9s %10s %10s %10s %8s\n", "design", "note", "solved%", "mean_ms", "median_ms", "p99_ms",
              "starts");
  for (const BenchDesign& d : designs) {
    const model::Chain chain(problems::paper_catalog(),
                             model::make_design(*problems::paper_catalog(), d.modules, d.lengths),
                             Eigen::Isometry3d::Identity(), d.axis);
    solver::Rng rng(solver::mix_seed(seed, 99));
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < targets; ++i) {
      poses.push_back(model::end_effector_pose(chain, rng.uniform(chain.q_lower(), chain.q_upper())));
    }
    solver::IkOptions o;
    o.backend = backend;
    o.max_starts = 1 << 30;  // the time budget decides
    o.time_budget = std::chrono::nanoseconds(static_cast<long long>(budget_ms * 1e6));
    o.seed = seed;
    solver::IkSolver ik(chain, o);
    std::vector<double> ms;
    int solved = 0;
    long long starts = 0;
    for (int i = 0; i < targets; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const solver::IkResult r = ik.solve_pose(poses[i], {}, i);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      solved += r.converged;
      starts += r.starts;
    }
    double mean = 0;
    for (double x : ms) mean += x;
    mean /= ms.size();
    std::sort(ms.begin(), ms.end());
    std::printf("%-13s %-16s %9.2f %10.4f %10.4f %10.4f %8.2f\n", d.modules, d.note, 100.0 * solved / targets, mean,
                ms[ms.size() / 2], ms[ms.size() * 99 / 100], static_cast<double>(starts) / targets);
  }
  return 0;
}
