// Another run's front held against a run's own (rdopt solve --against,
// rdopt show --against): typically the same targets without the actuator
// limits, its designs loaded as this run's problem loads them - how many of
// them this problem's actuators could not hold, and where the two fronts part
// (the report draws both).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

/// One design of the other front: its objectives as its own run found them,
/// its largest load under this problem (nullopt: no limited joint) and its
/// least clearance in this problem's workcell (nullopt: none).
struct TwinDesign {
  double e_task = 0, e_design = 0;
  std::optional<double> load;
  std::optional<double> clearance;
  bool collides = false;  ///< a pose nearer an obstacle (or itself) than this problem's clearance
  /// Whether this problem's limits or clearances are broken at its joint
  /// vectors (beyond kLoadTolerance, kConstraintTolerance).
  bool breaks() const;
};

struct TwinFront {
  std::string label;  ///< where it came from, e.g. its run folder
  double hypervolume = 0;
  std::vector<TwinDesign> designs;  ///< its Pareto designs, in its order

  std::size_t breaking() const;
  /// The largest load over its designs (nullopt: none has a limited joint).
  std::optional<double> largest_load() const;
  /// How many collide, and the least clearance over them (nullopt: no workcell).
  std::size_t colliding() const;
  std::optional<double> least_clearance() const;
};

/// One line: its label, size, hypervolume, and how many break this problem's limits.
std::string twin_summary(const TwinFront& twin);

/// The Pareto designs of `other` (a front on the same targets), each loaded
/// by this problem at its own joint vectors: its modules by name in this
/// problem's catalog, its lengths and joint vectors as they are. Throws
/// std::invalid_argument naming what does not fit: a module this catalog
/// lacks or has with another joint count, another number of targets.
TwinFront twin_front(const problems::Problem& problem, const RunResult& other, std::string label);

}  // namespace rdopt::solver
