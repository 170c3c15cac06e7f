// A design evaluated at given joint vectors: its errors, E_task and E_design
// by FK - the one evaluation every search, the verifier and every reader of a
// result file use.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rdopt/model/design.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

/// Rebuilds a DesignResult's errors, e_task and e_design by FK from its
/// design and joint vectors (the verifier's route, and every search's).
/// E_task is +infinity if a joint vector breaks the design's torque limits
/// (beyond kLoadTolerance) or its clearances (beyond kConstraintTolerance
/// gap units): no archive keeps it. With loads (has_loads) it also gives
/// every joint's load (joint_loads); with a workcell, every target's closest
/// pair.
DesignResult recompute(const problems::Problem& problem, const model::Design& design,
                       const std::vector<Eigen::VectorXd>& q);

/// Every joint's load (JointLoad) at the joint vectors q (one per target),
/// on the problem's mass model (its payload, its gravity).
std::vector<JointLoad> joint_loads(const problems::Problem& problem, const model::Design& design,
                                   const std::vector<Eigen::VectorXd>& q);

/// A design's largest load over its limited joints (JointLoad::load; at
/// most 1 within its limits): from its loads, computed at its joint vectors
/// when it carries none; nullopt when no joint of it is limited.
std::optional<double> max_load(const problems::Problem& problem, const DesignResult& design);

/// Each target's closest pair at the joint vectors q (docs/spec.md,
/// "Obstacles"); empty where the problem has no workcell.
std::vector<ClosestPair> closest_pairs(const problems::Problem& problem, const model::Design& design,
                                       const std::vector<Eigen::VectorXd>& q);

/// Whether the problem gives loads: a payload, or an effort on a joint of a
/// type its searches use.
bool has_loads(const problems::Problem& problem);

}  // namespace rdopt::solver
