// A run folder's own copy of the files its problem was read from: DIR/problem/
// holds the problem file, its catalog and its targets_csv as they were when
// the run started, and files.json, the manifest (each file's role, the name
// the problem file gives it, where its copy is, its size and FNV-1a hash, and
// the problem's content hash). show, export, verify and --resume read the
// problem from there, so a run folder can be moved, archived and shared, and
// an edit of the original files after the run changes nothing it reports.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "rdopt/problems/problem.hpp"

namespace rdopt::solver {

/// The folder of DIR's copy: DIR/problem.
std::filesystem::path kept_problem_folder(const std::filesystem::path& run_dir);

/// Copies `problem`'s files into DIR/problem/ with the manifest (the
/// manifest last, through a rename: a copy without one is no copy). Throws
/// RunFolderError if a file cannot be read back as it was loaded (edited since)
/// or the copy cannot be written.
void keep_problem_files(const std::filesystem::path& run_dir, const problems::Problem& problem);

/// The problem of DIR's copy, nullopt if DIR keeps none. Its `source` and
/// `reference_front` are the original file's (the copy is its content, the
/// original's name is what a user knows it by). Throws RunFolderError if the
/// copy is damaged: a file missing, or its hash not the manifest's.
std::optional<problems::Problem> load_kept_problem(const std::filesystem::path& run_dir);

/// The first of the original files DIR's copy was made from that still
/// exists and has changed since ("" if none has): a resume refuses to go on
/// where the user has edited the problem (a moved run, whose originals are
/// gone, resumes on its copy).
std::string changed_original(const std::filesystem::path& run_dir);

/// The refusal of a problem `given` that is not the one the run in `where`
/// was solved on (content hash `run_hash`): one line naming both.
std::string problem_mismatch(const problems::Problem& given, const std::string& where, const std::string& run_hash);

}  // namespace rdopt::solver
