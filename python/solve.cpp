// rdopt.solve: either search, with a progress callback, and Ctrl-C that stops
// it at the next generation and hands back the front found so far.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <exception>
#include <thread>

#include "python/bindings.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/solver/search/search.hpp"

namespace rdopt::python {

namespace {

// rdopt.Interrupted, raised by solve on Ctrl-C: a KeyboardInterrupt (so an
// uncaught one ends a script as Ctrl-C does) that carries `.front`.
py::object& interrupted_type() {
  static py::object type;
  return type;
}

// What the progress callback sees.
struct PyProgress {
  double elapsed_s, budget_s;
  long long trials, max_trials, evaluations;
  std::size_t front_size;
  double hypervolume;
};

// The search's callback, with the GIL taken: Python's pending signals first
// (a KeyboardInterrupt stops the search), then the user's callback (False
// stops it; an exception stops it and is raised once the search is back).
class Monitor {
 public:
  explicit Monitor(py::object progress) : progress_(std::move(progress)) {}

  bool operator()(const solver::SearchProgress& p) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
        PyErr_Clear();
        interrupted_ = true;
      } else {
        error_ = std::make_exception_ptr(py::error_already_set());
      }
      return false;
    }
    if (progress_.is_none()) return true;
    try {
      const py::object r = progress_(
          PyProgress{p.elapsed_s, p.budget_s, p.trials, p.max_trials, p.evaluations, p.front_size, p.hypervolume});
      if (!r.is_none() && !r.cast<bool>()) stopped_ = true;
    } catch (const py::error_already_set&) {
      error_ = std::current_exception();
    }
    return !stopped_ && !error_;
  }

  bool interrupted() const { return interrupted_; }
  bool stopped() const { return stopped_; }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  py::object progress_;
  bool interrupted_ = false, stopped_ = false;
  std::exception_ptr error_;
};

PyFront solve(const problems::Problem& p, const std::string& method, std::optional<double> time, long long budget,
              std::uint64_t seed, int workers, py::object progress) {
  const std::optional<solver::Method> m = solver::method_from_string(method);
  if (!m) throw py::value_error("method must be hybrid or blackbox, got '" + method + "'");
  if (!progress.is_none() && !PyCallable_Check(progress.ptr())) throw py::type_error("progress must be callable");
  solver::SearchOptions o;
  o.method = *m;
  o.budget = {.seconds = time, .count = budget};
  o.run.seed = seed;
  // 0, as rdopt solve's --workers 0: one per core.
  o.run.workers = workers == 0 ? std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 256) : workers;
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  Monitor monitor(std::move(progress));
  o.run.on_progress = std::ref(monitor);
  solver::SearchResult r;
  {
    py::gil_scoped_release release;
    r = solver::run_search(p, o);
  }
  monitor.rethrow();
  std::string budget_text = time ? model::format_number(*time) + " s" : "";
  if (budget > 0) {
    budget_text += (budget_text.empty() ? "" : ", ") + std::to_string(budget) +
                   (*m == solver::Method::kBlackBox ? " trials" : " structures");
  }
  PyFront front;
  front.run = r.to_run_result(p, method, seed);
  front.interrupted = monitor.interrupted();
  front.stopped_early = monitor.stopped();
  front.budget = budget_text;
  front.search = std::move(r);
  if (front.interrupted) {
    py::object e = interrupted_type()("solve was interrupted: the front so far is this exception's .front (" +
                                      std::to_string(front.run.designs.size()) + " designs)");
    e.attr("front") = py::cast(std::move(front));
    PyErr_SetObject(interrupted_type().ptr(), e.ptr());
    throw py::error_already_set();
  }
  return front;
}

}  // namespace

void bind_solve(py::module_& m) {
  interrupted_type() = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "rdopt.Interrupted",
      "Ctrl-C stopped rdopt.solve at its next generation; .front is the Front found so far (its .interrupted is "
      "True). A KeyboardInterrupt.",
      PyExc_KeyboardInterrupt, nullptr));
  m.attr("Interrupted") = interrupted_type();

  py::class_<PyProgress>(m, "Progress", "What solve's progress callback gets after every generation (or batch).")
      .def_readonly("elapsed_s", &PyProgress::elapsed_s, "Seconds so far.")
      .def_readonly("budget_s", &PyProgress::budget_s, "The time budget in seconds (0: none).")
      .def_readonly("trials", &PyProgress::trials, "Structures solved (hybrid) or trials run (black box) so far.")
      .def_readonly("max_trials", &PyProgress::max_trials, "The work budget (0: none).")
      .def_readonly("evaluations", &PyProgress::evaluations, "Evaluations so far.")
      .def_readonly("front_size", &PyProgress::front_size, "Designs on the front so far.")
      .def_readonly("hypervolume", &PyProgress::hypervolume, "The front's hypervolume so far.")
      .def("__repr__", [](const PyProgress& p) {
        return "<rdopt.Progress " + std::to_string(p.elapsed_s) + " s, " + std::to_string(p.trials) + " trials, " +
               std::to_string(p.front_size) + " designs, hypervolume " + std::to_string(p.hypervolume) + ">";
      });

  m.def("solve", &solve, py::arg("problem"), py::arg("method") = "hybrid", py::arg("time") = std::nullopt,
        py::arg("budget") = 0, py::arg("seed") = 1, py::arg("workers") = 0, py::arg("progress") = py::none(),
        "rdopt solve: the Pareto front (a Front: DesignResults by E_task, .points an (n, 2) array) within `time` "
        "seconds and/or `budget` structures (hybrid) or trials (blackbox); neither given: the method's default "
        "(rdopt solve's: the hybrid 60 s, the black box 70,000 trials). Same seed and work budget, same front, on "
        "any number of `workers` (processes for the hybrid, threads for the black box; 0: one per core).\n\n"
        "progress(p: Progress) is called after every generation; returning False stops the search (the Front's "
        ".stopped_early is then True). Ctrl-C stops it at the next generation and raises rdopt.Interrupted, whose "
        ".front is the front found so far.");
}

}  // namespace rdopt::python
