// rdopt solve: a Pareto front for a problem, written into a run folder.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/build_commit.hpp"
#include "cli/common.hpp"
#include "cli/mpi.hpp"
#include "rdopt/solver/run/report.hpp"
#include "cli/load_front.hpp"
#include "rdopt/solver/run/run_folder.hpp"
#include "rdopt/solver/run/run_inputs.hpp"
#include "cli/run_settings.hpp"
#include "cli/run_store.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/solver/parallel/process_pool.hpp"
#include "rdopt/solver/search/hybrid.hpp"
#include "rdopt/solver/search/search.hpp"
#include "rdopt/solver/front/representatives.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace rdopt::cli {

namespace {

struct SolveArgs {
  std::string method = "hybrid";
  std::string urdf = "representatives";
  std::string problem;
  std::string out;
  long long trials = 0;      // 0: not given
  long long structures = 0;  // 0: not given
  double time = 0;           // 0: not given
  bool trials_given = false, time_given = false, structures_given = false;
  std::uint64_t seed = 1;
  int workers = 0;
  int batch = 0;  // 0: the hybrid's default, max(8, 4 x workers)
  int starts = solver::IkOptions{}.max_starts;
  std::string ik_backend = "lm";
  std::string nlp = "auto";
  std::string resume;              // a run folder to continue
  std::string against;             // another run's front drawn beside this one in the report
  bool mpi = false;                // the workers are the MPI job's other ranks
  std::vector<std::string> given;  // the options given on the command line
};

// The command that continues the run in `dir`, ready to paste into a shell.
std::string resume_hint(const std::string& dir) { return command_line({"rdopt", "solve", "--resume", dir}); }

// The run's settings, as its run.sqlite keeps them (so --resume needs no
// other option): written by SettingsWriter, read back by SettingsReader.
template <class V, class A>
void solve_settings(V& v, A& a) {
  v("method", a.method);
  v("problem_file", a.problem);  // absolute (open_store)
  v("trials", a.trials);
  v("structures", a.structures);
  v("time", a.time);
  v("seed", a.seed);
  v("workers", a.workers);
  v("batch", a.batch);
  v("starts", a.starts);
  v("ik_backend", a.ik_backend);
  v("nlp", a.nlp);
}

std::map<std::string, std::string> settings_of(const SolveArgs& a) {
  SolveArgs absolute = a;
  absolute.problem = std::filesystem::absolute(a.problem).string();
  SettingsWriter w;
  solve_settings(w, absolute);
  w.rows["kind"] = "solve";
  if (!a.against.empty()) w.rows["against"] = std::filesystem::absolute(a.against).string();  // optional
  return w.rows;
}

void print_summary(const problems::Problem& problem, const SolveArgs& a, const solver::SearchResult& s,
                   const solver::RunResult& front, int workers, const std::optional<solver::TwinFront>& twin) {
  const int batch = a.batch > 0 ? a.batch : solver::HybridOptions::default_batch(workers);
  std::printf("rdopt solve: %s on %s (%s), seed %llu, %d workers%s\n", a.method.c_str(), problem.name.c_str(),
              problem.source.c_str(), static_cast<unsigned long long>(a.seed), workers,
              s.structures.empty() ? "" : (", batch " + std::to_string(batch)).c_str());
  const double rate = s.wall_time_s > 0 ? static_cast<double>(s.trials.size()) / s.wall_time_s : 0;
  if (s.structures.empty()) {
    std::printf("trials       %zu (%lld distinct designs evaluated) in %.1f s, %.0f trials/s%s\n", s.trials.size(),
                s.evaluations, s.wall_time_s, rate, s.stopped_early ? " (interrupted)" : "");
  } else {
    std::printf(
        "structures   %lld solved, %lld screened, %lld gap fills, %lld polished; %zu designs evaluated in %.1f s%s\n",
        s.evaluations, s.screened, s.gap_fills, s.polished, s.trials.size(), s.wall_time_s,
        s.stopped_early ? " (interrupted)" : "");
  }
  if (s.from_store > 0) {
    std::printf("resumed      %lld %s taken from run.sqlite, not computed again\n", s.from_store,
                s.structures.empty() ? "evaluations" : "solves");
  }
  std::printf("time split   sampling %.2f s, evaluation %.2f s (%.1f%% of the wall time)\n", s.sampling_time_s,
              s.evaluation_time_s, s.wall_time_s > 0 ? 100.0 * s.evaluation_time_s / s.wall_time_s : 0.0);
  print_worker_usage(s);
  std::size_t inside = 0;
  for (const auto& d : front.designs) {
    inside += d.e_task < front.reference_point[0] && d.e_design < front.reference_point[1];
  }
  std::printf("front        %zu designs (%zu inside the reference box), hypervolume %.4f (reference point %g, %g)\n",
              front.designs.size(), inside, front.hypervolume, front.reference_point[0], front.reference_point[1]);
  if (front.designs.empty()) {
    std::printf("             (no %s finished within the %.1f s it ran: give a longer --time)\n",
                s.structures.empty() ? "trial" : "structure solve", s.wall_time_s);
  } else if (const auto ref = solver::reference_hypervolume(problem)) {
    std::printf("             %.2f %% of the reference front's %.4f (%s)\n", 100.0 * front.hypervolume / *ref, *ref,
                problem.reference_front.c_str());
  }
  if (twin) std::printf("against      %s\n", solver::twin_summary(*twin).c_str());
  std::printf("\n");
  std::printf("representatives: the best E_task per (DOF, prismatic or not) family on the front\n");
  std::printf("  %-3s %-8s %-8s %-4s %s%-12s %s\n", "", "E_task", "E_design", "DOF",
              constraint_heading(problem).c_str(), "modules", "lengths [m]");
  const auto reps = solver::representatives(front);
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const auto& d = front.designs[reps[k]];
    std::string lengths;
    for (double l : d.design.lengths) lengths += model::fixed(l, 3) + " ";
    std::printf("  %-3s %-8.4f %-8.4f %-4d %s%-12s %s\n", ("(" + solver::representative_label(k) + ")").c_str(),
                d.e_task, d.e_design, problem.catalog->joint_count(d.design.types),
                constraint_cells(problem, d).c_str(), problem.format(d.design.types).c_str(), lengths.c_str());
  }
}

