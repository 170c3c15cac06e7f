// rdopt verify: recomputes a result file's errors by FK and checks them.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/load_front.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/solver/run/run_folder.hpp"
#include "rdopt/solver/front/verify.hpp"

namespace rdopt::cli {

namespace {

struct VerifyArgs {
  std::string file;
  std::string problem;
  double tolerance = 1e-9;
};

class VerifyFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void run_verify(const VerifyArgs& a) {
  const Front front = load_front(a.file, a.problem, OtherProblem::kNote);
  const solver::RunResult& run = front.run;
  const problems::Problem& problem = front.problem;
  if (!front.note.empty()) std::printf("note: %s; checking against it\n", front.note.c_str());
  const solver::VerifyReport rep = solver::verify(run, problem, a.tolerance);
  if (rep.ok()) {
    std::printf(
        "verified %s: %zu design%s (%zu pareto), %zu target%s each; errors, e_task, e_design, "
        "bounds, joint limits and hypervolume agree to %g (largest error difference %.3g)\n",
        a.file.c_str(), rep.designs, rep.designs == 1 ? "" : "s", rep.pareto_designs, problem.targets.size(),
        problem.targets.size() == 1 ? "" : "s", a.tolerance, rep.max_error_difference);
    if (problem.has_torque_limits()) {
      std::printf("every limited joint holds its torque (by virtual work) within its effort; largest load %.6f\n",
                  rep.max_load);
    }
    if (!problem.workcell.empty()) {
      std::printf("every link keeps %s m from every obstacle%s at every target (FCL's collision test)\n",
                  model::format_number(problem.workcell.clearance).c_str(),
                  problem.workcell.self_collision ? " and from its non-neighbours" : "");
    }
    return;
  }
  const std::size_t shown = std::min<std::size_t>(rep.problems.size(), 20);
  for (std::size_t i = 0; i < shown; ++i) std::printf("%s\n", rep.problems[i].c_str());
  if (shown < rep.problems.size()) std::printf("... and %zu more\n", rep.problems.size() - shown);
  throw VerifyFailed("");
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Recompute every error of a result file by FK and check it (exit 0: verified, 1: not)");
  cmd->add_option("file", args->file, "Result file (front.json, eval --json output) or a run folder")->required();
  cmd->add_option("--problem", args->problem, "Problem file the result is for (default: the one it names)");
  cmd->add_option("--tolerance", args->tolerance, "Largest allowed difference")
      ->check(kPositive)
      ->capture_default_str();
  cmd->footer(
      "Example:\n"
      "  rdopt verify runs/arm-bb/front.json --problem problems/arm.yaml\n");
  cmd->callback([args] {
    try {
      run_verify(*args);
    } catch (const VerifyFailed&) {
      std::fflush(stdout);
      std::exit(1);
    }
  });
}

}  // namespace rdopt::cli
