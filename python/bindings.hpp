// The Python module's pieces (python/README of the API: README.md, "Python"):
// each bind_* adds one group of classes and functions to the module.
#pragma once

#include <pybind11/pybind11.h>

#include "rdopt/model/catalog.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::python {

namespace py = pybind11;

/// A design result with the catalog that names its modules.
struct PyDesign {
  solver::DesignResult result;
  model::CatalogPtr catalog;
};

std::vector<PyDesign> with_catalog(std::vector<solver::DesignResult> results, const model::CatalogPtr& catalog);

/// A search's front: a RunResult and how the search ended.
struct PyFront {
  solver::RunResult run;
  bool interrupted = false;    ///< Ctrl-C (SIGINT) stopped it
  bool stopped_early = false;  ///< the progress callback returned False
  std::string budget;          ///< the budget it ran under, as the report names it ("" if not known)
  /// The search's records (trials, history, structures) when solve() made
  /// it; empty for a front read back.
  solver::SearchResult search;
};

void bind_results(py::module_& m);    // Problem, TargetResult, DesignResult, Front
void bind_functions(py::module_& m);  // load_problem, evaluate, design, kinematics, hypervolume, FrontArchive
void bind_solve(py::module_& m);      // solve, Progress, Interrupted

}  // namespace rdopt::python
