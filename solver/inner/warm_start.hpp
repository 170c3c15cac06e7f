// Solutions of a structure and the warm starts made of them: a relative
// structure's solution mapped onto the structure solved.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <type_traits>
#include <vector>

#include "rdopt/model/chain.hpp"

namespace rdopt::solver {

/// A point of a structure's front as the solvers find it: the N lengths (in
/// the canonical module order) and one joint vector per target; as a warm
/// start, a relative structure's point mapped onto this structure.
struct Solution {
  std::vector<double> lengths;
  std::vector<Eigen::VectorXd> q;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, Solution>
void fields(V& v, T& s) { v(s.lengths, s.q); }

/// Maps a solution of another structure onto `to` (same module count): lengths
/// per module clamped into the new bounds, joint values carried over where the
/// module types allow (joints of one kind about the same axis: R, P into O and
/// back; angles between single revolute joints; extensions between S), zero
/// elsewhere.
Solution map_solution(const model::Catalog& catalog, const model::Structure& from, const std::vector<double>& lengths,
                      const std::vector<Eigen::VectorXd>& q, const model::Structure& to);

}  // namespace rdopt::solver