solver::Method method_of(const SolveArgs& a) {
  const auto m = solver::method_from_string(a.method);
  if (!m) throw UserError("--method: unknown method '" + a.method + "' (expected: hybrid, blackbox)");
  return *m;
}

// The budget the options give (0: not given), or the method's default.
solver::Budget budget_of(const SolveArgs& a) {
  const solver::Method m = method_of(a);
  solver::Budget b;
  if (a.time > 0) b.seconds = a.time;
  b.count = m == solver::Method::kBlackBox ? a.trials : a.structures;
  return solver::budget_or_default(m, b);
}

// A larger --trials / --structures / --time of the kind the run has
// replaces the stored one; anything else is refused.
void raise_budget(const SolveArgs& asked, SolveArgs& a) {
  const bool blackbox = method_of(a) == solver::Method::kBlackBox;
  if (asked.trials_given && !blackbox) throw UserError("--trials is the blackbox budget; this is a hybrid run");
  if (asked.structures_given && blackbox) throw UserError("--structures is the hybrid budget; this is a blackbox run");
  auto raise = [](bool given, const std::string& name, auto& stored, auto wanted, const std::string& kind,
                  const std::string& unit) {
    if (!given) return;
    if (stored == 0) throw UserError("--resume: the run has no " + kind + " budget to raise; give no " + name);
    if (!(wanted > stored)) {
      throw UserError("--resume: " + name + " must be above the run's " + model::format_number(stored) + " " + unit +
                      " to extend it");
    }
    stored = wanted;
  };
  raise(asked.trials_given, "--trials", a.trials, asked.trials, "trial", "trials");
  raise(asked.structures_given, "--structures", a.structures, asked.structures, "structure", "structures");
  raise(asked.time_given, "--time", a.time, asked.time, "time", "s");
}

std::string progress_line(const SolveArgs& a, const solver::SearchProgress& p) {
  const std::string budget = p.budget_s > 0 ? "/" + model::fixed(p.budget_s, 0) + " s" : " s";
  const std::string count = std::to_string(p.trials) + (p.max_trials > 0 ? "/" + std::to_string(p.max_trials) : "");
  char line[200];
  std::snprintf(line, sizeof line, "  %6.1f%s  %s %s  front %zu  HV %.4f", p.elapsed_s, budget.c_str(),
                a.method == "hybrid" ? "structures" : "trials", count.c_str(), p.front_size, p.hypervolume);
  return line;
}

