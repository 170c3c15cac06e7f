// Reading a run back: a run folder's front with its problem (show, export,
// verify, the report's rewrite). Writing one: solver/run/run_folder.hpp.
#pragma once

#include <filesystem>
#include <string>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/front/twin_front.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::cli {

/// The whole file; throws UserError if it cannot be opened.
std::string read_text(const std::filesystem::path& file);

/// A run's front: from a run folder (its front.json) or from any front file in SPEC's layout (a run's front.json,
/// bench/reference/arm.json.gz, eval --json's output).
struct Front {
  std::filesystem::path dir;  ///< the run folder, or the file's folder
  solver::RunResult run;
  problems::Problem problem;  ///< the problem (`problem_file`), whose catalog names the modules
  std::string kept_copy;      ///< where `problem` was read: the run folder's own copy (DIR/problem), or ""
  std::string note;           ///< OtherProblem::kNote: why the given problem is not the run's ("" if it is)
};
/// What load_front does with a --problem that is not the one the front was
/// solved on: refuse it (show, export), or take it with a note (verify: the
/// errors it then finds say how the two differ).
enum class OtherProblem { kRefuse, kNote };
/// The front of a run folder or file, with its problem: `problem_file` if
/// given; otherwise the run folder's own copy (run_inputs.hpp) if it keeps
/// one, or the file the front names, found as locate_problem_file does.
/// Throws UserError if there is no front there, it does not parse, the
/// problem cannot be found or read, or it is not the one the front was
/// solved on (its content hash differs from the front's or the copy's).
Front load_front(const std::string& folder_or_file, const std::string& problem_file = "",
                 OtherProblem other = OtherProblem::kRefuse);

/// The problem file a run names, as written at solve time. A relative name was relative to the directory the run was
/// started in, which is not known: it is tried from the current directory, then from the run folder and each folder
/// above it (so bench/reference/arm.json.gz, or a run under runs/, finds problems/arm.yaml from anywhere).
std::string locate_problem_file(const solver::RunResult& run, const std::filesystem::path& dir);

/// Another run's front (a folder or front file, read as load_front reads it)
/// held against `problem` (--against): its designs loaded by `problem`.
/// Throws UserError naming it if it cannot be read or does not fit.
solver::TwinFront load_twin_front(const problems::Problem& problem, const std::string& folder_or_file);

}  // namespace rdopt::cli
