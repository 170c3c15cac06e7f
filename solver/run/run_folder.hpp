// A run folder's files: front.json (and front.targets.f64 for a large front),
// trials.csv, history.csv, structures.csv, written atomically (and the
// atomic write the report beside them uses, and the workcell's URDF).
// Any program that holds a front writes a run folder through these: the
// command line, the Python module.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::solver {

/// A run folder that cannot be written or read as asked: one line naming the
/// file or folder and what is wrong.
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `text` to `path` through a temporary file in the same directory and
/// a rename, so readers never see a partial file. Throws RunFolderError.
/// With kUnsynced the file is not forced to disk (fsync): for the many small
/// files of a report (URDFs, pictures) that a run can write again.
enum class Durability { kSynced, kUnsynced };
void write_file_atomic(const std::filesystem::path& path, const std::string& text,
                       Durability durability = Durability::kSynced);

/// A front with more per-target values than this (~10 MB as JSON text,
/// where a target is ~190 characters)
/// writes them into kTargetsFile beside front.json.
inline constexpr std::size_t kInlineTargetValues = 200000;
inline constexpr const char* kTargetsFile = "front.targets.f64";

/// Creates `dir` if needed and checks it is writable and holds no run yet.
/// Throws RunFolderError (nothing on disk is touched when it throws, apart
/// from creating an empty folder).
void prepare_run_folder(const std::filesystem::path& dir);

std::string trials_csv(const model::Catalog& catalog, const std::vector<TrialRecord>& trials);
std::string history_csv(const std::vector<HistoryPoint>& history);
/// The rows of a history.csv written by history_csv (none if the file is missing).
std::vector<HistoryPoint> read_history(const std::filesystem::path& file);
std::string structures_csv(const std::vector<StructureRecord>& structures);

/// Writes front.json, trials.csv, history.csv (and structures.csv when the
/// search solved structures) atomically; front.json names front.made_by,
/// the program that writes it.
void write_run_files(const std::filesystem::path& dir, const RunResult& front, const SearchResult& search);

/// A workcell as a URDF world at `file` (model::to_workcell_urdf), each mesh
/// obstacle a binary STL beside it, "STEM-mesh<k>.stl" (k its obstacle's
/// number from 1); the files written, the URDF first. Throws RunFolderError.
std::vector<std::filesystem::path> write_workcell_urdf(const std::filesystem::path& file,
                                                       const model::Workcell& workcell, const std::string& name);

/// "DIR/{front.json,trials.csv,...}": the outputs of a run that `dir` holds
/// (files, and folders with a trailing /), for the "wrote" line.
std::string written_outputs(const std::filesystem::path& dir);

}  // namespace rdopt::solver
