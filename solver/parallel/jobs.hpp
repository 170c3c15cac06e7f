// The jobs a worker process runs and their replies: a structure solve (its
// whole front, or points at given total lengths), a screening (designs by
// per-pose IK only, to rank structures) or a batch of black-box trials. A job's record starts with its kind; every
// struct here crosses the process boundary as its field list (byte_codec.hpp).
#pragma once

#include <chrono>
#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "rdopt/solver/support/clock.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/structure_front.hpp"

namespace rdopt::solver {

/// (Kind 2 was the screen job whose reply carried every joint vector; a
/// store holding such replies is not read by this kind.)
enum class JobKind : std::uint8_t { kStructure = 1, kScreen = 3, kTrials = 4 };

struct StructureJob {
  std::string canonical;
  std::vector<Solution> warm;       ///< whole front: warm starts; points: one per length
  std::vector<double> length_sums;  ///< empty: the whole front; else these points only
  StructureSolveOptions options;
  /// Its seed (part of the store key) and its own wall-clock limit (not).
  SolveRun run;
  /// Solved without the problem's workcell (no obstacles, no self-collision):
  /// the relaxation whose front weakly dominates the held one, a bound
  /// (KnownStructures::dominated_by_relaxation). Its reply is decoded against
  /// relaxed(problem); the structure is the problem's own canonical one.
  bool relaxed = false;
  /// The run's end (steady clock, the same in every worker process): a job
  /// that waited in the pool's queue gets at most what is left of the run,
  /// whatever its run.time_budget. Not part of the job's store key.
  std::optional<Clock::time_point> deadline = std::nullopt;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, StructureJob>
void fields(V& v, T& j) { v(j.canonical, j.warm, j.length_sums, j.options, j.run, j.relaxed, j.deadline); }

/// Screening: designs evaluated by per-pose IK only (no NLP) - cheap, to rank
/// candidate structures before spending structure solves on them.
struct ScreenJob {
  std::vector<std::string> canonical;                     ///< structures
  std::vector<std::vector<std::vector<double>>> lengths;  ///< per structure: length vectors (N modules)
  IkOptions ik;
  /// The worker screens no structure after this instant (steady clock, which
  /// is the machine's monotonic clock, the same in every worker process); the
  /// ones left are not in the reply. Not part of the job's store key.
  std::optional<Clock::time_point> deadline = std::nullopt;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, ScreenJob>
void fields(V& v, T& j) { v(j.canonical, j.lengths, j.ik, j.deadline); }

/// Black-box trials (on an MPI pool; locally they run on threads): designs
/// evaluated by per-pose IK, each as evaluate_design does.
struct TrialsJob {
  std::vector<model::Structure> types;       ///< per design
  std::vector<std::vector<double>> lengths;  ///< per design
  IkOptions ik;
  /// The worker starts no design after this instant; the ones left are not
  /// in the reply. Not part of the job's store key.
  std::optional<Clock::time_point> deadline = std::nullopt;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, TrialsJob>
void fields(V& v, T& j) { v(j.types, j.lengths, j.ik, j.deadline); }

/// The reply of a structure job: the points as the worker found them (the
/// parent recomputes every error by FK), and what the solve did.
struct FrontReply {
  std::vector<Solution> points;
  bool reaches_all = false;
  StructureSolveSummary summary;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, FrontReply>
void fields(V& v, T& r) { v(r.points, r.reaches_all, r.summary); }

/// The reply of a screen job: per structure screened (the job's first ones,
/// all unless its deadline passed), per length vector, E_task - recomputed
/// by FK from the joint vectors the IK found, in the worker (the same
/// function as the parent's). A screen only ranks structures, so its
/// designs' joint vectors (most of a large task's store) do not travel.
using ScreenReply = std::vector<std::vector<double>>;

std::string encode(const StructureJob& job);
std::string encode(const ScreenJob& job);
std::string encode(const TrialsJob& job);
/// The kind of an encoded job.
JobKind job_kind(const std::string& bytes);
/// Throws std::runtime_error if `bytes` is not a job of that kind.
StructureJob decode_structure_job(const std::string& bytes);
ScreenJob decode_screen_job(const std::string& bytes);
TrialsJob decode_trials_job(const std::string& bytes);

std::string encode(const StructureFront& front);
/// The reply of a job on structure s; every point's errors are recomputed by FK.
/// The problem without its workcell (a relaxed StructureJob's).
problems::Problem relaxed(const problems::Problem& problem);

StructureFront decode_front(const std::string& bytes, const problems::Problem& problem, const CanonicalStructure& s);
/// The designs of a screen job's reply: each design with its E_task and
/// E_design, no per-target results.
std::vector<std::vector<DesignResult>> decode_screen(const std::string& bytes, const problems::Problem& problem,
                                                     const ScreenJob& job);

/// The results of a trials job's reply: its first designs (all unless its
/// deadline passed), every error recomputed by FK from the joint vectors.
std::vector<DesignResult> decode_trials(const std::string& bytes, const problems::Problem& problem,
                                        const TrialsJob& job);

/// The key of a job for an EvaluationStore: the job without its time limits
/// (they depend on how much of the run was left, which a replay does not repeat).
std::string job_key(const std::string& job);

/// What a worker does with a job of any kind.
std::string run_job(const problems::Problem& problem, const std::string& job);

}  // namespace rdopt::solver
