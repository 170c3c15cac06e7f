// Problem, TargetResult, DesignResult and Front: what the module's functions
// return, with numpy arrays for vectors and matrices.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "rdopt/model/format.hpp"
#include "rdopt/model/version.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/problems/text_file.hpp"
#include "python/bindings.hpp"
#include "rdopt/solver/front/front_file.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/front/representatives.hpp"
#include "rdopt/solver/run/pictures.hpp"
#include "rdopt/solver/run/report.hpp"
#include "rdopt/solver/run/run_folder.hpp"
#include "rdopt/solver/run/run_inputs.hpp"

namespace rdopt::python {

// A design's loads as Python sees them (DesignResult.loads, .max_load).
py::list loads_of(const PyDesign& d) {
  py::list out;
  for (const solver::JointLoad& l : d.result.loads) {
    py::dict e;
    e["torque"] = l.torque;
    e["target"] = l.target;
    e["effort"] = l.effort ? py::object(py::float_(*l.effort)) : py::object(py::none());
    e["load"] = l.effort ? py::object(py::float_(l.load)) : py::object(py::none());
    out.append(std::move(e));
  }
  return out;
}

py::object max_load_of(const PyDesign& d) {
  std::optional<double> largest;
  for (const solver::JointLoad& l : d.result.loads)
    if (l.effort) largest = std::max(largest.value_or(0.0), l.load);
  return largest ? py::object(py::float_(*largest)) : py::object(py::none());
}

// A design's closest pairs as Python sees them (DesignResult.closest, .clearance).
py::list closest_of(const PyDesign& d) {
  py::list out;
  for (std::size_t t = 0; t < d.result.targets.size(); ++t) {
    const std::optional<solver::ClosestPair>& c = d.result.targets[t].closest;
    if (!c) continue;
    py::dict e;
    e["target"] = t;
    e["distance"] = c->distance;
    e["link"] = c->link;
    e["other"] = c->other;
    out.append(std::move(e));
  }
  return out;
}

std::vector<PyDesign> with_catalog(std::vector<solver::DesignResult> results, const model::CatalogPtr& catalog) {
  std::vector<PyDesign> out;
  for (auto& r : results) out.push_back({std::move(r), catalog});
  return out;
}

namespace {

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

void bind_problem(py::module_& m) {
  py::class_<problems::Target>(m, "Target",
                               "A target of a problem: what the end effector must reach (docs/spec.md, "
                               "\"Targets\"), in the world frame.")
      .def_readonly("name", &problems::Target::name, "Its name (\"1\", \"2\", ... unless the file names it).")
      .def_property_readonly(
          "kind", [](const problems::Target& t) { return model::to_string(t.kind); },
          "\"pose\" (position and orientation), \"position\" or \"axis\" (position and the tool axis).")
      .def_property_readonly(
          "position", [](const problems::Target& t) { return Eigen::Vector3d(t.X_WT.translation()); },
          "p_T, metres (numpy, 3).")
      .def_property_readonly(
          "rotation", [](const problems::Target& t) { return Eigen::Matrix3d(t.X_WT.linear()); },
          "R_T (numpy, 3 x 3; the identity for a position or axis target).")
      .def_property_readonly(
          "pose", [](const problems::Target& t) { return Eigen::Matrix4d(t.X_WT.matrix()); },
          "The target frame as a homogeneous 4 x 4 matrix (numpy).")
      .def_property_readonly(
          "axis", [](const problems::Target& t) { return Eigen::Vector3d(t.axis); },
          "An axis target's tool axis (unit, numpy, 3).")
      .def_readonly("weight", &problems::Target::weight, "Its factor in E_task.")
      .def_readonly("tolerance", &problems::Target::tolerance, "An error up to this counts as zero.")
      .def("__repr__", [](const problems::Target& t) {
        return "<rdopt.Target '" + t.name + "': " + model::to_string(t.kind) + " at " +
               model::format_vector(t.X_WT.translation()) + ">";
      });

  py::class_<problems::Problem>(m, "Problem", "A task: its targets, module catalog, module count and reference point.")
      .def_readonly("name", &problems::Problem::name, "The problem's name (its file's, unless the file names it).")
      .def_readonly("num_modules", &problems::Problem::num_modules, "Modules per design.")
      .def_readonly("reference_point", &problems::Problem::reference_point,
                    "(E_task, E_design) bounding the hypervolume.")
      .def_property_readonly(
          "num_targets", [](const problems::Problem& p) { return p.targets.size(); }, "Number of target poses.")
      .def_readonly("targets", &problems::Problem::targets, "The targets (Target), in order.")
      .def_property_readonly(
          "root", [](const problems::Problem& p) { return Eigen::Matrix4d(p.X_WB.matrix()); },
          "The root frame B in the world, X_WB, as a homogeneous 4 x 4 matrix (numpy).")
      .def_property_readonly(
          "chain_axis", [](const problems::Problem& p) { return model::to_string(p.axis); },
          "\"+z\" or \"-z\": the direction the chain grows in, in the root frame.")
      .def_readonly("angle_weight", &problems::Problem::angle_weight, "Radians against metres in every pose error.")
      .def_readonly("content_hash", &problems::Problem::content_hash,
                    "The content hash of the problem file and the files it names (as front.json's problem_hash).")
      .def_property_readonly(
          "target_names",
          [](const problems::Problem& p) {
            std::vector<std::string> names;
            for (const auto& t : p.targets) names.push_back(t.name);
            return names;
          },
          "The targets' names, in order (\"1\", \"2\", ... unless the file names them).")
      .def_property_readonly(
          "module_types", [](const problems::Problem& p) { return p.catalog->format(p.types); },
          "The module types a design may use, e.g. \"R P Y O S F\".")
      .def("__repr__", [](const problems::Problem& p) {
        return "<rdopt.Problem '" + p.name + "': " + std::to_string(p.targets.size()) + " targets, " +
               std::to_string(p.num_modules) + " modules>";
      });
}

void bind_design_results(py::module_& m) {
  py::class_<solver::TargetResult>(m, "TargetResult", "One target of a design: the joint vector used and its error.")
      .def_property_readonly(
          "q", [](const solver::TargetResult& t) { return t.q; },
          "Joint vector (numpy, radians and metres; module order, O gives two values).")
      .def_readonly("error", &solver::TargetResult::error, "Pose error |e| = sqrt(|dp|^2 + angle^2).")
      .def_readonly("position_error", &solver::TargetResult::position_error, "|dp|, metres.")
      .def_readonly("angle_error", &solver::TargetResult::angle_error, "Rotation angle error, radians.")
      .def("__repr__", [](const solver::TargetResult& t) {
        return "<rdopt.TargetResult error " + model::format_number(t.error) + ", " + std::to_string(t.q.size()) +
               " joint values>";
      });

  py::class_<PyDesign>(m, "DesignResult", "A design (module types and lengths) with its joint vectors and errors.")
      .def_property_readonly(
          "modules", [](const PyDesign& d) { return d.catalog->format(d.result.design.types); },
          "Module types root to tip, e.g. \"P F O F O F\".")
      .def_property_readonly(
          "lengths", [](const PyDesign& d) { return to_vector(d.result.design.lengths); },
          "Module lengths root to tip (numpy, metres).")
      .def_property_readonly(
          "e_task", [](const PyDesign& d) { return d.result.e_task; }, "E_task: the sum of the target errors.")
      .def_property_readonly(
          "e_design", [](const PyDesign& d) { return d.result.e_design; },
          "E_design: joint and length costs (the paper's: DOF + total length).")
      .def_property_readonly(
          "dof", [](const PyDesign& d) { return d.catalog->joint_count(d.result.design.types); },
          "Number of joint variables.")
      .def_property_readonly(
          "targets", [](const PyDesign& d) { return d.result.targets; },
          "A TargetResult per target, in the problem's order.")
      .def_property_readonly(
          "q",
          [](const PyDesign& d) {
            Eigen::MatrixXd q(static_cast<Eigen::Index>(d.result.targets.size()),
                              d.catalog->joint_count(d.result.design.types));
            for (std::size_t t = 0; t < d.result.targets.size(); ++t)
              q.row(static_cast<Eigen::Index>(t)) = d.result.targets[t].q;
            return q;
          },
          "The joint vectors, one row per target (numpy, targets x joints).")
      .def_property_readonly(
          "errors",
          [](const PyDesign& d) {
            Eigen::VectorXd e(static_cast<Eigen::Index>(d.result.targets.size()));
            for (std::size_t t = 0; t < d.result.targets.size(); ++t)
              e[static_cast<Eigen::Index>(t)] = d.result.targets[t].error;
            return e;
          },
          "The error at each target (numpy); their sum is e_task.")
      .def_property_readonly(
          "loads", &loads_of,
          "Per joint (q's order), where the problem gives loads: a dict of its largest static torque (N m or N, "
          "signed), the target (0-based) where it occurs, its effort and load |torque| / effort (None where "
          "unlimited); empty without loads (docs/spec.md, \"Loads\").")
      .def_property_readonly(
          "max_load", &max_load_of,
          "The largest load over the limited joints (at most 1: within the limits); None if none is limited.")
      .def_property_readonly(
          "closest", &closest_of,
          "Per target, where the problem has a workcell: a dict of its closest pair, the target (0-based), their "
          "distance (m, negative when they overlap), the link's body name and the obstacle's or other link's name; "
          "empty without a workcell (docs/spec.md, \"Obstacles\").")
      .def_property_readonly(
          "clearance",
          [](const PyDesign& d) {
            const std::optional<double> c = d.result.clearance();
            return c ? py::object(py::float_(*c)) : py::object(py::none());
          },
          "The least distance of a closest pair over the targets, m (at least the problem's clearance when it "
          "holds); None without a workcell.")
      .def("__repr__", [](const PyDesign& d) {
        return "<rdopt.DesignResult " + d.catalog->format(d.result.design.types) + ": E_task " +
               model::format_number(d.result.e_task) + ", E_design " + model::format_number(d.result.e_design) + ">";
      });
}

PyDesign design_at(const PyFront& f, long i) {
  const long n = static_cast<long>(f.run.designs.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error("front index out of range");
  return {f.run.designs[static_cast<std::size_t>(i)], f.run.catalog};
}

// A run folder as rdopt solve writes one (solver/run/): front.json and the
// CSVs, the problem's copy, and the report unless report is False. Not a
// resumable run (no run.sqlite): show, export and verify read it.
void write_run_folder(const PyFront& f, const std::string& dir, const problems::Problem& problem, bool report) {
  if (!f.run.problem_hash.empty() && f.run.problem_hash != problem.content_hash) {
    throw py::value_error("the front was solved on a problem of content hash " + f.run.problem_hash + ", not " +
                          problem.source + "'s " + problem.content_hash + " (give the problem it was solved on)");
  }
  solver::RunResult run = f.run;
  run.made_by = std::string("rdopt ") + rdopt::kVersion + " (Python module)";
  py::gil_scoped_release release;
  solver::prepare_run_folder(dir);
  solver::keep_problem_files(dir, problem);
  solver::write_run_files(dir, run, f.search);
  if (!report) return;
  solver::ReportInfo info;
  info.method = run.method;
  info.budget = f.budget.empty() ? "budget not recorded" : f.budget;
  info.seed = run.seed;
  info.reference_hypervolume = solver::reference_hypervolume(problem);
  info.complete = !f.interrupted && !f.stopped_early;
  info.resume_command = "rdopt.solve (a Python run is not resumable)";
  solver::write_report(dir, problem, run, f.search.trials, info);
}

// The front plot of a run folder's report (solver/run/pictures.hpp), with
// labelled marks over it: (label, e_task, e_design) each.
std::string plot_svg(const PyFront& f, const problems::Problem& problem, const std::string& title,
                     const std::vector<std::tuple<std::string, double, double>>& marks,
                     std::optional<double> e_task_max) {
  solver::FrontPlotOptions o;
  for (const auto& [label, e_task, e_design] : marks) o.marks.push_back({label, e_task, e_design});
  o.e_task_max = e_task_max;
  if (e_task_max && !(*e_task_max > 0)) throw py::value_error("e_task_max must be positive");
  return solver::front_plot_svg(problem, f.search.trials, f.run, solver::representatives(f.run), title, o);
}

void bind_front(py::module_& m) {
  py::class_<PyFront>(m, "Front",
                      "A search's Pareto front: a sequence of DesignResults by E_task, with the points as an (n, 2) "
                      "array and how the search ended.")
      .def("__len__", [](const PyFront& f) { return f.run.designs.size(); })
      .def("__getitem__", &design_at, py::arg("index"), "The index-th design (by E_task; negative from the end).")
      .def(
          "__iter__", [](const PyFront& f) { return py::iter(py::cast(with_catalog(f.run.designs, f.run.catalog))); },
          "The designs by E_task.")
      .def_property_readonly(
          "designs", [](const PyFront& f) { return with_catalog(f.run.designs, f.run.catalog); },
          "The designs as a list, by E_task.")
      .def_property_readonly(
          "points",
          [](const PyFront& f) {
            Eigen::MatrixXd p(static_cast<Eigen::Index>(f.run.designs.size()), 2);
            for (std::size_t i = 0; i < f.run.designs.size(); ++i) {
              p(static_cast<Eigen::Index>(i), 0) = f.run.designs[i].e_task;
              p(static_cast<Eigen::Index>(i), 1) = f.run.designs[i].e_design;
            }
            return p;
          },
          "(E_task, E_design) of every design (numpy, n x 2).")
      .def_property_readonly(
          "hypervolume", [](const PyFront& f) { return f.run.hypervolume; },
          "Area the front dominates within the problem's reference point.")
      .def_property_readonly(
          "reference_point", [](const PyFront& f) { return f.run.reference_point; },
          "The hypervolume's reference point (E_task, E_design).")
      .def_property_readonly(
          "method", [](const PyFront& f) { return f.run.method; }, "\"hybrid\" or \"blackbox\".")
      .def_property_readonly(
          "seed", [](const PyFront& f) { return f.run.seed; }, "The search's seed.")
      .def_property_readonly(
          "wall_time_s", [](const PyFront& f) { return f.run.wall_time_s; }, "Seconds the search ran.")
      .def_property_readonly(
          "evaluations", [](const PyFront& f) { return f.run.evaluations; },
          "Structures solved (hybrid) or designs evaluated (black box).")
      .def_readonly("interrupted", &PyFront::interrupted, "True if Ctrl-C stopped the search (rdopt.Interrupted).")
      .def_readonly("stopped_early", &PyFront::stopped_early, "True if the progress callback stopped the search.")
      .def("plot_svg", &plot_svg, py::arg("problem"), py::arg("title") = "",
           py::arg("marks") = std::vector<std::tuple<std::string, double, double>>{},
           py::arg("e_task_max") = std::nullopt,
           "The front plot of the run folder's report (front.svg) as SVG text: the front's points and staircase, "
           "the representatives labelled, the search's evaluated designs faint (a front read back has none), and "
           "`marks`, (label, e_task, e_design) tuples, as labelled black crosses over it; the E_task axis ends at "
           "e_task_max if given.")
      .def("write_run_folder", &write_run_folder, py::arg("dir"), py::arg("problem"), py::arg("report") = true,
           "Writes a run folder as rdopt solve does (front.json, trials.csv, history.csv, structures.csv, the "
           "problem's copy in problem/, and report.html with its plots, pictures and URDFs unless report is "
           "False) into `dir`, new or empty. rdopt show, export and verify read it; it is not resumable (no "
           "run.sqlite). Raises RunFolderError (an OSError) if it cannot be written, ValueError for another "
           "problem's front.")
      .def(
          "to_json", [](const PyFront& f) { return solver::to_json(f.run); },
          "front.json text in docs/spec.md's layout (rdopt verify, rdopt show and rdopt export read it).")
      .def("__repr__", [](const PyFront& f) {
        return "<rdopt.Front " + f.run.method + " on '" + f.run.problem + "': " + std::to_string(f.run.designs.size()) +
               " designs, hypervolume " + model::format_number(f.run.hypervolume) +
               (f.interrupted     ? ", interrupted"
                : f.stopped_early ? ", stopped early"
                                  : "") +
               ">";
      });
}

// A front file read back (a run folder's front.json, or any file in SPEC's
// layout), with its per-target values file if it names one (from beside it),
// for `problem`, the one it was solved on (its name and content hash checked).
// Position and angle errors the file does not hold (a values file holds none)
// are recomputed by FK.
PyFront load_front(const std::string& path, const problems::Problem& problem) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file = fs::is_directory(path, ec) ? fs::path(path) / "front.json" : fs::path(path);
  const auto read = [](const fs::path& f) {
    try {
      return problems::read_result_file(f, problems::kMaxResultBytes);
    } catch (const problems::FileError& e) {
      throw py::value_error(e.what());
    }
  };
  const std::string text = read(file);
  PyFront out;
  try {
    const solver::ProblemReference named = solver::result_problem(text);
    if (!named.name.empty() && named.name != problem.name) {
      throw py::value_error(file.string() + ": a front of problem '" + named.name + "', not of '" + problem.name + "'");
    }
    if (!named.hash.empty() && named.hash != problem.content_hash) {
      throw py::value_error(file.string() + ": solved on a problem of content hash " + named.hash + ", not " +
                            problem.source + "'s " + problem.content_hash + " (give the problem it was solved on)");
    }
    out.run = solver::run_result_from_json(text, problem.catalog, [&](const std::string& name) {
      return read(file.parent_path() / fs::path(name).filename());  // beside it, never elsewhere
    });
    for (solver::DesignResult& d : out.run.designs) {
      const bool measured = std::none_of(d.targets.begin(), d.targets.end(), [](const solver::TargetResult& t) {
        return std::isnan(t.position_error) || std::isnan(t.angle_error);
      });
      if (measured) continue;
      std::vector<Eigen::VectorXd> q;
      for (const solver::TargetResult& t : d.targets) q.push_back(t.q);
      const solver::DesignResult fk = solver::recompute(problem, d.design, q);
      for (std::size_t t = 0; t < d.targets.size(); ++t) {
        d.targets[t].position_error = fk.targets[t].position_error;
        d.targets[t].angle_error = fk.targets[t].angle_error;
      }
    }
  } catch (const std::invalid_argument& e) {
    throw py::value_error(file.string() + ": " + e.what());
  }
  return out;
}

}  // namespace

void bind_results(py::module_& m) {
  py::register_exception<solver::RunFolderError>(m, "RunFolderError", PyExc_OSError).attr("__doc__") =
      "A run folder that cannot be written as asked: one line naming the file and what is wrong. An OSError.";
  bind_problem(m);
  bind_design_results(m);
  bind_front(m);
  m.def("load_front", &load_front, py::arg("path"), py::arg("problem"),
        "Reads a front back: a run folder (its front.json and, for a large front, front.targets.f64) or a front "
        "file in docs/spec.md's layout, for `problem`, the Problem it was solved on (a problem of another name or "
        "content hash raises ValueError, as does a malformed file). Returns a Front.");
}

}  // namespace rdopt::python
