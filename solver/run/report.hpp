// report.html: one self-contained page per run folder (inline SVG, scripts
// and data, no network) - the summary; the front explorer (report/app.js:
// hover, click, zoom and filter the front, any design's numbers and a 3-D view
// of it in every target pose); the front plot with every evaluated design; the
// representative designs drawn in every target pose; and a sortable table of
// the Pareto designs with a link to each one's URDF written beside it (or the
// command that writes it).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/front/twin_front.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::solver {

/// Which Pareto designs inside the reference box get a URDF file beside the
/// report (`rdopt export` writes any other).
enum class UrdfFiles { kAll, kRepresentatives, kNone };

/// "all", "representatives", "none" (a CLI::Transformer's map).
const std::map<std::string, UrdfFiles>& urdf_files_names();

struct ReportInfo {
  std::string method;
  std::string budget;  ///< e.g. "60 s", "70000 trials"
  std::uint64_t seed = 0;
  std::optional<double> reference_hypervolume;  ///< the best known front's, where one exists
  UrdfFiles urdf = UrdfFiles::kRepresentatives;
  bool complete = true;        ///< false: the page says at its top that the run was interrupted
  std::string resume_command;  ///< what continues an interrupted run
  /// Writes a PNG of the plot (arguments: front.svg, the PNG file to
  /// write), true if it did; none: no front.png. The command line's runs
  /// rsvg-convert.
  std::function<bool(const std::filesystem::path&, const std::filesystem::path&)> rasterise = nullptr;
  /// Another front on the same targets drawn beside this one (rdopt solve --against), or none.
  std::optional<TwinFront> twin = std::nullopt;
};

/// The designs report.html's table lists (indices into the front, ascending):
/// every one of `inside` (those inside the reference box), or of more than
/// kTableRows (a row is some 350 bytes) the representatives (rep_of[i] >= 0)
/// and evenly spaced others, kTableRows in all.
constexpr std::size_t kTableRows = 2000;
std::vector<std::size_t> table_rows(const std::vector<std::size_t>& inside, const std::vector<int>& rep_of);

/// Writes front.svg (and front.png if info.rasterise makes one),
/// designs/<label>.svg for the representatives, urdf/dNNNN.urdf for the
/// Pareto designs inside the reference box that info.urdf names (removing
/// other URDFs an earlier report left there), and report.html, into `dir`.
/// Throws RunFolderError if a file cannot be written.
void write_report(const std::filesystem::path& dir, const problems::Problem& problem, const RunResult& front,
                  const std::vector<TrialRecord>& trials, const ReportInfo& info);

}  // namespace rdopt::solver
