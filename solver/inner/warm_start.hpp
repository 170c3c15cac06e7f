// Warm starts of a structure solve: a solution of a relative structure (its
// lengths and one joint vector per target), mapped onto the structure solved.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/chain.hpp"

namespace rdopt::solver {

/// A solution to start from (a relative structure's point, mapped onto this
/// structure: canonical module order, N lengths, one joint vector per target).
struct WarmStart {
  std::vector<double> lengths;
  std::vector<Eigen::VectorXd> q;
};

/// Maps a solution of another structure onto `to` (same module count): lengths
/// per module clamped into the new bounds, joint values carried over where the
/// module types allow (R, P into O and back, angles between revolute types,
/// extensions between S), zero elsewhere.
WarmStart map_solution(const model::Structure& from, const std::vector<double>& lengths,
                       const std::vector<Eigen::VectorXd>& q, const model::Structure& to);

}  // namespace rdopt::solver
