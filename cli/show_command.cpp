// rdopt draw / show / export: look at designs and at finished or interrupted runs, export them.
#include <cctype>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "rdopt/model/format.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "rdopt/solver/run/pictures.hpp"
#include "cli/load_front.hpp"
#include "rdopt/solver/run/run_folder.hpp"
#include "cli/run_store.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/front/representatives.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace rdopt::cli {

namespace fs = std::filesystem;

namespace {

struct DrawArgs {
  std::string problem, modules, lengths, output = "robot.svg";
  std::uint64_t seed = 0;
};

void run_draw(const DrawArgs& a) {
  const problems::Problem problem = load_problem_or_fail(a.problem);
  model::Design design;
  try {
    design =
        model::make_design(*problem.catalog, a.modules, parse_number_list(a.lengths, "--lengths"), problem.num_modules);
  } catch (const std::invalid_argument& e) {
    throw UserError(e.what());
  }
  const solver::DesignResult r = solver::evaluate_design(problem, design, {.seed = a.seed});
  solver::write_file_atomic(a.output, solver::robot_svg(problem, r, "design"));
  std::printf("wrote %s: %s in %zu target poses, E_task %.6f, E_design %.6f\n", a.output.c_str(),
              problem.format(design.types).c_str(), problem.targets.size(), r.e_task, r.e_design);
}

struct ShowArgs {
  std::string dir, problem, against;
};

void run_show(const ShowArgs& a) {
  const Front front = load_front(a.dir, a.problem);
  const solver::RunResult& run = front.run;
  const fs::path& dir = front.dir;
  std::size_t inside = 0;
  for (const auto& d : run.designs) inside += d.e_task < run.reference_point[0] && d.e_design < run.reference_point[1];
  std::printf("run          %s\n", a.dir.c_str());
  std::printf("problem      %s%s\n", run.problem.c_str(),
              run.problem_file.empty() ? "" : (" (" + run.problem_file + ")").c_str());
  std::printf("method       %s, seed %llu\n", run.method.c_str(), static_cast<unsigned long long>(run.seed));
  if (!run.made_by.empty()) std::printf("made by      %s\n", run.made_by.c_str());
  std::printf("evaluations  %lld in %.1f s\n", run.evaluations, run.wall_time_s);
  // The last history row tells how far an interrupted run got.
  if (fs::exists(dir / "history.csv")) {
    std::istringstream h(read_text(dir / "history.csv"));
    std::string line, last;
    int rows = -1;
    while (std::getline(h, line)) {
      if (!line.empty()) last = line, ++rows;
    }
    if (rows > 0)
      std::printf("history      %d rows, last: %s (elapsed_s,trials,evaluations,hypervolume)\n", rows, last.c_str());
  }
  if (RunStore::exists(dir)) {
    const std::string resume = RunStore::resume_command(dir);
    std::optional<std::map<std::string, std::string>> meta;
    std::string damaged;
    try {
      meta = RunStore::read_meta(dir);
    } catch (const StoreDamaged& e) {
      damaged = e.what();
    }
    if (!damaged.empty()) {
      std::printf("store        %s\n", damaged.c_str());
    } else if (const auto pid = RunStore::running(dir)) {
      std::printf("store        run.sqlite: running (process %s); this is its last snapshot\n", pid->c_str());
    } else if (!resume.empty()) {
      std::printf("store        run.sqlite: interrupted; continue it with: %s\n", resume.c_str());
    } else if (meta && meta->count("complete") && meta->at("complete") == "1") {
      const bool compacted = meta->count("compacted") && meta->at("compacted") == "1";
      std::printf("store        run.sqlite: the run is complete%s\n",
                  compacted ? " (compacted: it can no longer be extended)" : "");
    } else {
      std::printf("store        run.sqlite (unreadable or not a run's)\n");
    }
  }
  std::printf("front        %zu designs (%zu inside the reference box), hypervolume %.4f", run.designs.size(), inside,
              run.hypervolume);
  // Quoted against the problem's reference front where the problem file still loads and names one.
  std::optional<double> ref;
  if (const std::string pf = locate_problem_file(run, dir); !pf.empty() && fs::exists(pf)) {
    try {
      ref = solver::reference_hypervolume(problems::load_problem(pf));
    } catch (const problems::ProblemError&) {
    }
  }
  if (ref) std::printf(", %.2f %% of the reference front's %.4f", 100.0 * run.hypervolume / *ref, *ref);
  std::printf("\n");
  if (!a.against.empty()) {
    std::printf("against      %s\n", solver::twin_summary(load_twin_front(front.problem, a.against)).c_str());
  }
  std::printf("\n");
  const auto reps = solver::representatives(run);
  std::printf("  %-4s %-8s %-8s %-4s %s%-12s %s\n", "", "E_task", "E_design", "DOF",
              constraint_heading(front.problem).c_str(), "modules", "lengths [m]");
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const auto& d = run.designs[reps[k]];
    std::string lengths;
    for (double l : d.design.lengths) lengths += model::fixed(l, 3) + " ";
    std::printf("  %-4s %-8.4f %-8.4f %-4d %s%-12s %s\n", ("(" + solver::representative_label(k) + ")").c_str(),
                d.e_task, d.e_design, front.run.catalog->joint_count(d.design.types),
                constraint_cells(front.problem, d).c_str(), front.run.catalog->format(d.design.types).c_str(),
                lengths.c_str());
  }
  if (fs::exists(dir / "report.html")) std::printf("\nreport       %s\n", (dir / "report.html").c_str());
}

