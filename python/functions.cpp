// Problems, one design's evaluation, one structure's solve, kinematics,
// hypervolume and the front archive a Python driver fills.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>

#include "rdopt/model/format.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/model/statics.hpp"
#include "python/bindings.hpp"
#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/inner/structure_front.hpp"
#include "rdopt/solver/search/blackbox.hpp"
#include "rdopt/solver/search/nsga2.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace rdopt::python {

namespace {

// A front in SPEC's layout, filled by a Python driver.
class FrontArchive {
 public:
  FrontArchive(const problems::Problem& problem, double ik_tolerance)
      : problem_(problem), archive_(solver::task_tolerance(problem, ik_tolerance)) {}
  bool offer(const PyDesign& d) { return archive_.offer({d.result.e_task, d.result.e_design}, d.result); }
  double hypervolume() const { return archive_.hypervolume(problem_.reference_point); }
  std::size_t size() const { return archive_.size(); }
  std::string to_json(const std::string& method, std::uint64_t seed, double wall_time_s, long long evaluations) const {
    solver::SearchResult s;
    s.archive = archive_;
    s.wall_time_s = wall_time_s;
    s.evaluations = evaluations;
    return solver::to_json(s.to_run_result(problem_, method, seed));
  }

 private:
  problems::Problem problem_;
  solver::ParetoArchive<solver::DesignResult> archive_;
};

model::Chain chain_of(const problems::Problem& p, const std::string& modules, std::vector<double> lengths) {
  return p.make_chain(model::make_design(*p.catalog, modules, std::move(lengths), p.num_modules));
}

// A joint vector given for the chain: one value per joint, else a ValueError.
void check_joints(const model::Chain& chain, const Eigen::VectorXd& q) {
  if (q.size() != chain.num_joints()) {
    throw py::value_error("q has " + std::to_string(q.size()) + " values, the design has " +
                          std::to_string(chain.num_joints()) + " joints");
  }
}

void bind_evaluation(py::module_& m) {
  py::register_exception<problems::ProblemError>(m, "ProblemError", PyExc_ValueError).attr("__doc__") =
      "A problem or catalog file rdopt cannot use: 'file:line: what is wrong'. A ValueError.";
  m.def(
      "load_problem", [](const std::string& path) { return problems::load_problem(path); }, py::arg("path"),
      "Loads a problem file (YAML); raises ProblemError, a ValueError, as 'file:line: what is wrong'.");
  m.def(
      "evaluate",
      [](const problems::Problem& p, const std::string& modules, std::vector<double> lengths, std::uint64_t seed,
         int starts) {
        const model::Design d = model::make_design(*p.catalog, modules, std::move(lengths), p.num_modules);
        if (starts < 1) throw py::value_error("starts must be at least 1, got " + std::to_string(starts));
        py::gil_scoped_release release;
        return PyDesign{solver::evaluate_design(p, d, {.max_starts = starts, .seed = seed}), p.catalog};
      },
      py::arg("problem"), py::arg("modules"), py::arg("lengths"), py::arg("seed") = 0,
      py::arg("starts") = solver::IkOptions{}.max_starts,
      "IK of every target (rdopt's restarted Levenberg-Marquardt, at most `starts` local solves per target): a "
      "DesignResult with e_task, e_design and the targets' joint vectors. `modules` is e.g. \"P F O F O F\", "
      "`lengths` one per module in metres (any sequence). Usable as an Optuna objective: return "
      "(r.e_task, r.e_design).");
  m.def(
      "design",
      [](const problems::Problem& p, const std::string& modules, std::optional<double> length_sum, std::uint64_t seed) {
        const model::Structure types = p.catalog->parse(modules);
        if (static_cast<int>(types.size()) != p.num_modules) throw py::value_error("wrong number of modules");
        const solver::CanonicalStructure c = solver::StructureSpace::of(p).canonicalize(types);
        solver::StructureSolveOptions o;
        o.reach_bisections = 8;  // as rdopt design: the sweep ends at the shortest exact reach
        const solver::SolveRun run{.seed = seed};
        py::gil_scoped_release release;
        const solver::StructureFront f = length_sum ? solver::solve_structure_at_length(p, c, *length_sum, o, {}, run)
                                                    : solver::solve_structure(p, c, o, {}, run);
        return with_catalog(f.points, p.catalog);
      },
      py::arg("problem"), py::arg("modules"), py::arg("length_sum") = std::nullopt, py::arg("seed") = 0,
      "The single design instance (rdopt design): the structure's front as DesignResults by total length, "
      "or its best design with E_design's length part (sum of length_cost x L: the total length with the "
      "paper's costs) at most length_sum. Each point is one least squares over the lengths and every target's "
      "joint vector (rdopt's projected Levenberg-Marquardt, the default path), refined pose by pose; Ipopt "
      "solves the exact-reach end, in this process.");
}

void bind_kinematics(py::module_& m) {
  m.def(
      "length_bounds",
      [](const std::string& name, const std::optional<problems::Problem>& problem) {
        const model::Catalog& catalog = problem ? *problem->catalog : *problems::paper_catalog();
        const auto t = catalog.find(name);
        if (!t) throw py::value_error("unknown module type '" + name + "' (the catalog has " + catalog.names() + ")");
        const model::Interval b = catalog[*t].length;
        return std::make_pair(b.lower, b.upper);
      },
      py::arg("name"), py::arg("problem") = std::nullopt,
      "The (lower, upper) length bounds (metres) of a module type of the problem's catalog (default: the paper's).");
  m.def(
      "forward_kinematics",
      [](const problems::Problem& p, const std::string& modules, std::vector<double> lengths,
         const Eigen::VectorXd& q) {
        const model::Chain chain = chain_of(p, modules, std::move(lengths));
        check_joints(chain, q);
        return Eigen::Matrix4d(model::end_effector_pose(chain, q).matrix());
      },
      py::arg("problem"), py::arg("modules"), py::arg("lengths"), py::arg("q"),
      "The end effector's pose X_WE (numpy 4x4 homogeneous matrix) of a design of the problem's catalog at joint "
      "vector q.");
  m.def(
      "static_torques",
      [](const problems::Problem& p, const std::string& modules, std::vector<double> lengths,
         const Eigen::VectorXd& q) {
        const model::Chain chain = chain_of(p, modules, std::move(lengths));
        check_joints(chain, q);
        return Eigen::VectorXd(model::static_torques(model::robot_model(chain, p.robot_options()), q, p.gravity));
      },
      py::arg("problem"), py::arg("modules"), py::arg("lengths"), py::arg("q"),
      "The static torque of every joint (numpy array; N m about a hinge, N along a slide) that holds a design of "
      "the problem at joint vector q under its gravity with its payload (docs/spec.md, \"Loads\"); MuJoCo's "
      "qfrc_bias of the exported MJCF at rest.");
  m.def(
      "joint_limits",
      [](const problems::Problem& p, const std::string& modules, std::vector<double> lengths) {
        const model::Chain chain = chain_of(p, modules, std::move(lengths));
        return std::make_pair(chain.q_lower(), chain.q_upper());
      },
      py::arg("problem"), py::arg("modules"), py::arg("lengths"),
      "The (lower, upper) joint limits (numpy arrays) of a design of the problem's catalog at its lengths.");
}

void bind_fronts(py::module_& m) {
  m.def("mix_seed", &solver::mix_seed, py::arg("seed"), py::arg("stream"),
        "Seed derivation used by rdopt's searches: a seed for `stream` from `seed`.");
  m.def(
      "ik_seed", [](std::uint64_t run_seed) { return solver::mix_seed(run_seed, solver::streams::kBlackBoxIk); },
      py::arg("run_seed"), "The IK seed rdopt's black-box search derives from its run seed.");
  m.def(
      "hypervolume",
      [](const std::vector<solver::Point2>& points, const solver::Point2& reference) {
        auto finite = [](const solver::Point2& q) { return std::isfinite(q[0]) && std::isfinite(q[1]); };
        if (!finite(reference)) throw py::value_error("the reference point is not finite");
        for (const solver::Point2& q : points) {
          if (!finite(q)) throw py::value_error("a point is not finite");
        }
        return solver::hypervolume(points, reference);
      },
      py::arg("points"), py::arg("reference"),
      "Area dominated by the points (E_task, E_design) and bounded by the reference point.");
  m.def("nsga2_elite", &solver::optuna_elite, py::arg("points"), py::arg("size"),
        "The black box's NSGA-II survival: indices of `size` survivors of `points` (children, then "
        "parents), in the order Optuna 3.1's NSGAIISampler._select_elite_population returns them.");

  py::class_<FrontArchive>(m, "FrontArchive",
                           "A Pareto archive a Python driver fills with DesignResults (the Optuna peer's front).")
      .def(py::init<const problems::Problem&, double>(), py::arg("problem"), py::arg("ik_tolerance") = 1e-6,
           "An empty archive for the problem; E_task within the IK tolerance per target counts as equal.")
      .def("offer", &FrontArchive::offer, py::arg("design"),
           "Adds the design unless a kept one dominates it (dropping those it dominates); True if kept.")
      .def("hypervolume", &FrontArchive::hypervolume, "The archive's hypervolume within the problem's reference point.")
      .def("__len__", &FrontArchive::size)
      .def("to_json", &FrontArchive::to_json, py::arg("method"), py::arg("seed"), py::arg("wall_time_s"),
           py::arg("evaluations"), "front.json text in docs/spec.md's layout.");
}

}  // namespace

void bind_functions(py::module_& m) {
  bind_evaluation(m);
  bind_kinematics(m);
  bind_fronts(m);
}

}  // namespace rdopt::python
