// rdopt design: the single design instance - one structure's front (its
// optimal lengths and joint vectors for each total length), or one point.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "rdopt/model/format.hpp"
#include "cli/build_commit.hpp"
#include "cli/commands.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "cli/common.hpp"
#include "rdopt/solver/search/enumerate.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/inner/structure_front.hpp"
#include "rdopt/solver/front/front_file.hpp"
#include "rdopt/solver/run/run_folder.hpp"

namespace rdopt::cli {

namespace {

struct DesignArgs {
  std::string problem;
  std::string modules;
  double length_sum = 0;
  bool length_sum_given = false;
  std::string json;
  std::uint64_t seed = 0;
  // The single instance's sweep ends at its shortest exact reach (the searches' solves do not bisect).
  solver::StructureSolveOptions solve = {.reach_bisections = 8};
  std::string ik_backend = "lm";
  bool thorough = false;
  int threads = 0;
  std::string nlp = "auto";
};

// The solve's policy: the command line's, or the thorough one with the
// command line's bisections, IK backend, Ipopt settings, path and threads.
solver::StructureSolveOptions solve_options(const DesignArgs& a) {
  solver::StructureSolveOptions o = a.thorough ? solver::thorough_solve_options() : a.solve;
  o.reach_bisections = a.solve.reach_bisections;
  o.ik.backend = parse_ik_backend(a.ik_backend);
  o.ipopt_print_level = a.solve.ipopt_print_level;
  o.ipopt_options = a.solve.ipopt_options;
  o.nlp = parse_nlp_path(a.nlp);
  o.threads = resolve_workers(a.threads, "--threads");
  for (const std::string& item : o.ipopt_options) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw UserError("--ipopt-option: expected NAME=VALUE, got '" + item + "'");
    }
  }
  return o;
}

// The result layout, and the solve's own figures (what the summary line
// prints) for scripts: docs/spec.md, "Result files".
void write_design_json(const DesignArgs& a, const problems::Problem& problem, const solver::StructureFront& f) {
  solver::RunResult run = solver::run_result_of(problem, "design", a.seed);
  run.made_by = build_description();
  run.wall_time_s = f.summary.wall_time_s;
  run.evaluations = f.summary.nlp_solves;
  run.designs = f.points;
  std::vector<solver::Point2> pts;
  for (const auto& p : f.points) pts.push_back({p.e_task, p.e_design});
  run.hypervolume = solver::hypervolume(pts, problem.reference_point);
  const solver::StructureSolveSummary& sum = f.summary;
  nlohmann::json j = nlohmann::json::parse(solver::to_json(run));
  j["solve"] = {{"points", f.points.size()},
                {"nlp_solves", sum.nlp_solves},
                {"nlp_iterations", sum.nlp_iterations},
                {"nlp_time_s", sum.nlp_time_s},
                {"sparse_solves", sum.sparse_solves},
                {"sparse_iterations", sum.sparse_iterations},
                {"sparse_time_s", sum.sparse_time_s},
                {"ik_time_s", sum.ik_time_s},
                {"wall_time_s", sum.wall_time_s},
                {"timed_out", sum.timed_out}};
  solver::write_file_atomic(a.json, j.dump(1));
  std::printf("\nwrote      %s\n", a.json.c_str());
}

void run_design(const DesignArgs& a) {
  const problems::Problem problem = load_problem_or_fail(a.problem);
  check_ik_backend(parse_ik_backend(a.ik_backend), problem, a.problem);
  model::Structure types;
  try {
    types = problem.catalog->parse(a.modules);
  } catch (const std::invalid_argument& e) {
    throw UserError(e.what());
  }
  if (static_cast<int>(types.size()) != problem.num_modules) {
    throw UserError("--modules has " + std::to_string(types.size()) + " modules, the problem asks for " +
                    std::to_string(problem.num_modules));
  }
  const solver::CanonicalStructure s = solver::StructureSpace::of(problem).canonicalize(types);
  double lo = 0, hi = 0;  // total length
  for (const model::Interval& b : s.reduced_bounds) lo += b.lower, hi += b.upper;
  const bool unit_costs =
      std::all_of(s.reduced_length_costs.begin(), s.reduced_length_costs.end(), [](double c) { return c == 1.0; });
  const solver::StructureSolveOptions o = solve_options(a);
  const solver::SolveRun run{.seed = a.seed};
  solver::StructureFront f;
  try {
    f = a.length_sum_given ? solver::solve_structure_at_length(problem, s, a.length_sum, o, {}, run)
                           : solver::solve_structure(problem, s, o, {}, run);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string option = "length_sum";
    throw UserError(a.length_sum_given && what.rfind(option, 0) == 0 ? "--length-sum" + what.substr(option.size())
                                                                     : what);
  }
  std::printf("problem    %s (%s), %zu targets\n", problem.name.c_str(), problem.source.c_str(),
              problem.targets.size());
  std::printf("structure  %s", problem.format(types).c_str());
  if (s.key() != problem.format(types)) std::printf("  (solved as the equivalent %s)", s.key().c_str());
  std::printf(", %d DOF, total length in [%s, %s] m", s.dof(), model::fixed(lo, 3).c_str(),
              model::fixed(hi, 3).c_str());
  if (!unit_costs) {
    std::printf(", length cost in [%s, %s]", model::fixed(s.min_length_cost(), 3).c_str(),
                model::fixed(s.max_length_cost(), 3).c_str());
  }
  std::printf("\n");
  const solver::StructureSolveSummary& sum = f.summary;
  std::printf("solve      %zu point%s, ", f.points.size(), f.points.size() == 1 ? "" : "s");
  if (sum.nlp_solves > 0 || sum.sparse_solves == 0) {
    std::printf("%d NLP solves (%d Ipopt iterations, %.1f ms), ", sum.nlp_solves, sum.nlp_iterations,
                sum.nlp_time_s * 1e3);
  }
  if (sum.sparse_solves > 0) {
    std::printf("%d sparse solves (%d LM iterations, %.1f ms), ", sum.sparse_solves, sum.sparse_iterations,
                sum.sparse_time_s * 1e3);
  }
  std::printf("IK refinement %.1f ms, %.1f ms in all%s\n\n", sum.ik_time_s * 1e3, sum.wall_time_s * 1e3,
              sum.timed_out ? ", time limit" : "");
  std::printf("  %-9s %-9s %-9s  %s%s\n", "E_length", "E_task", "E_design", constraint_heading(problem).c_str(),
              "lengths [m]");
  for (const auto& p : f.points) {
    std::string lengths;
    for (double l : p.design.lengths) lengths += model::fixed(l, 4) + " ";
    std::printf("  %-9.4f %-9.6f %-9.4f  %s%s\n", model::length_cost(*problem.catalog, p.design), p.e_task, p.e_design,
                constraint_cells(problem, p).c_str(), lengths.c_str());
  }
  if (!a.json.empty()) write_design_json(a, problem, f);
}

