#include "cli/common.hpp"

#include "rdopt/model/format.hpp"
#include "rdopt/solver/inner/clearances.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <csignal>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

namespace rdopt::cli {

namespace {
std::atomic<int> g_stop_signal{0};
char g_exit_line[1024] = {0};  // exit_at_once's line: written by the handler (async-signal-safe calls only)
std::size_t g_exit_line_size = 0;
extern "C" void request_stop(int sig) {
  if (g_exit_line_size > 0) {
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, g_exit_line, g_exit_line_size);
    ::_exit(128 + sig);
  }
  g_stop_signal = sig;
}
}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop_signal = 0;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

// Once exit_at_once armed its line it stays armed for the whole command: an
// MPI launcher's SIGTERM while the run's files are written (a worker rank
// killed after the last reply) still says where the replies are, where the
// default action ended rank 0 without a word.
StopOnSignal::~StopOnSignal() {
  const auto after = g_exit_line_size > 0 ? request_stop : SIG_DFL;
  std::signal(SIGINT, after);
  std::signal(SIGTERM, after);
}

void StopOnSignal::exit_at_once(const std::string& line) {
  g_exit_line_size = 0;
  const std::size_t n = std::min(line.size(), sizeof g_exit_line - 2);
  std::memcpy(g_exit_line, line.data(), n);
  g_exit_line[n] = '\n';
  g_exit_line_size = n + 1;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

bool StopOnSignal::requested() { return g_stop_signal.load() != 0; }

int StopOnSignal::exit_code() {
  const int sig = g_stop_signal.load();
  return sig == 0 ? 0 : 128 + sig;
}

void announce_mpi_resume(const std::string& out, const std::string& resume) {
  std::fprintf(stderr,
               "rdopt: note: mpirun ends the whole job when a rank dies; every reply is stored in %s/run.sqlite as it "
               "arrives, so a run ended so continues with: %s\n",
               out.c_str(), resume.c_str());
}

namespace {

double busy_percent(double busy_s, double of_s) { return of_s > 0 ? 100.0 * std::clamp(busy_s / of_s, 0.0, 1.0) : 0.0; }

// The workers' and the search process's busy shares of the search's wall time, in %.
std::pair<double, double> busy_shares(const solver::SearchResult& s) {
  return {busy_percent(s.worker_busy_s, s.workers * s.wall_time_s),
          busy_percent(s.wall_time_s - s.reply_wait_s, s.wall_time_s)};
}

}  // namespace

void print_worker_usage(const solver::SearchResult& s) {
  if (s.workers <= 0) return;
  const auto [workers, search] = busy_shares(s);
  std::printf("workers      %d, busy %.1f %% of %.1f s; the search process busy %.1f %%\n", s.workers, workers,
              s.wall_time_s, search);
}

std::map<std::string, std::string> worker_usage_meta(const solver::SearchResult& s) {
  if (s.workers <= 0) return {};
  const auto [workers, search] = busy_shares(s);
  return {{"worker_busy_percent", model::fixed(workers, 1)}, {"search_busy_percent", model::fixed(search, 1)}};
}

std::string shell_quote(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
    return std::isalnum(c) || std::strchr("_-./+:=@%,", c) != nullptr;
  });
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string command_line(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + shell_quote(w);
  return out;
}

int run_program(const std::string& program, const std::vector<std::string>& args) {
  std::vector<std::string> words = {program};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int started = ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool rsvg_convert(const std::filesystem::path& svg, const std::filesystem::path& png) {
  const int converted = run_program("rsvg-convert", {"-o", png.string(), svg.string()});
  if (converted > 0) std::fprintf(stderr, "rdopt: note: rsvg-convert failed; no front.png\n");
  return converted == 0;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::string item;
  std::istringstream in(text);
  auto flush = [&] {
    if (item.empty()) return;
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size()) throw UserError(option + ": '" + item + "' is not a number");
    if (!std::isfinite(v)) throw UserError(option + ": '" + item + "' is not finite");
    out.push_back(v);
    item.clear();
  };
  for (char c : text) {
    if (c == ',' || c == ' ' || c == '\t') {
      flush();
    } else {
      item += c;
    }
  }
  flush();
  if (out.empty()) throw UserError(option + ": no numbers given");
  return out;
}

