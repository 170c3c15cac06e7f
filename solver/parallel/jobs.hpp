// Internal to rdopt::solver: the job a worker process runs (one structure's
// inner solve: its whole front, or points at given total lengths), the codec
// of jobs and replies, and the planning of gap-filling jobs on a front.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "problems/problem.hpp"
#include "solver/inner/structure_solve.hpp"

namespace rdopt::solver {

struct StructureJob {
  std::string canonical;
  std::vector<WarmStart> warm;       ///< whole front: warm starts; points: one per length
  std::vector<double> length_sums;   ///< empty: the whole front; else these points only
  StructureSolveOptions options;
  /// The run's end (steady clock, the same in every worker process): a job
  /// that waited in the pool's queue gets at most what is left of the run,
  /// whatever its inner.time_budget. Not part of the job's store key.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
};

/// Screening: designs evaluated by per-pose IK only (no NLP) - cheap, to rank
/// candidate structures before spending inner solves on them.
struct ScreenJob {
  std::vector<std::string> canonical;                  ///< structures
  std::vector<std::vector<std::vector<double>>> lengths;  ///< per structure: length vectors (N modules)
  IkOptions ik;
  /// The worker screens no structure after this instant (steady clock, which
  /// is the machine's monotonic clock, the same in every worker process); the
  /// ones left are not in the reply. Not part of the job's store key.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
};

std::string encode(const ScreenJob& job);
/// The reply: per structure screened (the job's first ones, all of them
/// unless its deadline passed), per length vector, the joint vectors.
std::vector<std::vector<DesignResult>> decode_screen(const std::string& bytes, const problems::Problem& problem,
                                                     const ScreenJob& job);

std::string encode(const StructureJob& job);
StructureJob decode_job(const std::string& bytes);
std::string encode(const StructureFront& front);
/// The reply of a job on structure s; every point's errors are recomputed by FK.
StructureFront decode_front(const std::string& bytes, const problems::Problem& problem, const CanonicalStructure& s);

/// The key of a job for an EvaluationStore: the job without its time budget.
std::string job_key(const std::string& job);

/// What a worker does with a job (either kind).
std::string run_structure_job(const problems::Problem& problem, const std::string& job);

}  // namespace rdopt::solver
