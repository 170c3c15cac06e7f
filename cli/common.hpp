// What every rdopt subcommand shares: user errors, argument parsing,
// progress, signals, shell quoting, table formatting.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/inner/structure_front.hpp"
#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::cli {

/// A mistake of the user's: printed as one line, exit code 2.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "0.1,0.05,0.2" or "0.1 0.05 0.2" -> numbers; throws UserError naming `option`.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

/// Loads a problem; ProblemError becomes a UserError with the same "file:line: ..." text.
/// Past 5 s it says on stderr that it is still reading; a set of 10,000
/// targets or more, what it costs in memory.
problems::Problem load_problem_or_fail(const std::string& path, const problems::InputReader& read = {});

/// --workers (or `option`, e.g. --threads): 0 means one per core; otherwise
/// 1..256; throws UserError naming the option.
int resolve_workers(int requested, const std::string& option = "--workers");

/// "lm" or "ceres" (the per-pose IK's local solver); throws UserError.
solver::IkBackend parse_ik_backend(const std::string& text);
/// Throws UserError naming `file` where the Ceres backend is asked for a
/// problem with pose constraints: it holds neither torque limits nor
/// clearances.
void check_ik_backend(solver::IkBackend backend, const problems::Problem& problem, const std::string& file);
/// --nlp: auto, ipopt or sparse.
solver::NlpPath parse_nlp_path(const std::string& text);

/// Progress of a long run on stderr: on a terminal one line rewritten in
/// place (at most every `tty_interval_s`); otherwise (a log file, nohup, CI)
/// a full line every `log_interval_s`, so a redirected run still shows where
/// it is without flooding the log.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(double tty_interval_s = 0.2, double log_interval_s = 30.0);
  /// Prints `text` if the interval since the last print has passed.
  void update(double elapsed_s, const std::string& text);
  /// Clears the terminal line (no-op for a log).
  void finish();

 private:
  bool tty_;
  double interval_s_;
  double last_ = -1e300;
};

/// While one lives, SIGINT and SIGTERM only set a flag (a long run stops
/// cleanly after the generation or batch in flight and writes its files);
/// the default handlers are back once it is gone.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  /// Whether a signal asked to stop.
  static bool requested();
  /// The shell's code for the signal that stopped the run (130: SIGINT, 143:
  /// SIGTERM), 0 if none did: rdopt exits with it, its results written.
  static int exit_code();
  /// From now on (to the command's end) a signal prints `line` and exits at
  /// once with that code: an MPI launcher kills rank 0 a moment after its
  /// SIGTERM (when a rank dies, say), too soon for a clean stop; the store
  /// has every reply already.
  static void exit_at_once(const std::string& line);
};

/// Says at an MPI run's start how to go on if a rank dies: Open MPI 4.1 ends
/// the job with SIGKILL, mostly without a SIGTERM rank 0 could answer
/// first (exit_at_once's line is best effort), and every reply is stored as
/// it arrives. `resume`: the command that continues the run in `out`.
void announce_mpi_resume(const std::string& out, const std::string& resume);

/// The end-of-run line on the pool's use: the workers' busy share of the
/// search's wall time and the search process's own (the time it did not wait
/// for a reply), e.g. "workers      2, busy 91.2 % of 60.0 s (1,204 jobs);
/// the search process busy 31.0 %". Nothing for a search without a pool.
void print_worker_usage(const solver::SearchResult& s);
/// The same as run.sqlite meta rows (worker_busy_percent, search_busy_percent).
std::map<std::string, std::string> worker_usage_meta(const solver::SearchResult& s);

/// `word` as the shell reads it back unchanged: as it is when it holds only
/// characters no shell treats specially (letters, digits, `_-./+:=@%,`),
/// otherwise in single quotes (a quote inside as '\''). For the commands
/// rdopt prints to be copied and pasted ("rdopt solve --resume DIR").
std::string shell_quote(const std::string& word);
/// The words joined by blanks, each shell-quoted.
std::string command_line(const std::vector<std::string>& words);

/// "[0.1, -0.2]" with `digits` decimals.
std::string format_vector(const Eigen::VectorXd& v, int digits);

/// The table columns a problem's constraints add, padded: a design's largest
/// load (solver::max_load, "-" where no joint of it is limited) where it
/// has torque limits, its least clearance in m where it has a workcell.
std::string constraint_heading(const problems::Problem& problem);
std::string constraint_cells(const problems::Problem& problem, const solver::DesignResult& design);
/// Each target's closest pair of a design (docs/spec.md, "Obstacles"), as a
/// table; nothing where the problem has no workcell.
void print_closest(const problems::Problem& problem, const solver::DesignResult& r);

/// Runs a program (looked up on PATH) with `args`, no shell involved, its
/// stdout and stderr discarded; its exit status, or -1 if it could not be
/// started.
int run_program(const std::string& program, const std::vector<std::string>& args);

/// The report's front.png: rsvg-convert (librsvg's tool) makes `png` from
/// `svg` if the machine has it (solver::ReportInfo::rasterise); a note on
/// stderr if it fails.
bool rsvg_convert(const std::filesystem::path& svg, const std::filesystem::path& png);

}  // namespace rdopt::cli
