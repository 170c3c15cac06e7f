// rdopt enumerate: the reference front of a problem by solving every canonical
// structure (thoroughly), resumable through the run's SQLite store.

#include <cstdio>
#include <memory>

#include "rdopt/model/format.hpp"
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
#include "rdopt/solver/parallel/process_pool.hpp"
#include "rdopt/solver/search/enumerate.hpp"
#include "rdopt/solver/search/hybrid.hpp"
#include "rdopt/problems/text_file.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace rdopt::cli {

namespace {

struct EnumerateArgs {
  std::string problem;
  std::string urdf = "representatives";
  std::string out;
  int workers = 0;
  std::uint64_t seed = 1;
  bool resume = false;
  bool fast = false;
  int batch = 32;
  bool no_spares = false;
  bool no_relaxation = false;
  std::vector<std::string> bound_fronts;  // CSV fronts whose points prune as the run's front does
  int fill_rounds = 50;
  bool mpi = false;  // the workers are the MPI job's other ranks
  std::string part;  // "K/N": part K (1-based) of N; empty: the whole enumeration
  int part_index = 0, parts = 1;
};

// "K/N" with 1 <= K <= N <= 100000 into (K - 1, N).
void parse_part(EnumerateArgs& a) {
  if (a.part.empty()) return;
  std::size_t k_end = 0, n_end = 0;
  const std::size_t slash = a.part.find('/');
  bool ok = slash != std::string::npos && slash > 0 && slash + 1 < a.part.size();
  long k = 0, n = 0;
  if (ok) {
    try {
      k = std::stol(a.part.substr(0, slash), &k_end);
      n = std::stol(a.part.substr(slash + 1), &n_end);
    } catch (const std::exception&) {
      ok = false;
    }
  }
  ok = ok && k_end == slash && n_end == a.part.size() - slash - 1 && n >= 1 && n <= 100000 && k >= 1 && k <= n;
  if (!ok) throw UserError("--part: '" + a.part + "' is not K/N with 1 <= K <= N <= 100000 (e.g. 3/8)");
  a.part_index = static_cast<int>(k - 1);
  a.parts = static_cast<int>(n);
}

// The settings that make an enumeration's front, as its run.sqlite keeps
// them: a resume must be given the same (RunStore::resume_command says them).
template <class V, class A>
void enumerate_settings(V& v, A& a) {
  v("fast", a.fast);
  v("seed", a.seed);
  v("part", a.part);
}

std::map<std::string, std::string> settings_of(const EnumerateArgs& a) {
  SettingsWriter w;
  enumerate_settings(w, a);
  return w.rows;
}

// "--fast", "--seed 3", "--part 1/2" (and "no --fast", "no --part") as a user gives them.
std::string as_given(const EnumerateArgs& a, const std::string& name) {
  if (name == "fast") return a.fast ? "--fast" : "no --fast";
  if (name == "seed") return "--seed " + std::to_string(a.seed);
  return a.part.empty() ? "no --part" : "--part " + a.part;
}

// A resume is checked on the store read-only: a refused one touches nothing.
// A new run gets its folder.
void check_resume_or_prepare(const EnumerateArgs& a, const problems::Problem& problem) {
  const std::filesystem::path dir = a.out;
  if (!a.resume) {
    solver::prepare_run_folder(dir);
    solver::keep_problem_files(dir, problem);
    return;
  }
  const auto meta = RunStore::exists(dir) ? RunStore::read_meta(dir) : std::nullopt;
  if (!meta) throw UserError("--resume: " + dir.string() + " holds no run (no readable run.sqlite)");
  const auto get = [&](const char* k) { return meta->count(k) ? meta->at(k) : std::string(); };
  if (get("kind") != "enumerate") throw UserError("--resume: " + dir.string() + " holds a '" + get("kind") + "' run");
  if (get("problem") != problem.name) {
    throw UserError("--resume: " + dir.string() + " is a run of problem '" + get("problem") + "', not '" +
                    problem.name + "'");
  }
  if (!get("problem_hash").empty() && get("problem_hash") != problem.content_hash) {
    throw UserError("--resume: " + a.problem +
                    " has changed since the run started (its content hash differs); "
                    "restore it, or start a new run");
  }
  if (get("complete") == "1") {
    throw UserError("--resume: the enumeration in " + dir.string() +
                    " is complete; look at it with: " + command_line({"rdopt", "show", dir.string()}));
  }
  EnumerateArgs started = a;
  SettingsReader read(*meta, dir.string());
  enumerate_settings(read, started);
  for (const auto& [name, text] : settings_of(a)) {
    if (meta->at(name) != text) {
      throw UserError("--resume: the run was started with " + as_given(started, name) + ", not " + as_given(a, name) +
                      " (they make its front)");
    }
  }
}

// What earlier sessions of the run spent.
double elapsed_before(const RunStore& store, const std::string& dir) {
  try {
    return std::stod(store.meta("elapsed_s").value_or("0"));
  } catch (const std::exception&) {
    throw UserError("--resume: " + dir + "/run.sqlite has a bad setting 'elapsed_s': '" +
                    store.meta("elapsed_s").value_or("") + "'");
  }
}

// The points of the --bound-front files (CSV fronts, bench/merge_fronts.py).
std::vector<solver::Point2> bound_points(const EnumerateArgs& a) {
  std::vector<solver::Point2> points;
  for (const std::string& file : a.bound_fronts) {
    std::string text;
    try {
      text = problems::read_result_file(file, problems::kMaxResultBytes);
    } catch (const problems::FileError& e) {
      throw UserError(std::string("--bound-front: ") + e.what());
    }
    const std::optional<std::vector<solver::Point2>> front = solver::csv_front_points(text);
    if (!front) {
      throw UserError("--bound-front: " + file +
                      " is not a front of points (a CSV header naming e_task and e_design, then one row of finite "
                      "numbers per design, as bench/merge_fronts.py writes)");
    }
    points.insert(points.end(), front->begin(), front->end());
  }
  return points;
}

solver::EnumerateOptions enumerate_options(const EnumerateArgs& a) {
  solver::EnumerateOptions o;
  o.run.workers = resolve_workers(a.workers);
  o.run.seed = a.seed;
  o.part = a.part_index;
  o.parts = a.parts;
  o.batch = a.batch;
  o.spares = !a.no_spares;
  o.relaxation_bound = !a.no_relaxation;
  o.bound_front = bound_points(a);
  o.fill_rounds = a.fill_rounds;
  if (a.fast) {
    o.solve = solver::HybridOptions{}.solve;
    o.polish = solver::HybridOptions{}.polish;
  }
  return o;
}

// The MPI job's other ranks as the workers; a signal to rank 0 ends at once.
std::unique_ptr<solver::mpi::MpiPool> mpi_workers(const EnumerateArgs& a, const problems::Problem& problem,
                                                  solver::EnumerateOptions& o) {
  const std::string resume =
      "mpirun ... " + command_line({"rdopt", "enumerate", "--problem", a.problem, "--out", a.out, "--resume", "--mpi"});
  announce_mpi_resume(a.out, resume);
  StopOnSignal::exit_at_once(
      "rdopt: error: rank 0 was stopped by a signal (mpirun ends every rank when one dies); "
      "every reply received is in " +
      a.out + "/run.sqlite; continue it with: " + resume);
  auto pool = make_mpi_pool(problem, "", o.run.worker_silence_limit_s);
  o.run.workers = pool->size();
  o.run.pool = pool.get();
  return pool;
}

// The enumeration with progress on stderr; a hung worker or a damaged store
// ends it with one line, the run kept resumable.
solver::EnumerationResult enumerate(const problems::Problem& problem, solver::EnumerateOptions& o,
                                    const std::string& dir) {
  ProgressPrinter progress(0.5, 30.0);
  o.run.on_progress = [&](const solver::SearchProgress& p) {
    // A resumed run replays its stored structures first: say so, or a slow log looks like a run solving anew.
    const long long stored = p.from_store;
    const std::string from_store = stored > 0 ? " (" + std::to_string(stored) + " from the store)" : "";
    char line[200];
    std::snprintf(line, sizeof line, "  %7.1f s  structures %lld/%lld%s  front %zu  HV %.4f", p.elapsed_s, p.trials,
                  p.max_trials, from_store.c_str(), p.front_size, p.hypervolume);
    progress.update(p.elapsed_s, line);
    return !StopOnSignal::requested();
  };
  solver::EnumerationResult r;
  try {
    StopOnSignal stop;
    r = solver::enumerate_structures(problem, o);
  } catch (const solver::WorkerHung& e) {
    throw UserError(std::string(e.what()) + "; the run in " + dir + " is kept resumable (" +
                    RunStore::resume_command(dir) + " continues it)");
  } catch (const StoreDamaged& e) {
    throw StoreDamaged(std::string(e.what()) + " (the enumeration of problem '" + problem.name +
                       "'); the resume stopped there");
  }
  progress.finish();
  return r;
}

void print_summary(const EnumerateArgs& a, const problems::Problem& problem, const solver::EnumerateOptions& o,
                   const solver::EnumerationResult& r, const solver::RunResult& front) {
  std::printf("rdopt enumerate: %s (%s), %s structure solves, %d workers\n", problem.name.c_str(),
              problem.source.c_str(), a.fast ? "fast" : "thorough", o.run.workers);
  if (a.parts > 1)
    std::printf("part         %s: %zu of the %zu canonical structures\n", a.part.c_str(), r.in_part, r.total);
  std::printf(
      "structures   %zu %s: %zu solved now, %zu from the store, %zu pruned (best conceivable point dominated or "
      "outside the reference box)\n",
      r.in_part, a.parts > 1 ? "in the part" : "canonical", r.solved, r.resumed, r.pruned);
  if (o.relaxation_bound && !problem.workcell.empty()) {
    std::printf("relaxation   %zu more pruned: solved without the workcell, the front dominates them\n",
                r.pruned_by_relaxation);
  }
  if (r.spares_run > 0) {
    std::printf("spares       %lld structures solved ahead by otherwise idle workers, %lld of them used\n",
                r.spares_run, r.spares_used);
  }
  std::printf("time         %.1f s now, %.1f s in all%s\n", r.search.wall_time_s, front.wall_time_s,
              r.complete ? "" : " - interrupted: continue with --resume");
  std::printf("gap filling  %d rounds (of at most %d), %zu front structures polished", r.fill_rounds, o.fill_rounds,
              r.polished);
  if (r.fills_resumed > 0) std::printf(", %zu jobs from the store", r.fills_resumed);
  std::printf("\n");
  std::printf("front        %zu designs, hypervolume %.4f\n", front.designs.size(), front.hypervolume);
  std::printf("wrote        %s\n", solver::written_outputs(a.out).c_str());
}

void run_enumerate(const EnumerateArgs& a) {
  const problems::Problem problem = load_problem_or_fail(a.problem);
  if (problem.num_modules > 10) {
    throw UserError(a.problem + ": " + std::to_string(problem.num_modules) +
                    " modules; enumerate lists all 6^N genomes, for problems of at most 10 modules (solve takes any)");
  }
  const std::filesystem::path dir = a.out;
  solver::EnumerateOptions o = enumerate_options(a);  // its --bound-front files read before any folder is made
  check_resume_or_prepare(a, problem);
  RunStore store(dir);
  if (a.resume) store.check_integrity();
  if (!a.resume) {
    std::map<std::string, std::string> meta = settings_of(a);
    meta.insert({{"kind", "enumerate"},
                 {"problem", problem.name},
                 {"problem_file", a.problem},
                 {"problem_hash", problem.content_hash}});
    store.put_meta(meta);
  }
  std::unique_ptr<solver::mpi::MpiPool> pool = a.mpi ? mpi_workers(a, problem, o) : nullptr;
  const double before = elapsed_before(store, dir.string());
  SqliteEvaluationStore evaluations(store, before);  // a resumed run takes every stored reply
  o.run.store = &evaluations;
  solver::EnumerationResult r = enumerate(problem, o, dir.string());

  if (a.resume) {
    // The earlier sessions' history, then this one's on the same clock.
    std::vector<solver::HistoryPoint> merged = solver::read_history(dir / "history.csv");
    for (solver::HistoryPoint h : r.search.history) {
      h.elapsed_s += before;
      merged.push_back(h);
    }
    r.search.history = std::move(merged);
  }
  store.put_meta({{"elapsed_s", model::fixed(before + r.search.wall_time_s, 3)}});
  solver::RunResult front = r.search.to_run_result(problem, "enumerate", a.seed);
  front.wall_time_s = before + r.search.wall_time_s;
  front.made_by = build_description();
  write_outputs_then_mark_complete(store, dir, r.complete, RunStore::resume_command(dir), [&] {
    solver::write_run_files(dir, front, r.search);
    const std::string what =
        a.parts > 1 ? "part " + a.part + " of the canonical structures" : "every canonical structure";
    solver::write_report(dir, problem, front, r.search.trials,
                         {"enumerate", what, a.seed, std::nullopt, solver::urdf_files_names().at(a.urdf), r.complete,
                          RunStore::resume_command(dir), rsvg_convert});
  });
  print_summary(a, problem, o, r, front);
  print_worker_usage(r.search);
  store.put_meta(worker_usage_meta(r.search));
  if (pool) {
    print_mpi_stats(*pool, r.search.wall_time_s);
    store.put_meta(mpi_stats_meta(*pool, r.search.wall_time_s));
  }
}

}  // namespace