struct ExportArgs {
  std::string dir, problem, label, output, format;
  int index = -1;
};

// The format --format names, else the one the output's extension implies.
std::string export_format(const ExportArgs& a) {
  if (!a.format.empty()) return a.format;
  const std::string ext = fs::path(a.output).extension().string();
  if (ext == ".urdf") return "urdf";
  if (ext == ".xml" || ext == ".mjcf") return "mjcf";
  if (ext == ".srdf") return "srdf";
  throw UserError("-o " + a.output + ": give --format urdf|mjcf|srdf (or end the file in .urdf, .xml, .mjcf, .srdf)");
}

// The targets' names as state names: as they are if they start with a
// letter, else prefixed, "target_1"; unique (a prefixed name that another
// target already has gets "_2", "_3", ...), as MJCF keyframes must be.
std::vector<std::string> state_names(const std::vector<problems::Target>& targets) {
  std::vector<std::string> out;
  std::set<std::string> taken;
  for (const problems::Target& t : targets) taken.insert(t.name);
  for (const problems::Target& t : targets) {
    const bool letter = !t.name.empty() && (std::isalpha(static_cast<unsigned char>(t.name[0])) || t.name[0] == '_');
    std::string name = letter ? t.name : "target_" + t.name;
    if (!letter) {
      for (int k = 2; taken.count(name); ++k) name = "target_" + t.name + "_" + std::to_string(k);
      taken.insert(name);
    }
    out.push_back(name);
  }
  return out;
}

void run_export(const ExportArgs& a) {
  const std::string format = export_format(a);
  const Front front = load_front(a.dir, a.problem);
  const solver::RunResult& run = front.run;
  const problems::Problem& problem = front.problem;
  std::size_t i = 0;
  if (a.index >= 0) {
    if (a.index >= static_cast<int>(run.designs.size())) {
      throw UserError("--index " + std::to_string(a.index) + ": the front has " + std::to_string(run.designs.size()) +
                      " designs");
    }
    i = static_cast<std::size_t>(a.index);
  } else {
    const auto reps = solver::representatives(run);
    std::string known;
    bool found = false;
    for (std::size_t k = 0; k < reps.size(); ++k) {
      known += (known.empty() ? "" : " ") + solver::representative_label(k);
      if (solver::representative_label(k) == a.label) i = reps[k], found = true;
    }
    if (!found) throw UserError("--label " + a.label + ": the run's representatives are " + known);
  }
  const auto& d = run.designs[i];
  const model::ExportOptions o =
      problem.export_options("rdopt_" + run.problem + (a.label.empty() ? "_" + std::to_string(i) : "_" + a.label));
  const std::vector<std::string> names = state_names(problem.targets);
  std::vector<model::NamedState> states;
  std::string text;
  try {
    const model::Chain chain = problem.make_chain(d.design);
    // A design without joints has one pose: no keyframes, no group states.
    for (std::size_t t = 0; t < d.targets.size() && chain.num_joints() > 0; ++t) {
      states.push_back({names.at(t), d.targets[t].q});
    }
    text = format == "urdf"   ? model::to_urdf(chain, o)
           : format == "mjcf" ? model::to_mjcf(chain, states, o)
                              : model::to_srdf(chain, states, o);
  } catch (const std::invalid_argument& e) {
    throw UserError(e.what());
  }
  solver::write_file_atomic(a.output, text);
  std::printf("wrote %s (%s): %s, E_task %.6f, E_design %.6f", a.output.c_str(), format.c_str(),
              problem.format(d.design.types).c_str(), d.e_task, d.e_design);
  if (format != "urdf") {
    const char* what = format == "mjcf" ? "keyframes" : "group states";
    if (states.empty()) {
      std::printf(", no %s (the design has no joints)", what);
    } else {
      std::printf(", %zu %s", states.size(), what);
    }
  }
  std::printf("\n");
}

}  // namespace

