// rdopt urdf: the URDF (or MJCF) of a design given by its modules and lengths;
// rdopt workcell: a problem's obstacles as a URDF world.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/solver/run/run_folder.hpp"

namespace rdopt::cli {

namespace {

struct UrdfArgs {
  std::string modules;
  std::string lengths;
  std::string problem;
  std::string axis = "+z";
  std::string output;
  std::string name = "rdopt_robot";
  std::string format;  // empty: from the output's extension
};

void run_urdf(const UrdfArgs& a) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  model::ChainAxis axis;
  std::optional<int> count;
  try {
    axis = model::parse_chain_axis(a.axis);
  } catch (const std::invalid_argument& e) {
    throw UserError(std::string("--axis: ") + e.what());
  }
  model::CatalogPtr catalog = problems::paper_catalog();
  model::ExportOptions o;
  o.robot_name = a.name;
  if (!a.problem.empty()) {
    const problems::Problem p = load_problem_or_fail(a.problem);
    o = p.export_options(a.name);
    catalog = p.catalog;
    X_WB = p.X_WB;
    axis = p.axis;
    count = p.num_modules;
  }
  model::Design design;
  try {
    design = model::make_design(*catalog, a.modules, parse_number_list(a.lengths, "--lengths"), count);
  } catch (const std::invalid_argument& e) {
    throw UserError(e.what());
  }
  const std::string ext = std::filesystem::path(a.output).extension().string();
  const std::string format = !a.format.empty() ? a.format : (ext == ".xml" || ext == ".mjcf") ? "mjcf" : "urdf";
  const model::Chain chain(catalog, design, X_WB, axis);
  solver::write_file_atomic(a.output, format == "mjcf" ? model::to_mjcf(chain, {}, o) : model::to_urdf(chain, o));
  std::printf("wrote %s (%s): %s, %d joints, chain axis %s\n", a.output.c_str(), format.c_str(),
              catalog->format(design.types).c_str(), catalog->joint_count(design.types),
              model::to_string(axis).c_str());
}

struct WorkcellArgs {
  std::string problem;
  std::string output;
};

void run_workcell(const WorkcellArgs& a) {
  const problems::Problem p = load_problem_or_fail(a.problem);
  if (p.workcell.obstacles.empty()) throw UserError(a.problem + ": the problem gives no obstacles");
  const std::vector<std::filesystem::path> files =
      solver::write_workcell_urdf(a.output, p.workcell, "rdopt_" + p.name + "_workcell");
  std::printf("wrote %s: %zu obstacles as links fixed to world", a.output.c_str(), p.workcell.obstacles.size());
  for (std::size_t k = 1; k < files.size(); ++k) std::printf("%s %s", k == 1 ? ", meshes" : ",", files[k].c_str());
  std::printf("\n");
}

}  // namespace

void add_urdf_command(CLI::App& app) {
  auto cell = std::make_shared<WorkcellArgs>();
  CLI::App* w = app.add_subcommand("workcell", "Write a problem's obstacles as a URDF world (for ROS tools)");
  w->add_option("--problem", cell->problem, "Problem file (YAML) with obstacles")->required();
  w->add_option("-o,--output", cell->output, "Output URDF; a mesh obstacle's STL is written beside it")->required();
  w->footer(
      "Example:\n  rdopt workcell --problem problems/bookshelf.yaml -o bookshelf-cell.urdf\n"
      "Each obstacle is a link named as it is, fixed to the link world at its pose; a capsule is a cylinder and two "
      "spheres, a plane a 10 m x 10 m x 1 m box under it. A run's report folder holds the same file as "
      "urdf/workcell.urdf.\n");
  w->callback([cell] { run_workcell(*cell); });

  auto args = std::make_shared<UrdfArgs>();
  CLI::App* cmd = app.add_subcommand("urdf", "Write the URDF (or MuJoCo's MJCF) of a design");
  cmd->add_option("--modules", args->modules, "Module types root to tip, e.g. \"P F O F O F\"")->required();
  cmd->add_option("--lengths", args->lengths, "Module lengths in metres, comma separated")->required();
  cmd->add_option("--problem", args->problem, "Take the root pose, chain axis and module count from this problem");
  cmd->add_option("--axis", args->axis, "Chain axis +z or -z (without --problem)")->capture_default_str();
  cmd->add_option("--name", args->name, "Robot name in the URDF")->capture_default_str();
  cmd->add_option("--format", args->format, "urdf or mjcf (default: mjcf for a .xml or .mjcf output, else urdf)")
      ->check(CLI::IsMember({"urdf", "mjcf"}));
  cmd->add_option("-o,--output", args->output, "Output file")->required();
  cmd->footer(
      "Example:\n"
      "  rdopt urdf --problem problems/arm.yaml --modules \"P F O F O F\" \\\n"
      "             --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o robot.urdf\n"
      "  rdopt urdf --problem problems/arm.yaml --modules \"P F O F O F\" \\\n"
      "             --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o robot.xml     # MJCF\n"
      "A run's designs, with their joint vectors as MJCF keyframes and SRDF states: rdopt export.\n");
  cmd->callback([args] { run_urdf(*args); });
}

}  // namespace rdopt::cli
