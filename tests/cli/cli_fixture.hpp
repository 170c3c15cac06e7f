// Helpers of the command-line tests: run the rdopt binary, read what it
// wrote, make scratch folders and small problems.
#pragma once

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

namespace rdopt::testing::cli {

namespace fs = std::filesystem;

struct CommandRun {
  int code;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs rdopt with `args` (shell syntax) from the source directory, or from
// `cwd`; with prefix = false, `args` is the whole command.
inline CommandRun run_rdopt(const std::string& args, const std::string& cwd = RDOPT_SOURCE_DIR, bool prefix = true) {
  const fs::path dir = fs::temp_directory_path() / ("rdopt_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = "cd " + cwd + " && " + (prefix ? std::string(RDOPT_BINARY) + " " : std::string()) + args +
                          " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

inline int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

inline fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rdopt_cli_files_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

inline const std::string kArmA =
    "--problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045";

// Starts rdopt in the background, returns its pid.
inline pid_t spawn_rdopt(const std::string& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd =
        std::string("cd ") + RDOPT_SOURCE_DIR + " && exec " + RDOPT_BINARY + " " + args + " >" + log.string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Waits until a spawned run has committed some batches (its store's
// write-ahead log holds `wal_bytes`; at most 60 s), then kills it with
// SIGKILL. Its wait status.
inline int kill_once_stored(pid_t pid, const fs::path& run_folder, std::uintmax_t wal_bytes) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path wal = run_folder / "run.sqlite-wal";
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 60) {
    std::error_code ec;
    if (fs::exists(wal, ec) && fs::file_size(wal, ec) >= wal_bytes) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Waits for a spawned run to end, at most `seconds`: one still going then is
// killed, so that a test fails instead of hanging. Its wait status, or none.
inline std::optional<int> wait_for_exit(pid_t pid, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return std::nullopt;
}

inline std::string designs_of(const fs::path& front) {
  nlohmann::json j = nlohmann::json::parse(slurp(front));
  return j["designs"].dump() + j["hypervolume"].dump();
}

inline fs::path small_problem(const std::string& name, int modules) {
  const fs::path p = scratch(name + ".yaml");
  std::ofstream(p) << "name: " << name << "\nchain_axis: +z\nmodules: " << modules << "\ntargets:\n"
                   << "  - {position: [0.15, 0.0, 0.2], rpy: [0, 0.8, 0]}\n"
                   << "  - {position: [0.0, 0.1, 0.3], rpy: [0, 0, 0]}\n"
                   << "  - {position: [-0.2, 0.0, 0.1], rpy: [0, -1.2, 0]}\n";
  return p;
}

}  // namespace rdopt::testing::cli
