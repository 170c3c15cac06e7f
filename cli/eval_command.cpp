// rdopt eval: E_task and E_design of one design on a problem, with the IK
// solution of every target.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/build_commit.hpp"
#include "cli/commands.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "cli/common.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/front/front_file.hpp"
#include "rdopt/solver/run/run_folder.hpp"

namespace rdopt::cli {

namespace {

struct EvalArgs {
  std::string problem;
  std::string modules;
  std::string lengths;
  std::string json;
  std::uint64_t seed = 0;
  int starts = solver::IkOptions{}.max_starts;
};

// Each joint's largest static torque over the targets, where, and its load
// against its effort (docs/spec.md, "Loads").
void print_loads(const problems::Problem& problem, const solver::DesignResult& r) {
  std::vector<Eigen::VectorXd> q;
  for (const solver::TargetResult& t : r.targets) q.push_back(t.q);
  const std::vector<solver::JointLoad> loads = solver::joint_loads(problem, r.design, q);
  const model::Chain chain = problem.make_chain(r.design);
  std::printf("\nloads     joint  module  %12s  at target  %12s  load\n", "torque", "effort");
  for (std::size_t j = 0; j < loads.size(); ++j) {
    const solver::JointLoad& l = loads[j];
    const int m = chain.joint_module(static_cast<int>(j));
    const char* unit = chain.is_prismatic(static_cast<int>(j)) ? "N" : "N m";
    const std::string torque = model::fixed(l.torque, 4) + " " + unit;
    const std::string effort = l.effort ? model::fixed(*l.effort, 4) + " " + unit : "unlimited";
    std::printf("          %-5zu  %-6s  %12s  %-9s  %12s  %s\n", j + 1,
                (*problem.catalog)[r.design.types[m]].name.c_str(), torque.c_str(),
                problem.targets[l.target].name.c_str(), effort.c_str(),
                l.effort ? model::fixed(l.load, 3).c_str() : "-");
  }
}

void run_eval(const EvalArgs& a) {
  const problems::Problem problem = load_problem_or_fail(a.problem);
  model::Design design;
  try {
    design =
        model::make_design(*problem.catalog, a.modules, parse_number_list(a.lengths, "--lengths"), problem.num_modules);
  } catch (const std::invalid_argument& e) {
    throw UserError(e.what());
  }
  if (a.starts < 1) throw UserError("--starts must be at least 1");
  solver::IkOptions ik;
  ik.seed = a.seed;
  ik.max_starts = a.starts;
  const auto t0 = std::chrono::steady_clock::now();
  solver::DesignResult r = solver::evaluate_design(problem, design, ik);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("problem   %s (%s), %zu targets, chain axis %s\n", problem.name.c_str(), problem.source.c_str(),
              problem.targets.size(), model::to_string(problem.axis).c_str());
  std::printf("design    %s  lengths", problem.format(design.types).c_str());
  for (double l : design.lengths) std::printf(" %s", model::fixed(l, 3).c_str());
  int name_width = 7;  // the column fits the longest target name
  for (const problems::Target& t : problem.targets) name_width = std::max(name_width, static_cast<int>(t.name.size()));
  std::printf("\n\n%-*s %9s %9s %9s  %s\n", name_width, "target", "error", "pos [m]", "ang [rad]", "q");
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const solver::TargetResult& t = r.targets[i];
    std::printf("%-*s %9.6f %9.6f %9.6f  %s\n", name_width, problem.targets[i].name.c_str(), t.error, t.position_error,
                t.angle_error, format_vector(t.q, 4).c_str());
  }
  std::printf("\nE_task    %.6f\n", r.e_task);
  // E_design's two terms as the catalog prices them; the metres beside them where the costs make them differ.
  const double joint_term = problem.catalog->joint_cost(design.types),
               length_term = model::length_cost(*problem.catalog, design);
  std::printf("E_design  %.6f  (E_joint %s + E_length %.6f", r.e_design, model::format_number(joint_term).c_str(),
              length_term);
  if (length_term != model::total_length(design) || joint_term != problem.catalog->joint_count(design.types)) {
    std::printf("; %d joints, total length %.6f m", problem.catalog->joint_count(design.types),
                model::total_length(design));
  }
  std::printf(")\n");
  std::printf("IK        %d starts per target at most, seed %llu, %.2f ms\n", a.starts,
              static_cast<unsigned long long>(a.seed), seconds * 1e3);
  if (solver::has_loads(problem)) print_loads(problem, r);
  print_closest(problem, r);

  if (!a.json.empty()) {
    solver::RunResult run = solver::run_result_of(problem, "eval", a.seed);
    run.made_by = build_description();
    run.wall_time_s = seconds;
    run.evaluations = 1;
    run.hypervolume = solver::hypervolume({{r.e_task, r.e_design}}, problem.reference_point);
    run.designs.push_back(std::move(r));
    solver::write_file_atomic(a.json, solver::to_json(run));
    std::printf("wrote     %s\n", a.json.c_str());
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate one design on a problem: IK of every target, E_task, E_design");
  cmd->add_option("--problem", args->problem, "Problem file (YAML, see problems/README.md)")->required();
  cmd->add_option("--modules", args->modules, "Module types root to tip, e.g. \"P F O F O F\"")->required();
  cmd->add_option("--lengths", args->lengths, "Module lengths in metres, comma separated")->required();
  cmd->add_option("--json", args->json, "Also write the result in docs/spec.md's JSON layout to this file");
  cmd->add_option("--seed", args->seed, "Seed of the IK's random restarts")->check(kSeed)->capture_default_str();
  cmd->add_option("--starts", args->starts, "Most IK starts per target (1-10000)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->footer(
      "Example:\n"
      "  rdopt eval --problem problems/arm.yaml --modules \"P F O F O F\" \\\n"
      "             --lengths 0.1,0.05,0.2,0.1,0.15,0.045 --json arm-a.json\n");
  cmd->callback([args] { run_eval(*args); });
}

}  // namespace rdopt::cli