// "60 s", "70000 trials", "600 s, 150 structures", ...
std::string budget_text(const SolveArgs& a) {
  const solver::Budget b = budget_of(a);
  std::string text = b.seconds ? model::fixed(*b.seconds, 0) + " s" : "";
  const char* unit = method_of(a) == solver::Method::kBlackBox ? " trials" : " structures";
  if (b.count > 0) text += (text.empty() ? "" : ", ") + std::to_string(b.count) + unit;
  return text;
}

// A run folder's durable state and where an earlier session left it.
struct RunState {
  std::unique_ptr<RunStore> store;            // opened (and locked) once every check passed
  std::map<std::string, std::string> meta;    // a resumed run's stored settings
  double offset_s = 0;                        // wall time earlier sessions spent
  std::vector<solver::HistoryPoint> earlier;  // their history
  bool extend = false;                        // --resume with a larger budget
};

// --resume DIR: the stored settings replace `a`'s (a larger budget of the
// run's kind may extend it, also once complete: the replay then goes on as a
// run started with that budget would). Reads the store only: a refused
// resume touches nothing.
RunState resume_settings(SolveArgs& a) {
  if (!a.out.empty() && a.out != a.resume) throw UserError("--resume DIR continues DIR; give no --out");
  for (const std::string& o : a.given) {
    if (o != "--resume" && o != "--out" && o != "--trials" && o != "--structures" && o != "--time" && o != "--mpi") {
      throw UserError("--resume continues the run with the settings it was started with; give no " + o);
    }
  }
  // A run that has just started holds the lock before its store exists.
  if (const auto pid = RunStore::running(a.resume)) throw RunStore::in_use(a.resume, *pid);
  RunState run;
  const auto meta = RunStore::exists(a.resume) ? RunStore::read_meta(a.resume) : std::nullopt;
  if (!meta) throw UserError("--resume: " + a.resume + " holds no resumable run (no readable run.sqlite)");
  run.meta = *meta;
  if (run.meta["kind"] != "solve") throw UserError("--resume: " + a.resume + " is not a solve run");
  const SolveArgs asked = a;
  run.meta.try_emplace("batch", "0");  // a run from before --batch ran the default
  SettingsReader read(run.meta, a.resume);
  solve_settings(read, a);
  const solver::Budget in_force = budget_of(a);  // the stored budget, defaults applied
  a.time = in_force.seconds.value_or(a.time);
  (method_of(a) == solver::Method::kBlackBox ? a.trials : a.structures) = in_force.count;
  raise_budget(asked, a);
  run.extend = asked.trials_given || asked.structures_given || asked.time_given;
  if (run.extend && run.meta.count("compacted") && run.meta["compacted"] == "1") {
    throw UserError("--resume: the run in " + a.resume +
                    " was compacted (rdopt compact dropped the evaluations a "
                    "larger budget would replay); start a new run with that budget");
  }
  if (!run.extend && run.meta["complete"] == "1") {
    throw UserError("--resume: the run in " + a.resume + " is complete (look at it with: " +
                    command_line({"rdopt", "show", a.resume}) + "; or give a larger budget to extend it)");
  }
  a.trials_given = a.trials > 0;
  a.structures_given = a.structures > 0;
  a.time_given = a.time > 0;
  a.out = a.resume;
  if (run.meta.count("elapsed_s")) read("elapsed_s", run.offset_s);
  if (run.meta.count("against")) a.against = run.meta["against"];
  run.earlier = solver::read_history(std::filesystem::path(a.out) / "history.csv");
  return run;
}