problems::Problem load_problem_or_fail(const std::string& path, const problems::InputReader& read) {
  // A large targets CSV takes seconds to read: a line every 5 s meanwhile,
  // and what the targets cost once read.
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread watch([&] {
    std::unique_lock<std::mutex> lock(m);
    for (int waited = 5; !cv.wait_for(lock, std::chrono::seconds(5), [&] { return done; }); waited += 5) {
      std::fprintf(stderr, "rdopt: reading %s and the files it names (%d s)\n", path.c_str(), waited);
    }
  });
  const auto stop = [&] {  // wakes the watcher at once
    {
      const std::lock_guard<std::mutex> lock(m);
      done = true;
    }
    cv.notify_one();
    watch.join();
  };
  problems::Problem p;
  try {
    p = problems::load_problem(path, read);
  } catch (const problems::ProblemError& e) {
    stop();
    throw UserError(e.what());
  } catch (...) {
    stop();
    throw;
  }
  stop();
  if (!p.workcell.empty()) {
    std::fprintf(stderr,
                 "rdopt: note: %s gives a workcell (%zu obstacles%s): every pose of its designs keeps its links "
                 "%s m clear; front.json, eval, show and design give each design's closest pairs, verify re-checks "
                 "them by FCL, the MJCF and URDF carry them, the report draws them (docs/spec.md, \"Obstacles\")\n",
                 path.c_str(), p.workcell.obstacles.size(), p.workcell.self_collision ? ", self-collision" : "",
                 model::format_number(p.workcell.clearance).c_str());
    for (std::size_t t = 0; t < p.targets.size(); ++t) {
      for (const std::string& o : solver::obstacles_at(p.workcell, p.targets[t].X_WT.translation())) {
        std::fprintf(stderr, "rdopt: warning: %s: target %zu (%s) is inside obstacle \"%s\"\n", path.c_str(), t + 1,
                     p.targets[t].name.c_str(), o.c_str());
      }
    }
  }
  if (solver::has_loads(p)) {
    std::fprintf(stderr,
                 "rdopt: note: %s gives loads (a payload or joint efforts): every pose of its designs holds the "
                 "actuator limits; front.json, the report, eval, show and design give each design's loads and the "
                 "exports carry the efforts (docs/spec.md, \"Loads\")\n",
                 path.c_str());
  }
  if (p.targets.size() >= 10000) {
    std::uintmax_t bytes = 0;
    for (const problems::InputFile& f : p.files) bytes += f.bytes;
    // Each target is held as the problem's and once more as the solvers' (model::Target) per evaluation.
    const double mb = static_cast<double>(p.targets.size() * (sizeof(problems::Target) + sizeof(model::Target))) / 1e6;
    std::fprintf(stderr,
                 "rdopt: %s: %zu targets (%.1f MB of files) read in %.1f s; they take ~%.0f MB of memory "
                 "in each process\n",
                 path.c_str(), p.targets.size(), static_cast<double>(bytes) / 1e6,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), mb);
  }
  return p;
}

int resolve_workers(int requested, const std::string& option) {
  constexpr int kMaxWorkers = 256;
  if (requested < 0 || requested > kMaxWorkers) {
    throw UserError(option + " must be from 1 to " + std::to_string(kMaxWorkers) + " (0: one per core), got " +
                    std::to_string(requested));
  }
  if (requested > 0) return requested;
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(std::min<unsigned>(n, kMaxWorkers));
}

