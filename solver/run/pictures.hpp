// What a run looks like: the front plot (every evaluated point faint, coloured
// by when it was found; the Pareto points red; the representative designs
// labelled, as in the paper's sampling figures) and robot pictures (a design
// in every target pose, as in the paper's snapshot figures), both SVG.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/front/twin_front.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::solver {

/// A labelled point drawn over the front plot (the paper's published
/// designs, say): a black cross with its label.
struct PlotMark {
  std::string label;
  double e_task = 0;
  double e_design = 0;
};

struct FrontPlotOptions {
  std::size_t max_points = 20000;  ///< evaluated designs drawn at most (evenly thinned)
  std::vector<PlotMark> marks = {};
  /// Where the E_task axis ends (none: a little past the front's largest
  /// E_task inside the reference box, and past every mark).
  std::optional<double> e_task_max = std::nullopt;
  /// Another front drawn beside this one (its designs grey, those breaking
  /// this problem's limits as crosses), or none.
  const TwinFront* twin = nullptr;
};

/// The front plot. `trials` may be empty. Representatives are labelled (A),
/// (B), ...; marks drawn over everything.
std::string front_plot_svg(const problems::Problem& problem, const std::vector<TrialRecord>& trials,
                           const RunResult& front, const std::vector<std::size_t>& representatives,
                           const std::string& title, const FrontPlotOptions& options = {});

/// A design in every target pose: one isometric panel per target (world x
/// forward, y left, z up), links as thick lines, joints as markers coloured by
/// module type, the target frame (bold) and the end-effector frame (thin) as
/// axis triads, the other targets faint, the root marked. Past `max_panels`
/// targets, that many panels at evenly spaced targets (numbered as in the
/// problem), the other targets as faint dots.
std::string robot_svg(const problems::Problem& problem, const DesignResult& design, const std::string& label,
                      double panel = 190, std::size_t max_panels = 16);

/// The targets robot_svg draws a panel for: all, or `max_panels` evenly
/// spaced ones (the first and the last among them).
std::vector<std::size_t> panel_targets(std::size_t targets, std::size_t max_panels);

}  // namespace rdopt::solver
