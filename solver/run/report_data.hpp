// Internal to solver/run. The interactive report's data: the problem (root, targets), the catalog's
// names and colours, and every design of the front with its poses drawn by
// rdopt's own kinematics (model::module_frames, as the pictures draw them),
// as one JSON text. The page computes no kinematics.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

struct ReportDataOptions {
  /// Most pose coordinates the page carries for the listed designs (3 (1 +
  /// 2 N) a pose of an N-module design); past it, only the representatives'
  /// poses are in (the page says so; rdopt export gives any design's).
  /// With the errors' budget, a report of a large target set stays under
  /// ~10 MB (a value is ~9 characters).
  std::size_t max_pose_values = 800000;
  /// Most per-target errors the page carries; past it, the representatives'.
  std::size_t max_error_values = 300000;
};

/// The URDF file name of front.json's i-th design beside a report: d0042.urdf.
std::string urdf_name(std::size_t i);

/// `reps`: the representatives; `listed`: the designs whose poses the page
/// carries (the table's rows); `urdfs`: the urdf/ file names written beside
/// the report.
std::string report_data_json(const problems::Problem& problem, const RunResult& front,
                             const std::vector<std::size_t>& reps, const std::vector<std::size_t>& listed,
                             const std::set<std::string>& urdfs, const ReportDataOptions& options = {});

}  // namespace rdopt::solver
