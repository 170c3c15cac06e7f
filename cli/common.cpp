#include "cli/common.hpp"

#include "rdopt/problems/text_file.hpp"
#include "rdopt/solver/pareto/pareto.hpp"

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

StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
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

void write_file_atomic(const std::filesystem::path& path, const std::string& text, Durability durability) {
  const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    throw UserError("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
                  (durability == Durability::kUnsynced || ::fsync(fileno(f)) == 0);
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    std::filesystem::remove(tmp);
    throw UserError("cannot write " + path.string() + ": " + std::strerror(ok ? errno : err));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw UserError("cannot write " + path.string() + ": " + ec.message());
  }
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

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no "-0.000"
  return s;
}

std::string format_vector(const Eigen::VectorXd& v, int digits) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) s += ", ";
    s += fixed(v[i], digits);
  }
  return s + "]";
}

namespace {

// The hypervolume of a front given as CSV (bench/merge_fronts.py: a header
// row naming e_task and e_design, then one row per design), from its points.
std::optional<double> csv_front_hypervolume(const std::string& text, const solver::Point2& reference) {
  std::istringstream in(text);
  std::string line;
  const auto split = [](const std::string& row) {
    std::vector<std::string> cells;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  if (!std::getline(in, line)) return std::nullopt;
  const std::vector<std::string> header = split(line);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t task = column("e_task"), design = column("e_design");
  if (task >= header.size() || design >= header.size()) return std::nullopt;
  std::vector<solver::Point2> points;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) return std::nullopt;
    try {
      std::size_t used_task = 0, used_design = 0;
      const double t = std::stod(cells[task], &used_task), d = std::stod(cells[design], &used_design);
      if (used_task != cells[task].size() || used_design != cells[design].size()) return std::nullopt;
      if (!std::isfinite(t) || !std::isfinite(d)) return std::nullopt;
      points.push_back({t, d});
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  const double hv = solver::hypervolume(points, reference);
  return hv > 0 ? std::optional<double>(hv) : std::nullopt;
}

}  // namespace

std::optional<double> reference_hypervolume(const problems::Problem& problem) {
  if (problem.reference_front.empty()) return std::nullopt;
  std::string text;
  try {
    text = problems::read_result_file(problem.reference_front, problems::kMaxResultBytes);
  } catch (const problems::FileError&) {
    return std::nullopt;  // a run is then quoted without a percentage
  }
  // A front of points only (a large task's, whose joint vectors would not fit
  // a repository): its hypervolume from the problem's reference point.
  const std::string& name = problem.reference_front;
  if (name.ends_with(".csv") || name.ends_with(".csv.gz")) {
    return csv_front_hypervolume(text, {problem.reference_point[0], problem.reference_point[1]});
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    const auto r = j.at("reference_point").get<std::vector<double>>();
    if (r.size() != 2 || r[0] != problem.reference_point[0] || r[1] != problem.reference_point[1]) return std::nullopt;
    const double hv = j.at("hypervolume").get<double>();
    if (!(hv > 0) || !std::isfinite(hv)) return std::nullopt;
    return hv;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace rdopt::cli
