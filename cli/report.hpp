// report.html: one self-contained page per run folder (inline SVG, no
// network) - the summary, the front plot, the representative designs drawn
// in every target pose, and a sortable table of the Pareto designs with a
// link to each one's URDF, written beside it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "problems/problem.hpp"
#include "solver/front/result.hpp"
#include "solver/front/search_result.hpp"

namespace rdopt::cli {

struct ReportInfo {
  std::string method;
  std::string budget;  ///< e.g. "60 s", "70000 trials"
  std::uint64_t seed = 0;
  std::optional<double> reference_hypervolume;  ///< the best known front's, where one exists
};

/// Writes front.svg (and front.png where rsvg-convert is present),
/// designs/<label>.svg for the representatives, urdf/dNNNN.urdf for the
/// Pareto designs inside the reference box, and report.html, into `dir`.
void write_report(const std::filesystem::path& dir, const problems::Problem& problem, const solver::RunResult& front,
                  const std::vector<solver::TrialRecord>& trials, const ReportInfo& info);

}  // namespace rdopt::cli