// The options of one run, whichever way they came.
// The search's settings, checked and parsed once: the options a user gives
// (the run's own parts - workers, pool, store, progress - are search()'s).
solver::SearchOptions search_settings(const SolveArgs& a) {
  if (a.problem.empty()) throw UserError("--problem is required");
  if (a.out.empty()) throw UserError("--out is required");
  const solver::Method m = method_of(a);
  if (a.trials_given && a.trials <= 0) throw UserError("--trials must be positive, got " + std::to_string(a.trials));
  if (a.structures_given && a.structures <= 0) {
    throw UserError("--structures must be positive, got " + std::to_string(a.structures));
  }
  if (m == solver::Method::kHybrid && a.trials_given) {
    throw UserError("--trials is the blackbox budget; hybrid takes --structures or --time");
  }
  if (m == solver::Method::kBlackBox && a.structures_given) {
    throw UserError("--structures is the hybrid budget; blackbox takes --trials or --time");
  }
  if (a.time_given && !(a.time > 0)) throw UserError("--time must be positive, got " + model::fixed(a.time, 3));
  if (!budget_of(a).seconds && budget_of(a).count == 0) {
    throw UserError("--time " + model::format_number(a.time) + " is no time limit; give --" +
                    (m == solver::Method::kBlackBox ? "trials" : "structures") + " as well (or a finite --time)");
  }
  if (a.starts < 1) throw UserError("--starts must be at least 1");
  if (a.batch != 0 && m != solver::Method::kHybrid) throw UserError("--batch is the hybrid's; this is a blackbox run");
  solver::SearchOptions o;
  o.method = m;
  o.budget = budget_of(a);
  o.run.seed = a.seed;
  o.ik_starts = a.starts;
  o.ik_backend = parse_ik_backend(a.ik_backend);
  o.nlp = parse_nlp_path(a.nlp);
  o.batch = a.batch;
  return o;
}

// A new run's folder and store, or a resumed run's store (locked), with the
// larger budget of an extended one; written once the problem loaded (a failed
// extension leaves the run as it was). The problem file's content is hashed:
// a resumed run refuses an edited one.
void open_store(const SolveArgs& a, const problems::Problem& problem, RunState& run) {
  const std::string& hash = problem.content_hash;
  if (!run.meta.empty() && run.meta.count("problem_hash") && run.meta.at("problem_hash") != hash) {
    throw UserError("--resume: " + a.problem +
                    " has changed since the run started (its content hash differs); "
                    "restore it, or start a new run");
  }
  std::map<std::string, std::string> meta = settings_of(a);
  meta["complete"] = "0";
  meta["problem_hash"] = hash;
  if (run.meta.empty()) {
    solver::prepare_run_folder(a.out);
    solver::keep_problem_files(a.out, problem);
  }
  run.store = std::make_unique<RunStore>(a.out);
  if (!run.meta.empty()) run.store->check_integrity();
  if (run.meta.empty()) {
    meta["elapsed_s"] = "0";
    run.store->put_meta(meta);
  } else if (run.extend) {
    run.store->put_meta(meta);
  }
}

// The search, with progress on stderr, a snapshot of the run files every 10 s
// or more (a killed run keeps its last one) and Ctrl-C / SIGTERM stopping it
// after the generation in flight.
solver::SearchResult search(const problems::Problem& problem, const SolveArgs& a, solver::SearchOptions o, int workers,
                            RunState& run, solver::EvaluationStore& evaluations, solver::WorkerPool* pool) {
  ProgressPrinter progress(0.2, 30.0);
  double last_snapshot = 0, snapshot_interval = 10.0;
  // --time is the whole command's: the search leaves time for its files and report (~1 % and half a second).
  if (o.budget.seconds) *o.budget.seconds -= std::min(0.5 + 0.01 * *o.budget.seconds, 0.05 * *o.budget.seconds);
  o.run.workers = workers;
  o.run.store = &evaluations;
  o.run.pool = pool;
  o.run.elapsed_offset_s = run.offset_s;
  o.run.on_progress = [&](const solver::SearchProgress& p) {
    progress.update(p.elapsed_s, progress_line(a, p));
    // Snapshots take at most ~10% of the time (a long black-box run's trials.csv grows large).
    if (p.elapsed_s - last_snapshot >= snapshot_interval) {
      const auto t0 = std::chrono::steady_clock::now();
      const solver::SearchResult& state = p.state();
      solver::RunResult snapshot = state.to_run_result(problem, a.method, a.seed);
      snapshot.made_by = build_description();
      solver::write_run_files(a.out, snapshot, state);
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      last_snapshot = p.elapsed_s + took;
      snapshot_interval = std::max(10.0, 10.0 * took);
    }
    return !StopOnSignal::requested();
  };
  solver::SearchResult s;
  try {
    StopOnSignal stop;
    s = solver::run_search(problem, o);
  } catch (const solver::WorkerHung& e) {
    throw UserError(std::string(e.what()) + "; the run in " + a.out + " is kept resumable (" + resume_hint(a.out) +
                    " continues it)");
  } catch (const StoreDamaged& e) {
    throw StoreDamaged(std::string(e.what()) + " (the " + a.method + " run of problem '" + problem.name +
                       "'); the resume stopped there");
  }
  progress.finish();
  return s;
}

