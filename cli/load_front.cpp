#include "cli/run_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/build_commit.hpp"
#include "cli/common.hpp"
#include "cli/run_inputs.hpp"
#include "cli/run_store.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/problems/text_file.hpp"
#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace rdopt::cli {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  try {
    return problems::read_result_file(p, problems::kMaxResultBytes);
  } catch (const problems::FileError& e) {
    throw UserError(e.what());
  }
}

void prepare_run_folder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw UserError("--out " + dir.string() + " exists and is not a folder");
  }
  for (const char* f : {"front.json", kTargetsFile, "trials.csv", "history.csv", "structures.csv", "run.sqlite"}) {
    if (fs::exists(dir / f, ec)) {
      throw UserError("--out " + dir.string() + " already holds a run (" + f + "); choose another folder");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw UserError("--out " + dir.string() + ": cannot create the folder: " + ec.message());
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw UserError("--out " + dir.string() + ": the folder is not writable");
  }
}

std::string trials_csv(const model::Catalog& catalog, const std::vector<solver::TrialRecord>& trials) {
  std::string s = "trial,generation,modules";
  const std::size_t n = trials.empty() ? 0 : trials.front().design.lengths.size();
  for (std::size_t i = 1; i <= n; ++i) s += ",L" + std::to_string(i);
  s += ",e_task,e_design,elapsed_s,cached\n";
  for (const auto& t : trials) {
    s += std::to_string(t.number) + "," + std::to_string(t.generation) + "," + catalog.format(t.design.types);
    for (double l : t.design.lengths) s += "," + model::format_number(l);
    s += "," + model::format_number(t.e_task) + "," + model::format_number(t.e_design) + "," + fixed(t.elapsed_s, 6) +
         "," + (t.cached ? "1" : "0") + "\n";
  }
  return s;
}

namespace {
// history.csv's columns, as written and read back (a resumed run merges its history).
constexpr const char* kHistoryHeader = "elapsed_s,trials,evaluations,hypervolume\n";
}  // namespace

std::string history_csv(const std::vector<solver::HistoryPoint>& history) {
  std::string s = kHistoryHeader;
  for (const auto& h : history) {
    s += fixed(h.elapsed_s, 6) + "," + std::to_string(h.trials) + "," + std::to_string(h.evaluations) + "," +
         model::format_number(h.hypervolume) + "\n";
  }
  return s;
}

std::string structures_csv(const std::vector<solver::StructureRecord>& structures) {
  std::string s =
      "structure,generation,genome,canonical,dof,points,best_e_task,min_e_design,contribution,nlp_solves,"
      "solve_ms,elapsed_s,timed_out\n";
  for (const auto& r : structures) {
    s += std::to_string(r.number) + "," + std::to_string(r.generation) + "," + r.genome + "," + r.canonical + "," +
         std::to_string(r.dof) + "," + std::to_string(r.points) + "," + model::format_number(r.best_e_task) + "," +
         model::format_number(r.min_e_design) + "," + model::format_number(r.contribution) + "," +
         std::to_string(r.nlp_solves) + "," + fixed(r.solve_s * 1e3, 2) + "," + fixed(r.elapsed_s, 3) + "," +
         (r.timed_out ? "1" : "0") + "\n";
  }
  return s;
}

void write_run_files(const fs::path& dir, solver::RunResult front, const solver::SearchResult& search) {
  front.made_by = build_description();
  write_file_atomic(dir / "trials.csv", trials_csv(*front.catalog, search.trials));
  write_file_atomic(dir / "history.csv", history_csv(search.history));
  if (!search.structures.empty()) write_file_atomic(dir / "structures.csv", structures_csv(search.structures));
  // A large front's per-target values go beside it in binary (docs/spec.md):
  // as JSON text, 100,000 targets of 25 designs were 305 MB.
  std::size_t values = 0;
  for (const solver::DesignResult& d : front.designs) {
    for (const solver::TargetResult& t : d.targets) values += 1 + static_cast<std::size_t>(t.q.size());
  }
  std::error_code ec;
  if (values > kInlineTargetValues) {
    solver::TargetsFile targets{kTargetsFile, {}};
    const std::string text = solver::to_json(front, &targets);
    write_file_atomic(dir / kTargetsFile, targets.bytes);
    write_file_atomic(dir / "front.json", text);
  } else {
    write_file_atomic(dir / "front.json", solver::to_json(front));
    fs::remove(dir / kTargetsFile, ec);  // an earlier snapshot's
  }
}

std::string written_outputs(const fs::path& dir) {
  std::string list;
  for (const char* name : {"front.json", kTargetsFile, "trials.csv", "history.csv", "structures.csv", "report.html",
                           "front.svg", "front.png", "designs/", "urdf/", "problem/", "run.sqlite"}) {
    std::string entry = name;
    const bool folder = entry.back() == '/';
    if (folder) entry.pop_back();
    std::error_code ec;
    if (folder ? !fs::is_directory(dir / entry, ec) : !fs::is_regular_file(dir / entry, ec)) continue;
    list += (list.empty() ? "" : ",") + std::string(name);
  }
  return dir.string() + "/{" + list + "}";
}

