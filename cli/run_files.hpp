// The files of a run folder: front.json, trials.csv, history.csv.
#pragma once

#include <filesystem>
#include <string>

#include "problems/problem.hpp"
#include "solver/search.hpp"

namespace rdopt::cli {

/// Creates `dir` if needed and checks it is writable and holds no run yet.
/// Throws UserError (nothing on disk is touched when it throws, apart from
/// creating an empty folder).
void prepare_run_folder(const std::filesystem::path& dir);

std::string trials_csv(const std::vector<solver::TrialRecord>& trials);
std::string history_csv(const std::vector<solver::HistoryPoint>& history);
/// The rows of a history.csv written by history_csv (none if the file is missing).
std::vector<solver::HistoryPoint> read_history(const std::filesystem::path& file);
std::string structures_csv(const std::vector<solver::StructureRecord>& structures);

/// Writes front.json, trials.csv, history.csv (and structures.csv when the
/// search solved structures) atomically.
void write_run_files(const std::filesystem::path& dir, const solver::RunResult& front,
                     const solver::SearchResult& search);

}  // namespace rdopt::cli
