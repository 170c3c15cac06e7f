// Independent check of a result file against its problem: every error is
// recomputed by FK from the reported joint vectors.
#pragma once

#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

struct VerifyReport {
  std::vector<std::string> problems;  ///< one line per disagreement; empty = verified
  std::size_t designs = 0;
  std::size_t pareto_designs = 0;
  double max_error_difference = 0;  ///< largest |reported - recomputed| of any error
  double max_load = 0;              ///< largest |torque| / effort of a limited joint (torque limits only)
  bool ok() const { return problems.empty(); }
};

/// Checks, to `tolerance`: module count and length bounds, one joint vector
/// per target within the joint limits (S: [0, L]), every error, e_task = the
/// sum of the errors, e_design, the reference point, that no design is listed
/// twice, that the designs marked pareto do not dominate one another, and the
/// hypervolume of those designs; with torque limits, that every limited
/// joint holds its torque within its effort at every target (to 1e-6
/// relative; the torque by virtual work, apart from the solver's); with a
/// workcell, that every link keeps the clearance from every obstacle (and
/// from its non-neighbours with self_collision) at every target, by FCL's
/// collision test of the links grown by it, apart from the solver's
/// distances.
VerifyReport verify(const RunResult& run, const problems::Problem& problem, double tolerance = 1e-9);

}  // namespace rdopt::solver
