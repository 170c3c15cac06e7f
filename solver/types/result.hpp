// The vocabulary of results: a design with the joint vector and errors at
// every target, and a front of them with its run's header (docs/spec.md's
// layout, written by front/front_file.hpp).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rdopt/model/design.hpp"

namespace rdopt::solver {

struct TargetResult {
  Eigen::VectorXd q;          ///< joint vector used at the target (module order, O gives two)
  double error = 0;           ///< ||e||
  double position_error = 0;  ///< ||dp||, m
  double angle_error = 0;     ///< rad
};

struct DesignResult {
  model::Design design;
  std::vector<TargetResult> targets;
  double e_task = 0;    ///< sum of the target errors
  double e_design = 0;  ///< joint and length costs (the paper's: E_joint + E_length)
  bool pareto = true;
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