std::vector<solver::HistoryPoint> read_history(const std::filesystem::path& file) {
  std::vector<solver::HistoryPoint> out;
  std::error_code ec;
  if (!fs::exists(file, ec)) return out;
  const std::string text = read_text(file);
  if (text.rfind(kHistoryHeader, 0) != 0) return out;
  std::istringstream in(text.substr(std::string(kHistoryHeader).size()));
  std::string line;
  while (std::getline(in, line)) {
    solver::HistoryPoint h;
    if (std::sscanf(line.c_str(), "%lf,%lld,%lld,%lf", &h.elapsed_s, &h.trials, &h.evaluations, &h.hypervolume) != 4)
      break;
    out.push_back(h);
  }
  return out;
}

Front load_front(const std::string& given, const std::string& problem_file, OtherProblem other) {
  if (given.empty()) throw UserError("give a run folder or a front.json");
  std::error_code ec;
  const bool file = fs::is_regular_file(given, ec);
  const fs::path dir = file ? fs::path(given).parent_path() : fs::path(given);
  const fs::path f = file ? fs::path(given) : dir / "front.json";
  if (!fs::exists(given, ec)) throw UserError(given + ": no such file or folder");
  if (!file && !fs::is_directory(given, ec)) throw UserError(given + ": is not a regular file or a folder");
  if (!fs::exists(f, ec)) {
    if (const auto pid = RunStore::running(dir)) {
      throw UserError(given + ": no front.json yet: the run (process " + *pid + ") writes its first snapshot 10 s in");
    }
    if (const std::string resume = RunStore::resume_command(dir); !resume.empty()) {
      throw UserError(
          given + ": no front.json yet (the run was stopped before its first snapshot); continue it with: " + resume);
    }
    throw UserError(given + ": no front.json (not a run folder, or nothing written yet)");
  }
  const fs::path folder = dir.empty() ? fs::path(".") : dir;
  const std::string text = read_text(f);
  solver::ProblemReference named;
  try {
    named = solver::result_problem(text);
  } catch (const std::invalid_argument& e) {
    throw UserError(f.string() + ": " + e.what());
  }
  Front out{folder, {}, {}, "", ""};
  // The run folder's own copy, if it has one and the front is of it.
  std::optional<problems::Problem> kept = load_kept_problem(folder);
  if (kept && !named.hash.empty() && named.hash != kept->content_hash) kept.reset();
  const std::string expected = kept ? kept->content_hash : named.hash;
  if (!problem_file.empty()) {
    out.problem = load_problem_or_fail(problem_file);
  } else if (kept) {
    out.problem = std::move(*kept);
    out.kept_copy = kept_problem_folder(folder).string();
  } else {
    if (named.file.empty()) throw UserError(f.string() + ": the run does not name its problem file; pass --problem");
    solver::RunResult probe;
    probe.problem_file = named.file;
    out.problem = load_problem_or_fail(locate_problem_file(probe, folder));
  }
  // Another root or chain axis would give wrong poses silently.
  std::string mismatch;
  if (!named.name.empty() && out.problem.name != named.name) {
    mismatch = out.problem.source + " is problem '" + out.problem.name + "', the run is for '" + named.name + "'";
  } else if (!expected.empty() && out.problem.content_hash != expected) {
    mismatch = problem_mismatch(out.problem, f.string(), expected) +
               (problem_file.empty() ? "; pass the problem it was solved on with --problem" : "");
  }
  if (!mismatch.empty() && (other == OtherProblem::kRefuse || problem_file.empty())) throw UserError(mismatch);
  out.note = mismatch;
  try {
    out.run = solver::run_result_from_json(text, out.problem.catalog, [&](const std::string& name) {
      const fs::path file = f.parent_path() / fs::path(name).filename();  // beside it, never elsewhere
      try {
        return problems::read_regular_file(file, problems::kMaxResultBytes);
      } catch (const problems::FileError& e) {
        throw std::invalid_argument(e.what());
      }
    });
  } catch (const std::invalid_argument& e) {
    throw UserError(f.string() + ": " + e.what());
  }
  return out;
}

std::string locate_problem_file(const solver::RunResult& run, const fs::path& dir) {
  const fs::path p = run.problem_file;
  if (p.empty() || p.is_absolute() || fs::exists(p)) return run.problem_file;
  std::error_code ec;
  for (fs::path up = fs::absolute(dir, ec); !ec && !up.empty(); up = up.parent_path()) {
    if (fs::exists(up / p)) return (up / p).string();
    if (up == up.parent_path()) break;
  }
  return run.problem_file;
}

}  // namespace rdopt::cli
