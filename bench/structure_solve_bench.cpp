// Google Benchmark: one structure's whole front on Target-ARM (the hybrid's
// structure solve: batched Ipopt sweep + per-pose refinement), for the paper's
// five ARM structures, with the search's settings and with a lean 8-10 point
// setting (one sweep batch, no reweighting).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/search/hybrid.hpp"
#include "rdopt/solver/inner/structure_front.hpp"

using namespace rdopt;

namespace {

const char* kArmStructures[] = {"P F O F O F", "O S P F Y F", "P F R O F F", "R F P F Y F", "F P S F F P"};

const problems::Problem& arm() {
  static const problems::Problem p = problems::load_problem(RDOPT_SOURCE_DIR "/problems/arm.yaml");
  return p;
}

void run(benchmark::State& state, const solver::StructureSolveOptions& o) {
  const solver::CanonicalStructure s =
      solver::StructureSpace(arm().catalog, arm().types).parse(kArmStructures[state.range(0)]);
  std::size_t points = 0;
  double hv = 0;
  for (auto _ : state) {
    const solver::StructureFront f = solver::solve_structure(arm(), s, o);
    points = f.points.size();
    std::vector<solver::Point2> pts;
    for (const auto& p : f.points) pts.push_back({p.e_task, p.e_design});
    hv = solver::hypervolume(pts, arm().reference_point);
  }
  char label[96];
  std::snprintf(label, sizeof label, "%s: %zu points, HV %.4f", kArmStructures[state.range(0)], points, hv);
  state.SetLabel(label);
}

void BM_StructureFront_SearchSettings(benchmark::State& state) { run(state, solver::HybridOptions{}.solve); }
BENCHMARK(BM_StructureFront_SearchSettings)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

void BM_StructureFront_Lean(benchmark::State& state) {
  solver::StructureSolveOptions o;
  o.sweep_points = 8;
  o.adaptive_points = 0;
  o.reweight_rounds = 0;
  run(state, o);
}
BENCHMARK(BM_StructureFront_Lean)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
