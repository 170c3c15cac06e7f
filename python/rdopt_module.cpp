// The Python module `rdopt`: rdopt's own evaluator and front archive for
// Python drivers such as the Optuna peer (bench/optuna_peer.py).
//
//   import rdopt
//   p = rdopt.load_problem("problems/arm.yaml")
//   r = rdopt.evaluate(p, "P F O F O F", [0.1, 0.05, 0.2, 0.1, 0.15, 0.045])
//   r.e_task, r.e_design, r.targets[0].q
//   pts = rdopt.design(p, "F P S F F P")              # one structure's front (Ipopt)
//   front = rdopt.solve(p, method="hybrid", time=10)  # a Pareto front, designs by E_task
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "model/format.hpp"
#include "model/version.hpp"
#include "model/kinematics.hpp"
#include "model/module.hpp"
#include "solver/search/blackbox.hpp"
#include "solver/search/search.hpp"
#include "solver/search/nsga2.hpp"
#include "solver/front/pareto.hpp"
#include "solver/core/random.hpp"
#include "solver/front/result.hpp"
#include "solver/front/search_result.hpp"
#include "solver/core/structure.hpp"
#include "solver/inner/structure_solve.hpp"

namespace py = pybind11;
using namespace rdopt;

namespace {

// A design result with the catalog that names its modules.
struct PyDesign {
  solver::DesignResult result;
  model::CatalogPtr catalog;
};
std::vector<PyDesign> with_catalog(std::vector<solver::DesignResult> results, const model::CatalogPtr& catalog) {
  std::vector<PyDesign> out;
  for (auto& r : results) out.push_back({std::move(r), catalog});
  return out;
}

// A front in SPEC's layout, filled by a Python driver.
class FrontArchive {
 public:
  FrontArchive(const problems::Problem& problem, double ik_tolerance)
      : problem_(problem), archive_(solver::task_tolerance(problem, ik_tolerance)) {}
  bool offer(const PyDesign& d) { return archive_.offer({d.result.e_task, d.result.e_design}, d.result); }
  double hypervolume() const { return archive_.hypervolume(problem_.reference_point); }
  std::size_t size() const { return archive_.size(); }
  std::string to_json(const std::string& method, std::uint64_t seed, double wall_time_s,
                      long long evaluations) const {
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

}  // namespace

PYBIND11_MODULE(rdopt, m) {
  m.doc() = "rdopt: robot design optimisation - problems, design evaluation, one structure's solve, the searches";
  m.attr("__version__") = rdopt::kVersion;

  py::register_exception<problems::ProblemError>(m, "ProblemError", PyExc_ValueError);

  py::class_<problems::Problem>(m, "Problem")
      .def_readonly("name", &problems::Problem::name)
      .def_readonly("num_modules", &problems::Problem::num_modules)
      .def_readonly("reference_point", &problems::Problem::reference_point)
      .def_property_readonly("num_targets", [](const problems::Problem& p) { return p.targets.size(); })
      .def("__repr__", [](const problems::Problem& p) {
        return "<rdopt.Problem '" + p.name + "': " + std::to_string(p.targets.size()) + " targets, " +
               std::to_string(p.num_modules) + " modules>";
      });

  py::class_<solver::TargetResult>(m, "TargetResult")
      .def_property_readonly("q", [](const solver::TargetResult& t) {
        return std::vector<double>(t.q.data(), t.q.data() + t.q.size());
      })
      .def_readonly("error", &solver::TargetResult::error)
      .def_readonly("position_error", &solver::TargetResult::position_error)
      .def_readonly("angle_error", &solver::TargetResult::angle_error)
      .def("__repr__", [](const solver::TargetResult& t) {
        return "<rdopt.TargetResult error " + model::format_number(t.error) + ", " + std::to_string(t.q.size()) +
               " joint values>";
      });

  py::class_<PyDesign>(m, "DesignResult")
      .def_property_readonly("modules", [](const PyDesign& d) { return d.catalog->format(d.result.design.types); })
      .def_property_readonly("lengths", [](const PyDesign& d) { return d.result.design.lengths; })
      .def_property_readonly("e_task", [](const PyDesign& d) { return d.result.e_task; })
      .def_property_readonly("e_design", [](const PyDesign& d) { return d.result.e_design; })
      .def_property_readonly("targets", [](const PyDesign& d) { return d.result.targets; })
      .def("__repr__", [](const PyDesign& d) {
        return "<rdopt.DesignResult " + d.catalog->format(d.result.design.types) + ": E_task " +
               model::format_number(d.result.e_task) + ", E_design " + model::format_number(d.result.e_design) + ">";
      });

  m.def("load_problem", [](const std::string& path) { return problems::load_problem(path); },
        py::arg("path"), "Loads a problem file (raises ProblemError: 'file:line: what is wrong').");

  m.def(
      "evaluate",
      [](const problems::Problem& p, const std::string& modules, std::vector<double> lengths,
         std::uint64_t seed, int starts) {
        const model::Design d = model::make_design(*p.catalog, modules, std::move(lengths), p.num_modules);
        if (starts < 1) throw py::value_error("starts must be at least 1, got " + std::to_string(starts));
        py::gil_scoped_release release;
        return PyDesign{solver::evaluate_design(p, d, {.max_starts = starts, .seed = seed}), p.catalog};
      },
      py::arg("problem"), py::arg("modules"), py::arg("lengths"), py::arg("seed") = 0,
      py::arg("starts") = solver::IkOptions{}.max_starts,
      "IK of every target (rdopt's default policy): a DesignResult with e_task, e_design, targets.");

  m.def(
      "design",
      [](const problems::Problem& p, const std::string& modules, std::optional<double> length_sum, std::uint64_t seed) {
        const model::Structure types = p.catalog->parse(modules);
        if (static_cast<int>(types.size()) != p.num_modules) throw py::value_error("wrong number of modules");
        const solver::CanonicalStructure c = solver::StructureSpace(p.catalog, p.types).canonicalize(types);
        solver::StructureSolveOptions o;
        o.seed = seed;
        py::gil_scoped_release release;
        const solver::StructureFront f =
            length_sum ? solver::solve_structure_at_length(p, c, *length_sum, o) : solver::solve_structure(p, c, o);
        return with_catalog(f.points, p.catalog);
      },
      py::arg("problem"), py::arg("modules"), py::arg("length_sum") = std::nullopt, py::arg("seed") = 0,
      "The single design instance (rdopt design): the structure's front as DesignResults by total length, "
      "or its best design with E_design's length part (sum of length_cost x L: the total length with the "
      "paper's costs) at most length_sum. Ipopt runs in this process.");
  m.def(
      "solve",
      [](const problems::Problem& p, const std::string& method, std::optional<double> time, long long budget,
         std::uint64_t seed, int workers) {
        const std::optional<solver::Method> m = solver::method_from_string(method);
        if (!m) throw py::value_error("method must be hybrid or blackbox, got '" + method + "'");
        solver::SearchOptions o;
        o.method = *m;
        o.budget = {.seconds = time, .count = budget};
        o.seed = seed;
        o.workers = workers;
        try {
          o.validate();
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
        solver::SearchResult r;
        {
          py::gil_scoped_release release;
          r = solver::run_search(p, o);
        }
        return with_catalog(r.to_run_result(p, method, seed).designs, p.catalog);
      },
      py::arg("problem"), py::arg("method") = "hybrid", py::arg("time") = std::nullopt, py::arg("budget") = 0,
      py::arg("seed") = 1, py::arg("workers") = 2,
      "rdopt solve: the Pareto front (DesignResults by E_task) within `time` seconds and/or `budget` structures "
      "(hybrid) or trials (blackbox); neither given: the method's default (rdopt solve's: the hybrid 60 s, the "
      "black box 70,000 trials). Same seed and work budget, same front.");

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
      "The length bounds (metres) of a module type of the problem's catalog (default: the paper's).");
  m.def(
      "forward_kinematics",
      [](const problems::Problem& p, const std::string& modules, std::vector<double> lengths, std::vector<double> q) {
        const model::Chain chain = p.make_chain(model::make_design(*p.catalog, modules, std::move(lengths), p.num_modules));
        const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
        if (qv.size() != chain.num_joints()) {
          throw py::value_error("q has " + std::to_string(q.size()) + " values, the design has " +
                                std::to_string(chain.num_joints()) + " joints");
        }
        const Eigen::Matrix4d X = model::end_effector_pose(chain, qv).matrix();
        std::vector<std::vector<double>> rows(4, std::vector<double>(4));
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) rows[r][c] = X(r, c);
        return rows;
      },
      py::arg("problem"), py::arg("modules"), py::arg("lengths"), py::arg("q"),
      "The end effector's pose X_WE (4x4, rows) of a design of the problem's catalog at joint vector q.");
  m.def(
      "joint_limits",
      [](const problems::Problem& p, const std::string& modules, std::vector<double> lengths) {
        const model::Chain chain = p.make_chain(model::make_design(*p.catalog, modules, std::move(lengths), p.num_modules));
        const Eigen::VectorXd &lo = chain.q_lower(), &hi = chain.q_upper();
        return std::make_pair(std::vector<double>(lo.data(), lo.data() + lo.size()),
                              std::vector<double>(hi.data(), hi.data() + hi.size()));
      },
      py::arg("problem"), py::arg("modules"), py::arg("lengths"),
      "The (lower, upper) joint limits of a design of the problem's catalog at its lengths.");
  m.def("mix_seed", &solver::mix_seed, "Seed derivation used by rdopt's searches.");
  m.def("ik_seed", [](std::uint64_t run_seed) { return solver::mix_seed(run_seed, solver::streams::kBlackBoxIk); },
        "The IK seed rdopt's black-box search derives from its run seed.");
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

  py::class_<FrontArchive>(m, "FrontArchive")
      .def(py::init<const problems::Problem&, double>(), py::arg("problem"), py::arg("ik_tolerance") = 1e-6)
      .def("offer", &FrontArchive::offer)
      .def("hypervolume", &FrontArchive::hypervolume)
      .def("__len__", &FrontArchive::size)
      .def("to_json", &FrontArchive::to_json, py::arg("method"), py::arg("seed"), py::arg("wall_time_s"),
           py::arg("evaluations"), "front.json text in SPEC's layout");
}
