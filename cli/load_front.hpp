// The files of a run folder: front.json, trials.csv, history.csv; reading a run back.
#pragma once

#include <filesystem>
#include <string>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::cli {

/// A front with more per-target values than this (~10 MB as JSON text,
/// where a target is ~190 characters)
/// writes them into kTargetsFile beside front.json.
inline constexpr std::size_t kInlineTargetValues = 200000;
inline constexpr const char* kTargetsFile = "front.targets.f64";

/// Creates `dir` if needed and checks it is writable and holds no run yet.
/// Throws UserError (nothing on disk is touched when it throws, apart from
/// creating an empty folder).
void prepare_run_folder(const std::filesystem::path& dir);

std::string trials_csv(const model::Catalog& catalog, const std::vector<solver::TrialRecord>& trials);
std::string history_csv(const std::vector<solver::HistoryPoint>& history);
/// The rows of a history.csv written by history_csv (none if the file is missing).
std::vector<solver::HistoryPoint> read_history(const std::filesystem::path& file);
std::string structures_csv(const std::vector<solver::StructureRecord>& structures);

/// Writes front.json, trials.csv, history.csv (and structures.csv when the
/// search solved structures) atomically; front.json names this build
/// (made_by).
void write_run_files(const std::filesystem::path& dir, solver::RunResult front, const solver::SearchResult& search);

/// "DIR/{front.json,trials.csv,...}": the outputs of a run that `dir` holds
/// (files, and folders with a trailing /), for the "wrote" line.
std::string written_outputs(const std::filesystem::path& dir);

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

}  // namespace rdopt::cli