solver::NlpPath parse_nlp_path(const std::string& text) {
  if (text == "auto") return solver::NlpPath::kAuto;
  if (text == "ipopt") return solver::NlpPath::kIpopt;
  if (text == "sparse") return solver::NlpPath::kSparse;
  throw UserError("--nlp must be auto, ipopt or sparse, got '" + text + "'");
}

solver::IkBackend parse_ik_backend(const std::string& text) {
  if (text == "lm") return solver::IkBackend::kLevenbergMarquardt;
  if (text == "ceres") return solver::IkBackend::kCeres;
  throw UserError("--ik-backend must be lm or ceres, got '" + text + "'");
}

void check_ik_backend(solver::IkBackend backend, const problems::Problem& problem, const std::string& file) {
  if (backend != solver::IkBackend::kCeres || (!problem.has_torque_limits() && problem.workcell.empty())) return;
  throw UserError(file + ": --ik-backend ceres holds no torque limits and no clearances, and the problem gives " +
                  (problem.has_torque_limits() ? "torque limits" : "a workcell") + "; use --ik-backend lm");
}

ProgressPrinter::ProgressPrinter(double tty_interval_s, double log_interval_s)
    : tty_(::isatty(STDERR_FILENO) != 0), interval_s_(tty_ ? tty_interval_s : log_interval_s) {}

void ProgressPrinter::update(double elapsed_s, const std::string& text) {
  if (elapsed_s - last_ < interval_s_) return;
  last_ = elapsed_s;
  if (tty_) {
    std::fprintf(stderr, "\r%s   ", text.c_str());
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
}

void ProgressPrinter::finish() {
  if (tty_) std::fprintf(stderr, "\r%90s\r", "");
}

std::string format_vector(const Eigen::VectorXd& v, int digits) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) s += ", ";
    s += model::fixed(v[i], digits);
  }
  return s + "]";
}

std::string constraint_heading(const problems::Problem& problem) {
  return std::string(problem.has_torque_limits() ? "load   " : "") + (problem.workcell.empty() ? "" : "clear.  ");
}

std::string constraint_cells(const problems::Problem& problem, const solver::DesignResult& design) {
  char buf[64] = "";
  if (problem.has_torque_limits()) {
    const std::optional<double> load = solver::max_load(problem, design);
    std::snprintf(buf, sizeof buf, "%-7s", load ? model::fixed(*load, 3).c_str() : "-");
  }
  std::string out = buf;
  if (!problem.workcell.empty()) {
    std::optional<double> least = design.clearance();
    if (!least) {  // a front read back from its file: measured at its joint vectors
      std::vector<Eigen::VectorXd> q;
      for (const solver::TargetResult& t : design.targets) q.push_back(t.q);
      for (const solver::ClosestPair& c : solver::closest_pairs(problem, design.design, q))
        least = std::min(least.value_or(c.distance), c.distance);
    }
    std::snprintf(buf, sizeof buf, "%-8s", least ? model::fixed(*least, 4).c_str() : "-");
    out += buf;
  }
  return out;
}

void print_closest(const problems::Problem& problem, const solver::DesignResult& r) {
  std::vector<Eigen::VectorXd> q;
  for (const solver::TargetResult& t : r.targets) q.push_back(t.q);
  const std::vector<solver::ClosestPair> closest = solver::closest_pairs(problem, r.design, q);
  if (closest.empty()) return;
  std::printf("\nclosest   %-12s  %10s  %-14s  %s\n", "target", "distance", "link", "obstacle or link");
  double least = closest.front().distance;
  for (std::size_t t = 0; t < closest.size(); ++t) {
    const solver::ClosestPair& c = closest[t];
    least = std::min(least, c.distance);
    std::printf("          %-12s  %8s m  %-14s  %s\n", problem.targets[t].name.c_str(),
                model::fixed(c.distance, 4).c_str(), c.link.c_str(), c.other.c_str());
  }
  std::printf("          least %s m, clearance %s m asked\n", model::fixed(least, 4).c_str(),
              model::format_number(problem.workcell.clearance).c_str());
}

}  // namespace rdopt::cli
