#include "cli/load_front.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/common.hpp"
#include "rdopt/solver/run/run_inputs.hpp"
#include "cli/run_store.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/problems/text_file.hpp"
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
  std::optional<problems::Problem> kept = solver::load_kept_problem(folder);
  if (kept && !named.hash.empty() && named.hash != kept->content_hash) kept.reset();
  const std::string expected = kept ? kept->content_hash : named.hash;
  if (!problem_file.empty()) {
    out.problem = load_problem_or_fail(problem_file);
  } else if (kept) {
    out.problem = std::move(*kept);
    out.kept_copy = solver::kept_problem_folder(folder).string();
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
    mismatch = solver::problem_mismatch(out.problem, f.string(), expected) +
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

solver::TwinFront load_twin_front(const problems::Problem& problem, const std::string& folder_or_file) {
  const Front other = load_front(folder_or_file);
  try {
    return solver::twin_front(problem, other.run, folder_or_file);
  } catch (const std::invalid_argument& e) {
    throw UserError(std::string("--against ") + e.what());
  }
}

}  // namespace rdopt::cli