void add_enumerate_command(CLI::App& app) {
  auto args = std::make_shared<EnumerateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "enumerate", "Reference front: solve every canonical structure thoroughly (resumable with --resume)");
  cmd->add_option("--problem", args->problem, "Problem file (YAML)")->required();
  cmd->add_option("--out", args->out, "Run folder (must not hold a run unless --resume)")->required();
  cmd->add_option("--workers", args->workers, "Worker processes, 1-256 (default: one per core)");
  cmd->add_option("--seed", args->seed, "Seed")->check(kSeed)->capture_default_str();
  cmd->add_option("--urdf", args->urdf,
                  "URDF files beside the report: all, representatives or none (rdopt export writes any design's)")
      ->check(CLI::IsMember({"all", "representatives", "none"}))
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "Continue the interrupted run in --out");
  cmd->add_flag("--mpi", args->mpi, "Run under mpirun: rank 0 enumerates, ranks 1..K-1 are its workers");
  cmd->add_option("--part", args->part,
                  "Enumerate part K of N only (every N-th structure, from the K-th); the union of the N parts' fronts "
                  "is the reference (bench/merge_fronts.py)");
  cmd->add_flag("--fast", args->fast, "The search's inner settings instead of the thorough ones");
  cmd->add_option("--batch", args->batch,
                  "Structures per batch (on more than 8 workers give 4 per worker, or workers idle)")
      ->capture_default_str();
  cmd->add_flag(
      "--no-spares", args->no_spares,
      "Idle workers wait for a batch's slowest structure instead of solving the next batch's ahead (same front)");
  cmd->add_flag("--no-relaxation", args->no_relaxation,
                "With a workcell, solve every structure the bound leaves with its obstacles, instead of pruning "
                "those whose front without the workcell the front dominates");
  cmd->add_option("--bound-front", args->bound_fronts,
                  "CSV fronts of this problem's designs found elsewhere (other parts' kept fronts): the bounds prune "
                  "by their points as by the run's own front, so the union of the fronts is the same; give the same "
                  "files when resuming");
  cmd->add_option("--fill-rounds", args->fill_rounds, "Gap-filling rounds at the end, at most")->capture_default_str();
  cmd->footer(
      "Examples:\n"
      "  rdopt enumerate --problem problems/arm.yaml --workers 2 --out runs/arm-reference\n"
      "  rdopt enumerate --problem problems/arm.yaml --workers 2 --out runs/arm-reference --resume\n"
      "  mpirun -np 9 rdopt enumerate --problem problems/arm.yaml --out runs/arm-reference --mpi\n"
      "  rdopt enumerate --problem problems/arm7.yaml --workers 2 --part 3/8 --out runs/arm7-part3\n");
  cmd->callback([args] {
    if (args->batch < 1) throw UserError("--batch must be at least 1");
    parse_part(*args);
    resolve_workers(args->workers);  // before the run folder is made
    if (args->mpi && args->workers != 0) {
      throw UserError("--workers: under --mpi the workers are the MPI job's ranks 1..K-1; give mpirun -np K instead");
    }
    if (args->fill_rounds < 0) throw UserError("--fill-rounds must not be negative");
    run_enumerate(*args);
  });
}

}  // namespace rdopt::cli
