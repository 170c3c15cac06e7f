// The interactive report's data: the problem (root, chain axis, targets), the
// catalog's module geometry (so the page draws any design by the same forward
// kinematics as rdopt) and every design of the front, as one JSON text.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::cli {

struct ReportDataOptions {
  /// Most joint values the page carries (a target's entry counts one more);
  /// past it, only the representatives' joint vectors are in (the page says
  /// so; rdopt export gives any design's).
  /// With the errors' budget, a report of a large target set stays under
  /// ~10 MB (a value is ~9 characters).
  std::size_t max_joint_values = 600000;
  /// Most per-target errors the page carries; past it, the representatives'.
  std::size_t max_error_values = 300000;
};

/// The URDF file name of front.json's i-th design beside a report: d0042.urdf.
std::string urdf_name(std::size_t i);

/// `urdfs`: the urdf/ file names written beside the report.
std::string report_data_json(const problems::Problem& problem, const solver::RunResult& front,
                             const std::vector<std::size_t>& reps, const std::set<std::string>& urdfs,
                             const ReportDataOptions& options = {});

}  // namespace rdopt::cli
