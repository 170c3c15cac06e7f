// A task: the poses the end effector must reach, the root frame, the chain axis,
// the number of modules, the module catalog designs are built from and the
// hypervolume reference point (docs/spec.md, docs/spec.md).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "model/chain.hpp"
#include "model/target.hpp"
#include "problems/catalog_file.hpp"
#include "problems/problem_error.hpp"

namespace rdopt::problems {

struct Target {
  std::string name;       ///< "1", "2", ... unless the file names it
  Eigen::Isometry3d X_WT; ///< pose of the target frame T in the world (position kind: its translation)
  model::TargetKind kind = model::TargetKind::kPose;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< axis kind: the tool axis wanted (unit, world)
  double weight = 1.0;     ///< the target's factor in E_task
  double tolerance = 0.0;  ///< an error up to this counts as zero

  /// What the target adds to E_task for an error ||e||: weight (||e|| - tolerance)
  /// above the tolerance, 0 at or below it (NaN stays NaN).
  double counted(double error) const {
    if (error > tolerance) return weight * (error - tolerance);
    return error <= tolerance ? 0.0 : error;
  }
};

struct Problem {
  std::string name;
  std::string description;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  model::ChainAxis axis = model::ChainAxis::kPlusZ;
  int num_modules = 6;
  /// The module types designs are built from (default: the paper's six).
  model::CatalogPtr catalog = paper_catalog();
  /// The catalog's types the searches use, in catalog order (default: all).
  model::Structure types = paper_catalog()->types();
  std::vector<Target> targets;
  /// The weight of radians against metres in every target's error (the paper's 1).
  double angle_weight = 1.0;
  /// (E_task, E_design) reference point of the hypervolume.
  std::array<double, 2> reference_point = {6.0, 8.0};
  std::string source;  ///< file it was read from
  /// The other files it was read from: its catalog, its targets_csv.
  std::vector<std::string> inputs;
  /// The best known front of this problem (SPEC's result layout, e.g. from
  /// `rdopt enumerate`), resolved against the problem file's folder; empty if
  /// the file names none. Runs quote their hypervolume as a % of its.
  std::string reference_front;

  /// The chain of a design on this problem's root and axis (validates the
  /// design, including its module count; throws std::invalid_argument).
  model::Chain make_chain(const model::Design& design) const;
  /// Every target as the solvers take it (kind, axis, the angle weight).
  std::vector<model::Target> target_poses() const;
  model::Target solver_target(std::size_t i) const;
  /// The catalog's name of each type, "P F O F O F".
  std::string format(const model::Structure& s) const { return catalog->format(s); }
  /// The farthest target's distance from the root: the scale of the total
  /// length a design needs.
  double reach() const;
};

/// Reads a problem file (format: problems/README.md). Throws ProblemError.
Problem load_problem(const std::filesystem::path& file);
/// Parses problem text; `source` names it in error messages.
Problem parse_problem(std::string_view yaml, const std::string& source);

}  // namespace rdopt::problems