// The run's files, its report and the summary; the store says whether the run is complete.
void finish_run(const problems::Problem& problem, const SolveArgs& a, int workers, RunState& run,
                solver::SearchResult& s, const SqliteEvaluationStore& evaluations,
                const std::optional<solver::TwinFront>& twin) {
  // A resumed run keeps its earlier history; the replayed part is not repeated.
  if (!run.earlier.empty()) {
    std::vector<solver::HistoryPoint> merged = run.earlier;
    for (const auto& h : s.history) {
      if (h.trials > run.earlier.back().trials) merged.push_back(h);
    }
    s.history = std::move(merged);
  }
  std::map<std::string, std::string> meta = worker_usage_meta(s);
  meta["elapsed_s"] = model::fixed(evaluations.elapsed(), 3);
  run.store->put_meta(meta);
  solver::RunResult front = s.to_run_result(problem, a.method, a.seed);
  front.made_by = build_description();
  write_outputs_then_mark_complete(*run.store, a.out, !s.stopped_early, resume_hint(a.out), [&] {
    solver::write_run_files(a.out, front, s);
    solver::write_report(
        a.out, problem, front, s.trials,
        {a.method, budget_text(a), a.seed, solver::reference_hypervolume(problem),
         solver::urdf_files_names().at(a.urdf), !s.stopped_early, resume_hint(a.out), rsvg_convert, twin});
  });
  print_summary(problem, a, s, front, workers, twin);
  std::printf("\nwrote        %s\n", solver::written_outputs(a.out).c_str());
}

// A resumed run's problem: the run folder's own copy (a run made before
// runs kept one: the file it names), unless the user has edited the
// original since.
problems::Problem resumed_problem(const SolveArgs& a) {
  std::optional<problems::Problem> kept = solver::load_kept_problem(a.resume);
  if (!kept) return load_problem_or_fail(a.problem);
  if (const std::string changed = solver::changed_original(a.resume); !changed.empty()) {
    throw UserError("--resume: " + changed + " has changed since the run started (the run keeps its copy in " +
                    solver::kept_problem_folder(a.resume).string() + "); restore it, or start a new run");
  }
  return *kept;
}

// Under --mpi the workers are the MPI job's other ranks, as many as a
// local run's --workers (so both give the same front); a resumed run needs
// as many as it started with.
std::unique_ptr<solver::mpi::MpiPool> mpi_workers(SolveArgs& a, const problems::Problem& problem, bool resumed) {
  if (!a.mpi) return nullptr;
  const int ranks = mpi_session()->size() - 1;
  if (resumed && a.workers != ranks) {
    throw UserError("--resume --mpi: the run in " + a.resume + " was started with " + std::to_string(a.workers) +
                    " workers; resume it under mpirun -np " + std::to_string(a.workers + 1) +
                    " (or without --mpi, on local workers)");
  }
  if (!resumed && a.workers != 0) {
    throw UserError("--workers: under --mpi the workers are the MPI job's ranks 1..K-1; give mpirun -np K instead");
  }
  a.workers = ranks;
  const std::string resume =
      command_line({"mpirun", "-np", std::to_string(ranks + 1), "rdopt", "solve", "--resume", a.out, "--mpi"}) +
      " (or on local workers: " + resume_hint(a.out) + ")";
  announce_mpi_resume(a.out, resume);
  StopOnSignal::exit_at_once(
      "rdopt: error: rank 0 was stopped by a signal (mpirun ends every rank when one dies); "
      "every reply received is in " +
      a.out + "/run.sqlite; continue it with: " + resume);
  return make_mpi_pool(problem, resumed ? a.resume : "", solver::ProcessPool::kDefaultSilenceLimitS);
}

void run_solve(SolveArgs a) {
  RunState run = a.resume.empty() ? RunState{} : resume_settings(a);
  const solver::SearchOptions settings = search_settings(a);
  const problems::Problem problem = a.resume.empty() ? load_problem_or_fail(a.problem) : resumed_problem(a);
  check_ik_backend(settings.ik_backend, problem, problem.source);
  std::unique_ptr<solver::mpi::MpiPool> pool = mpi_workers(a, problem, !a.resume.empty());
  const int workers = resolve_workers(a.workers);
  const std::optional<solver::TwinFront> twin =
      a.against.empty() ? std::nullopt : std::optional(load_twin_front(problem, a.against));
  open_store(a, problem, run);
  SqliteEvaluationStore evaluations(*run.store, run.offset_s);
  solver::SearchResult s = search(problem, a, settings, workers, run, evaluations, pool.get());
  finish_run(problem, a, workers, run, s, evaluations, twin);
  if (pool) {
    print_mpi_stats(*pool, s.wall_time_s);
    run.store->put_meta(mpi_stats_meta(*pool, s.wall_time_s));
  }
}

}  // namespace