// The sweep's tuning options (overridden by --thorough).
void add_sweep_options(CLI::App* cmd, solver::StructureSolveOptions& solve) {
  cmd->add_option("--sweep-points", solve.sweep_points, "Epsilon values of the sweep")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--reweight-rounds", solve.reweight_rounds, "IRLS rounds towards the sum of norms")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--top-reweight-rounds", solve.top_reweight_rounds,
                  "IRLS rounds of the unconstrained solves (-1: --reweight-rounds)")
      ->check(CLI::Range(-1, 100))
      ->capture_default_str();
  cmd->add_option("--adaptive-points", solve.adaptive_points, "Points of the adaptive second sweep batch")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--reach-bisections", solve.reach_bisections,
                  "Bisections towards the shortest length that reaches every target (the sweep's end)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--nlp-tolerance", solve.nlp_tolerance, "Ipopt's tol in the sweep")
      ->check(kPositive)
      ->capture_default_str();
  cmd->add_option("--nlp-iterations", solve.nlp_max_iterations, "Ipopt's max_iter per solve")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--top-starts", solve.top_starts, "Initial candidates solved at unlimited length")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--branch-rounds", solve.branch_rounds, "Branch-switching rounds where targets are missed")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--branch-alternatives", solve.branch_alternatives, "IK branches tried per target")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--branch-threshold", solve.branch_threshold, "Branch switching below this E_task per target")
      ->check(kNonNegative)
      ->capture_default_str();
}

}  // namespace

void add_design_command(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design", "Solve one structure: its optimal lengths and joint vectors along its front (or at one total length)");
  cmd->add_option("--problem", args->problem, "Problem file (YAML)")->required();
  cmd->add_option("--modules", args->modules, "Module types root to tip, e.g. \"Y P F F S F\"")->required();
  CLI::Option* ls = cmd->add_option("--length-sum", args->length_sum,
                                    "Solve one point: E_design's length part (sum of length cost x length; "
                                    "the total length in m with the paper's costs) at most this")
                        ->check(kPositive);
  cmd->add_option("--json", args->json, "Also write the points in docs/spec.md's JSON layout");
  cmd->add_option("--seed", args->seed, "Seed")->check(kSeed)->capture_default_str();
  cmd->add_flag("--thorough", args->thorough,
                "The reference fronts' settings (rdopt enumerate): more starts and sweep points; "
                "overrides the tuning options below");
  cmd->add_option("--ik-backend", args->ik_backend,
                  "Per-pose refinement: lm (rdopt's) or ceres (the reference; it holds no torque limits or clearances)")
      ->capture_default_str();
  add_sweep_options(cmd, args->solve);
  cmd->add_option("--ipopt-print-level", args->solve.ipopt_print_level, "Ipopt's print_level (5: its iteration log)")
      ->check(CLI::Range(0, 12))
      ->capture_default_str();
  cmd->add_option("--ipopt-option", args->solve.ipopt_options,
                  "An Ipopt option NAME=VALUE over rdopt's own, e.g. mumps_pivot_order=2 (repeatable)");
  cmd->add_option("--nlp", args->nlp,
                  "The sweep's least-squares solver: sparse (projected Levenberg-Marquardt, Schur complement), ipopt "
                  "(one NLP per batch) or auto (sparse: measured faster at every target count)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "Threads of the per-pose refinement and the sparse solves (0: one per core; same result on any)")
      ->capture_default_str();
  cmd->add_option("--candidates", args->solve.random_candidates, "Random initial length vectors")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--ik-starts", args->solve.ik.max_starts, "Per-pose refinement: IK starts per pose at most")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--large-task-starts", args->solve.large_task_starts,
                  "Per-pose refinement: IK starts per pose at most on tasks of " +
                      std::to_string(solver::StructureSolveOptions{}.large_task_targets) + " targets or more")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->footer(
      "Examples:\n"
      "  rdopt design --problem problems/wide.yaml --modules \"Y P F F S F\"\n"
      "  rdopt design --problem problems/wide.yaml --modules \"Y P F F S F\" --length-sum 0.358\n");
  cmd->callback([args, ls] {
    args->length_sum_given = ls->count() > 0;
    run_design(*args);
  });
}

}  // namespace rdopt::cli