void add_show_commands(CLI::App& app) {
  auto draw = std::make_shared<DrawArgs>();
  CLI::App* c = app.add_subcommand("draw", "Draw a design in every target pose (SVG)");
  c->add_option("--problem", draw->problem, "Problem file (YAML)")->required();
  c->add_option("--modules", draw->modules, "Module types root to tip")->required();
  c->add_option("--lengths", draw->lengths, "Module lengths in metres, comma separated")->required();
  c->add_option("-o,--output", draw->output, "Output SVG")->capture_default_str();
  c->add_option("--seed", draw->seed, "Seed of the IK restarts")->check(kSeed)->capture_default_str();
  c->footer(
      "Example:\n  rdopt draw --problem problems/arm.yaml --modules \"P F O F O F\" --lengths "
      "0.1,0.05,0.2,0.1,0.15,0.045 -o arm-a.svg\n");
  c->callback([draw] { run_draw(*draw); });

  auto show = std::make_shared<ShowArgs>();
  CLI::App* s = app.add_subcommand("show", "Summary of a finished or interrupted run");
  s->add_option("dir", show->dir, "Run folder, or a front file (front.json, bench/reference/arm.json.gz)")->required();
  s->add_option("--problem", show->problem, "Problem file (default: the one the run names)");
  s->add_option("--against", show->against,
                "Another run on the same targets (e.g. the task without its limits): how many of its front's "
                "designs this run's problem cannot hold");
  s->footer("Examples:\n  rdopt show runs/arm\n  rdopt show runs/shelf --against runs/shelf-free\n");
  s->callback([show] { run_show(*show); });

  auto ex = std::make_shared<ExportArgs>();
  CLI::App* e = app.add_subcommand("export", "Write one of a run's designs as URDF, MJCF (MuJoCo) or SRDF (MoveIt)");
  e->add_option("dir", ex->dir, "Run folder, or a front file (front.json, bench/reference/arm.json.gz)")->required();
  CLI::Option* label = e->add_option("--label", ex->label, "A representative's label (A, B, ...) as in report.html");
  CLI::Option* index = e->add_option("--index", ex->index, "Or the design's index in front.json (from 0)")
                           ->check(CLI::Range(0, 1 << 30));
  label->excludes(index);
  e->add_option("--problem", ex->problem, "Problem file (default: the one the run names)");
  e->add_option("--format", ex->format,
                "urdf, mjcf (with a keyframe per target) or srdf (a group state per target); "
                "default: from the output's extension")
      ->check(CLI::IsMember({"urdf", "mjcf", "srdf"}));
  e->add_option("-o,--output", ex->output, "Output file")->required();
  e->footer(
      "Example:\n"
      "  rdopt export runs/arm --label B -o robot.urdf\n"
      "  rdopt export runs/arm --label B -o robot.xml     # MJCF\n"
      "  rdopt export runs/arm --label B -o robot.srdf\n"
      "A target's state is named after it: as it is if it starts with a letter, else target_<name>.\n");
  e->callback([ex, label, index] {
    if (label->count() == 0 && index->count() == 0) throw UserError("give --label or --index");
    run_export(*ex);
  });
}

}  // namespace rdopt::cli
