// Evaluates a design on a problem file with the installed rdopt.
#include <cstdio>

#include "rdopt/model/version.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/ik.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const rdopt::problems::Problem p = rdopt::problems::load_problem(argv[1]);
  const auto d = rdopt::model::make_design(*p.catalog, "P F O F O F", {0.1, 0.05, 0.2, 0.1, 0.15, 0.045});
  const rdopt::solver::DesignResult r = rdopt::solver::evaluate_design(p, d);
  std::printf("rdopt %s E_task %.6f\n", rdopt::kVersion, r.e_task);
  return 0;
}
