// A design evaluated at given joint vectors: its errors, E_task and E_design
// by FK - the one evaluation every search, the verifier and every reader of a
// result file use.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rdopt/model/design.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

/// Rebuilds a DesignResult's errors, e_task and e_design by FK from its
/// design and joint vectors (the verifier's route, and every search's).
DesignResult recompute(const problems::Problem& problem, const model::Design& design,
                       const std::vector<Eigen::VectorXd>& q);

}  // namespace rdopt::solver
