// Results in docs/spec.md's layout: every design with its lengths, the joint vector
// used at every target and the errors, so anyone can recompute them by FK.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/design.hpp"
#include "problems/problem.hpp"

namespace rdopt::solver {

struct TargetResult {
  Eigen::VectorXd q;      ///< joint vector used at the target (module order, O gives two)
  double error = 0;       ///< ||e||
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

/// Rebuilds a DesignResult's errors, e_task and e_design by FK from its
/// design and joint vectors (the verifier's route, and every search's).
DesignResult recompute(const problems::Problem& problem, const model::Design& design,
                       const std::vector<Eigen::VectorXd>& q);

/// A large front's per-target values, beside its JSON: for every design in
/// order, for every target, [error, q_1 .. q_J] (J its joint variables) as
/// little-endian float64 (docs/spec.md, "Result files").
struct TargetsFile {
  std::string name;   ///< the file's name, beside the JSON ("front.targets.f64")
  std::string bytes;  ///< its content
};

/// docs/spec.md's JSON (pretty-printed, numbers in shortest round-trip form).
/// With `targets` given, every design's per-target values go into
/// targets->bytes instead (each design's "targets_at", the index of its
/// first value), and the JSON names the file ("targets_file": name, size,
/// FNV-1a hash); a reader recomputes the position and angle errors by FK.
std::string to_json(const RunResult& run, TargetsFile* targets = nullptr);
/// The bytes of the file a result names (`name`, beside the result);
/// throws std::invalid_argument if it cannot be read.
using TargetsReader = std::function<std::string(const std::string& name)>;
/// Parses a result file; throws std::invalid_argument ("what is wrong",
/// with the JSON path of the culprit) on malformed input. A result with a
/// targets file is read through `read_targets` (its size and hash checked;
/// no reader: refused).
RunResult run_result_from_json(std::string_view text, const model::CatalogPtr& catalog,
                               const TargetsReader& read_targets = {});
/// The problem a result file names: its "problem", "problem_file" and "problem_hash"
/// ("" where it gives none); throws std::invalid_argument if the text is not
/// JSON.
struct ProblemReference {
  std::string name;  ///< "problem"
  std::string file;
  std::string hash;
};
ProblemReference result_problem(std::string_view text);

}  // namespace rdopt::solver
