// A front's files in docs/spec.md's layout (front.json and, for a large
// front, front.targets.f64): every design with its lengths, the joint vector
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

#include "rdopt/model/design.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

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

/// The points (E_task, E_design) of a front given as CSV (bench/merge_fronts.py:
/// a header row naming e_task and e_design, then one row of as many cells per
/// design, those two finite numbers); nullopt if it is not one.
std::optional<std::vector<Point2>> csv_front_points(const std::string& text);

/// The hypervolume of the problem's reference front (its `reference_front`
/// file), if it names one that exists, parses, and uses the same reference
/// point; nullopt otherwise (a run is then quoted without a percentage). The
/// file is a result in SPEC's layout (its `hypervolume`), or a CSV of the
/// front's points (columns e_task and e_design, bench/merge_fronts.py), whose
/// hypervolume is computed from the problem's reference point.
std::optional<double> reference_hypervolume(const problems::Problem& problem);

}  // namespace rdopt::solver