void add_solve_command(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand("solve", "Find the Pareto front of a problem and write it into a run folder");
  cmd->add_option("--method", args->method,
                  "Search method: hybrid (genetic search over structures, each solved as one least squares over its "
                  "lengths and every target's joints) or blackbox (the paper's NSGA-II with per-pose IK)")
      ->capture_default_str();
  cmd->add_option("--problem", args->problem, "Problem file (YAML)");
  cmd->add_option("--out", args->out, "Run folder to create (must not hold a run)");
  cmd->add_option("--resume", args->resume,
                  "Continue the interrupted (even killed) run in this folder with its settings; with a larger "
                  "--trials, --structures or --time, extend it (also once complete)");
  CLI::Option* trials =
      cmd->add_option("--trials", args->trials, "Trial budget (blackbox; default 70000 without --time)")->check(kCount);
  CLI::Option* time = cmd->add_option("--time", args->time,
                                      "Wall-clock budget in seconds (hybrid default: 60; inf or 1e9 and more: none)");
  CLI::Option* structures =
      cmd->add_option("--structures", args->structures, "Structure budget (hybrid)")->check(kCount);
  cmd->add_option("--seed", args->seed, "Seed")->check(kSeed)->capture_default_str();
  cmd->add_option("--urdf", args->urdf,
                  "URDF files beside the report: all, representatives or none (rdopt export writes any design's)")
      ->check(CLI::IsMember({"all", "representatives", "none"}))
      ->capture_default_str();
  cmd->add_option("--workers", args->workers,
                  "Workers, 1-256: processes for the hybrid, threads for the black box (default: one per core)");
  cmd->add_option("--batch", args->batch,
                  "Hybrid: structures per generation (default: 4 per worker, >= 8); fixes the front for any --workers")
      ->check(kCount);
  cmd->add_option("--starts", args->starts, "Most IK starts per target (1-10000)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--ik-backend", args->ik_backend,
                  "Per-pose IK: lm (rdopt's) or ceres (the reference; it holds no torque limits or clearances)")
      ->capture_default_str();
  cmd->add_option("--against", args->against,
                  "Another run (its folder or front file) on the same targets, e.g. the task without its limits: "
                  "the report draws its front beside this one and counts its designs this problem's limits break");
  cmd->add_flag("--mpi", args->mpi,
                "Run under mpirun: rank 0 searches, ranks 1..K-1 are its workers (the front of --workers K-1)");
  cmd->add_option("--nlp", args->nlp,
                  "The hybrid's least-squares solver: sparse (projected Levenberg-Marquardt, Schur complement), ipopt "
                  "(one NLP per batch) or auto (sparse: measured faster at every target count)")
      ->capture_default_str();
  cmd->footer(
      "Examples:\n"
      "  rdopt solve --problem problems/arm.yaml --time 60 --out runs/arm\n"
      "  rdopt solve --method blackbox --problem problems/arm.yaml --trials 70000 --seed 1 \\\n"
      "              --out runs/arm-bb\n"
      "  rdopt solve --problem problems/shelf-load.yaml --time 60 --against runs/shelf-free --out runs/shelf\n"
      "  rdopt solve --resume runs/arm\n"
      "  rdopt solve --resume runs/arm-bb --trials 100000\n"
      "  mpirun -np 3 rdopt solve --problem problems/arm.yaml --structures 300 --out runs/arm-mpi --mpi\n");
  cmd->callback([args, cmd, trials, time, structures] {
    args->given.clear();
    for (const CLI::Option* o : cmd->get_options()) {
      if (o->count() > 0) args->given.push_back(o->get_name());
    }
    args->trials_given = trials->count() > 0;
    args->time_given = time->count() > 0;
    args->structures_given = structures->count() > 0;
    run_solve(*args);
  });
}

}  // namespace rdopt::cli
