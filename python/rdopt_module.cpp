// The Python module `rdopt`: rdopt's problems, evaluator, single design
// instance and searches for Python drivers (notebooks, Optuna, the peer in
// bench/optuna_peer.py). Results are numpy arrays.
//
//   import rdopt
//   p = rdopt.load_problem("problems/arm.yaml")
//   r = rdopt.evaluate(p, "P F O F O F", [0.1, 0.05, 0.2, 0.1, 0.15, 0.045])
//   r.e_task, r.e_design, r.targets[0].q
//   pts = rdopt.design(p, "F P S F F P")              # one structure's front (Ipopt)
//   front = rdopt.solve(p, method="hybrid", time=10)  # a Pareto front; front.points is (n, 2)
#include <pybind11/pybind11.h>

#include "rdopt/model/version.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(rdopt, m) {
  m.doc() =
      "rdopt: robot design optimisation. Load a problem (load_problem), evaluate a design (evaluate), solve one "
      "structure's lengths (design) or search for the Pareto front of task error against design cost (solve).";
  m.attr("__version__") = rdopt::kVersion;
  rdopt::python::bind_results(m);
  rdopt::python::bind_functions(m);
  rdopt::python::bind_solve(m);
}
