#include "rdopt/solver/front/twin_front.hpp"

#include <algorithm>
#include <stdexcept>

#include "rdopt/model/format.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/inner/pose_constraints.hpp"

namespace rdopt::solver {

bool TwinDesign::breaks() const { return (load && *load > 1.0 + kLoadTolerance) || collides; }

std::size_t TwinFront::breaking() const {
  return static_cast<std::size_t>(std::count_if(designs.begin(), designs.end(), [](auto& d) { return d.breaks(); }));
}

std::optional<double> TwinFront::largest_load() const {
  std::optional<double> largest;
  for (const TwinDesign& d : designs) {
    if (d.load) largest = std::max(largest.value_or(0.0), *d.load);
  }
  return largest;
}

std::size_t TwinFront::colliding() const {
  return static_cast<std::size_t>(std::count_if(designs.begin(), designs.end(), [](auto& d) { return d.collides; }));
}

std::optional<double> TwinFront::least_clearance() const {
  std::optional<double> least;
  for (const TwinDesign& d : designs) {
    if (d.clearance) least = std::min(least.value_or(*d.clearance), *d.clearance);
  }
  return least;
}

std::string twin_summary(const TwinFront& twin) {
  const std::optional<double> largest = twin.largest_load(), least = twin.least_clearance();
  std::string out = twin.label + "'s front: " + std::to_string(twin.designs.size()) + " designs, hypervolume " +
                    model::fixed(twin.hypervolume, 4);
  if (largest) {
    std::size_t overloaded = 0;
    for (const TwinDesign& d : twin.designs) overloaded += d.load && *d.load > 1.0 + kLoadTolerance;
    out += "; " + std::to_string(overloaded) + " of them break this problem's limits (largest load " +
           model::fixed(*largest, 3) + ")";
  } else if (!least) {
    out += "; no joint of them is limited here";
  }
  if (least) {
    out += "; " + std::to_string(twin.colliding()) + " of them come nearer an obstacle or themselves than the " +
           "clearance (least clearance " + model::fixed(*least, 4) + " m)";
  }
  return out;
}

namespace {

// `theirs` (a structure of the other front's catalog) in this problem's catalog, module by module by name.
model::Structure translated(const model::Catalog& ours, const model::Catalog& theirs, const model::Structure& types,
                            const std::string& label) {
  model::Structure out;
  for (model::ModuleType t : types) {
    const std::string& name = theirs[t].name;
    const std::optional<model::ModuleType> mine = ours.find(name);
    if (!mine) throw std::invalid_argument(label + ": module '" + name + "' is not in this problem's catalog");
    if (ours.dof(*mine) != theirs.dof(t)) {
      throw std::invalid_argument(label + ": module '" + name + "' has " + std::to_string(theirs.dof(t)) +
                                  " joints there and " + std::to_string(ours.dof(*mine)) + " here");
    }
    out.push_back(*mine);
  }
  return out;
}

}  // namespace

TwinFront twin_front(const problems::Problem& problem, const RunResult& other, std::string label) {
  TwinFront twin{std::move(label), other.hypervolume, {}};
  for (const DesignResult& d : other.designs) {
    if (!d.pareto) continue;
    if (d.targets.size() != problem.targets.size()) {
      throw std::invalid_argument(twin.label + ": its designs hold " + std::to_string(d.targets.size()) +
                                  " targets, this problem has " + std::to_string(problem.targets.size()));
    }
    DesignResult here;
    here.design = {translated(*problem.catalog, *other.catalog, d.design.types, twin.label), d.design.lengths};
    here.targets = d.targets;
    std::vector<Eigen::VectorXd> q;
    for (const TargetResult& t : d.targets) q.push_back(t.q);
    std::optional<double> least;
    for (const ClosestPair& c : closest_pairs(problem, here.design, q))
      least = std::min(least.value_or(c.distance), c.distance);
    const bool collides = least && *least < problem.workcell.clearance - kConstraintTolerance * kClearanceUnit;
    twin.designs.push_back({d.e_task, d.e_design, max_load(problem, here), least, collides});
  }
  return twin;
}

}  // namespace rdopt::solver
