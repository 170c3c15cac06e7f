// The vocabulary of results: a design with the joint vector and errors at
// every target, and a front of them with its run's header (docs/spec.md's
// layout, written by front/front_file.hpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <optional>
#include <vector>

#include "rdopt/model/design.hpp"

namespace rdopt::solver {

/// The pair of least distance at a pose (docs/spec.md, "Obstacles"): a
/// link's body name (model/robot_model.hpp) and an obstacle's or another
/// link's name, their distance in m (negative when they overlap).
struct ClosestPair {
  double distance = 0;
  std::string link;
  std::string other;
};

struct TargetResult {
  Eigen::VectorXd q;          ///< joint vector used at the target (module order, O gives two)
  double error = 0;           ///< ||e||
  double position_error = 0;  ///< ||dp||, m
  double angle_error = 0;     ///< rad
  /// Where the problem has a workcell: the pose's closest pair.
  std::optional<ClosestPair> closest;
};

/// A joint's load over a design's poses (docs/spec.md, "Loads"): its
/// largest static torque in magnitude (N m or N, signed), the target where it
/// occurs, its step's effort if it has one, and the load |torque| / effort
/// (NaN for an unlimited joint; at most 1: within its limit).
struct JointLoad {
  double torque = 0.0;
  std::size_t target = 0;
  std::optional<double> effort;
  double load = 0.0;
};

struct DesignResult {
  model::Design design;
  std::vector<TargetResult> targets;
  /// Per joint, where the problem gives loads (docs/spec.md, "Loads"); else empty.
  std::vector<JointLoad> loads;
  double e_task = 0;    ///< sum of the target errors
  double e_design = 0;  ///< joint and length costs (the paper's: E_joint + E_length)
  bool pareto = true;
  /// Where the problem has a workcell: the least distance of a closest pair
  /// over the targets, m (at least the problem's clearance when it holds).
  std::optional<double> clearance() const {
    std::optional<double> least;
    for (const TargetResult& t : targets) {
      if (t.closest) least = std::min(least.value_or(t.closest->distance), t.closest->distance);
    }
    return least;
  }
};

struct RunResult {
  model::CatalogPtr catalog;  ///< the problem's: its names of the module types
  std::string problem;
  std::string problem_file;  ///< where the problem was read from (optional)
  std::string problem_hash;  ///< the problem's content hash (problems::Problem::content_hash; optional)
  std::string method;
  std::string made_by;  ///< the program that wrote it, e.g. "rdopt 0.1.0 (commit 6126686)" (optional)
  std::uint64_t seed = 0;
  double wall_time_s = 0;
  long long evaluations = 0;
  double hypervolume = 0;
  std::array<double, 2> reference_point = {6.0, 8.0};
  std::vector<DesignResult> designs;
};

}  // namespace rdopt::solver
