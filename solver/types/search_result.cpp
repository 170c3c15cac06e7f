#include "rdopt/solver/types/search_result.hpp"

#include <algorithm>

namespace rdopt::solver {

Point2 task_tolerance(const problems::Problem& problem, double ik_tolerance) {
  return {ik_tolerance * static_cast<double>(problem.targets.size()), 0.0};
}

RunResult run_result_of(const problems::Problem& problem, const std::string& method, std::uint64_t seed) {
  RunResult r;
  r.catalog = problem.catalog;
  r.problem = problem.name;
  r.problem_file = problem.source;
  r.problem_hash = problem.content_hash;
  r.method = method;
  r.seed = seed;
  r.reference_point = problem.reference_point;
  return r;
}

RunResult SearchResult::to_run_result(const problems::Problem& problem, const std::string& method,
                                      std::uint64_t seed) const {
  RunResult r = run_result_of(problem, method, seed);
  r.wall_time_s = wall_time_s;
  r.evaluations = evaluations;
  r.reference_point = problem.reference_point;
  r.hypervolume = archive.hypervolume(problem.reference_point);
  for (const auto& e : archive.entries()) r.designs.push_back(e.value);
  std::sort(r.designs.begin(), r.designs.end(), [](const DesignResult& a, const DesignResult& b) {
    return a.e_task < b.e_task || (a.e_task == b.e_task && a.e_design < b.e_design);
  });
  for (auto& d : r.designs) d.pareto = true;
  return r;
}

}  // namespace rdopt::solver
