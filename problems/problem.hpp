// A task: the poses the end effector must reach, the root frame, the chain axis,
// the number of modules, the module catalog designs are built from and the
// hypervolume reference point (docs/spec.md, docs/spec.md).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/model/load.hpp"
#include "rdopt/model/obstacle.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/model/target.hpp"
#include "rdopt/problems/catalog_file.hpp"
#include "rdopt/problems/problem_error.hpp"

namespace rdopt::problems {

/// One target of a problem: what the end effector must reach (a
/// model::Target: its pose, kind, axis, and the problem's angle weight) with
/// its name and how it counts in E_task. The solvers take it as the
/// model::Target it is.
struct Target : model::Target {
  std::string name;        ///< "1", "2", ... unless the file names it
  double weight = 1.0;     ///< the target's factor in E_task
  double tolerance = 0.0;  ///< an error up to this counts as zero

  /// What the target adds to E_task for an error ||e||: weight (||e|| - tolerance)
  /// above the tolerance, 0 at or below it (NaN stays NaN).
  double counted(double error) const {
    if (error > tolerance) return weight * (error - tolerance);
    return error <= tolerance ? 0.0 : error;
  }
};

/// A file a problem was read from: the problem file itself, its catalog, its
/// targets_csv.
struct InputFile {
  std::string role;   ///< "problem", "catalog" or "targets_csv"
  std::string named;  ///< as the problem file names it ("modules/servo.yaml"); the problem file's own: its file name
  std::string path;   ///< the file read (a catalog's and a CSV's: `named` against the problem file's folder)
  std::uint64_t hash = 0;  ///< 64-bit FNV-1a of its bytes
  std::uintmax_t bytes = 0;
};

/// Reads the file `f` names (f.role, f.named, f.path are set): its whole
/// content, or throws ProblemError / FileError. The default reads f.path
/// from disk; a run folder's own copy of its problem maps `named` to the copy.
using InputReader = std::function<std::string(const InputFile& f)>;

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
  /// The weight of radians against metres in every target's error (the
  /// paper's 1): the file's `angle_weight`, which every target carries.
  double angle_weight = 1.0;
  /// What the design holds at its tool frame, if anything (docs/spec.md,
  /// "Loads"), and gravity in the world frame; with the catalog's joint
  /// efforts they make the actuator limits of the problem.
  std::optional<model::Payload> payload;
  Eigen::Vector3d gravity = model::standard_gravity();
  /// The solids its designs keep clear of at every target, and whether
  /// they keep clear of themselves (docs/spec.md, "Obstacles"); its mesh
  /// files are among `files` (role "mesh").
  model::Workcell workcell;
  /// (E_task, E_design) reference point of the hypervolume.
  std::array<double, 2> reference_point = {6.0, 8.0};
  std::string source;  ///< file it was read from
  /// Every file it was read from, the problem file first, then its catalog
  /// and its targets_csv (those it names).
  std::vector<InputFile> files;
  /// The content of all its files in one hash (16 hex digits): FNV-1a over
  /// the problem file's bytes, then for each other file "\n-- NAMED\n" and
  /// its bytes. The same wherever the files are, so that a moved run, or one
  /// resumed by another path, still matches; a run refuses a problem edited
  /// since it started.
  std::string content_hash;
  /// The best known front of this problem (SPEC's result layout, e.g. from
  /// `rdopt enumerate`), resolved against the problem file's folder; empty if
  /// the file names none. Runs quote their hypervolume as a % of its.
  std::string reference_front;

  /// The chain of a design on this problem's root and axis (validates the
  /// design, including its module count; throws std::invalid_argument).
  model::Chain make_chain(const model::Design& design) const;
  /// Whether its designs can have limited joints: an effort on a joint of a
  /// type its searches use (docs/spec.md, "Loads").
  bool has_torque_limits() const;
  /// The mass model of its designs (docs/spec.md, "Loads"): the default
  /// bodies, carrying the payload.
  model::RobotOptions robot_options() const;
  /// How a design of this problem is exported: named `robot_name`, its
  /// robot_options(), under the problem's gravity (MJCF).
  model::ExportOptions export_options(std::string robot_name) const;
  /// Every target as the solvers take a target set: its model::Target.
  std::vector<model::Target> target_poses() const;
  /// The catalog's name of each type, "P F O F O F".
  std::string format(const model::Structure& s) const { return catalog->format(s); }
  /// The farthest target's distance from the root: the scale of the total
  /// length a design needs.
  double reach() const;
};

/// Reads a problem file (format: problems/README.md), and the files it names
/// through `read` (default: from disk). Throws ProblemError.
Problem load_problem(const std::filesystem::path& file, const InputReader& read = {});
/// Parses problem text; `source` names it in error messages, and the files
/// it names are read through `read` relative to its folder.
Problem parse_problem(std::string_view yaml, const std::string& source, const InputReader& read = {});

/// Fails (calls `fail(i, what)` for the first target i whose name an earlier
/// target has) unless the names are unique: a name is a key in every export
/// (MJCF keyframes, SRDF group states).
void unique_names(const std::vector<Target>& targets, const std::function<void(std::size_t, const std::string&)>& fail);

}  // namespace rdopt::problems
