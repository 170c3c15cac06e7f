// The rdopt binary's runs end to end: solve and enumerate write verifiable
// run folders, refuse bad budgets, and resume killed or complete runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace {

using namespace rdopt::testing::cli;

// kill -9 mid-run, resume, and get exactly the front of an uninterrupted run.
void kill_and_resume(const std::string& name, const std::string& args, std::uintmax_t wal_bytes) {
  const fs::path whole = scratch(name + "-whole"), cut = scratch(name + "-cut");
  fs::remove_all(whole);
  fs::remove_all(cut);
  ASSERT_EQ(run_rdopt(args + " --out " + whole.string()).code, 0);
  const pid_t pid = spawn_rdopt(args + " --out " + cut.string(), scratch(name + "-cut.log"));
  const int status = kill_once_stored(pid, cut, wal_bytes);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed; kill it sooner";
  ASSERT_TRUE(fs::exists(cut / "run.sqlite"));
  // show says how to continue it, whether or not a snapshot was written (every 10 s).
  const CommandRun shown = run_rdopt("show " + cut.string());
  EXPECT_NE((shown.out + shown.err).find("continue it with: rdopt solve --resume " + cut.string()), std::string::npos)
      << shown.out << shown.err;
  // Its stored evaluations are its resume: compacting it is refused.
  const CommandRun compacted = run_rdopt("compact " + cut.string());
  EXPECT_EQ(compacted.code, 2);
  EXPECT_NE(compacted.err.find("the run is not complete"), std::string::npos) << compacted.err;
  // Other settings are not taken silently: the run keeps those it started with.
  const CommandRun changed = run_rdopt("solve --resume " + cut.string() + " --seed 5");
  EXPECT_EQ(changed.code, 2);
  EXPECT_NE(changed.err.find("give no --seed"), std::string::npos) << changed.err;
  const CommandRun again = run_rdopt("solve --resume " + cut.string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("taken from run.sqlite"), std::string::npos) << again.out;
  EXPECT_EQ(designs_of(cut / "front.json"), designs_of(whole / "front.json"));
  EXPECT_EQ(run_rdopt("verify " + (cut / "front.json").string() + " --problem problems/arm.yaml").code, 0);
  // A complete run is not resumed again.
  const CommandRun done = run_rdopt("solve --resume " + cut.string());
  EXPECT_EQ(done.code, 2);
  EXPECT_NE(done.err.find("is complete"), std::string::npos) << done.err;
  EXPECT_NE(run_rdopt("show " + cut.string()).out.find("run.sqlite: the run is complete"), std::string::npos);
}

// A complete run given a larger budget of its kind goes on to the front of a run started with that budget
// (the replay takes every stored evaluation); a smaller budget, or one of another kind, is refused.
void extend_run(const std::string& name, const std::string& args, const std::string& small, const std::string& large) {
  const fs::path direct = scratch(name + "-direct"), grown = scratch(name + "-grown");
  fs::remove_all(direct);
  fs::remove_all(grown);
  ASSERT_EQ(run_rdopt(args + " " + large + " --out " + direct.string()).code, 0);
  ASSERT_EQ(run_rdopt(args + " " + small + " --out " + grown.string()).code, 0);
  const std::string before = designs_of(grown / "front.json");
  const CommandRun same = run_rdopt("solve --resume " + grown.string() + " " + small);
  EXPECT_EQ(same.code, 2);
  EXPECT_NE(same.err.find("must be above the run's"), std::string::npos) << same.err;
  const CommandRun timed = run_rdopt("solve --resume " + grown.string() + " --time 30");
  EXPECT_EQ(timed.code, 2);
  EXPECT_NE(timed.err.find("the run has no time budget to raise"), std::string::npos) << timed.err;
  EXPECT_EQ(designs_of(grown / "front.json"), before);  // refused: nothing touched
  const CommandRun more = run_rdopt("solve --resume " + grown.string() + " " + large);
  ASSERT_EQ(more.code, 0) << more.err;
  EXPECT_NE(more.out.find("taken from run.sqlite"), std::string::npos) << more.out;
  EXPECT_NE(designs_of(grown / "front.json"), before);
  EXPECT_EQ(designs_of(grown / "front.json"), designs_of(direct / "front.json"));
  EXPECT_EQ(run_rdopt("verify " + grown.string()).code, 0);
  EXPECT_EQ(run_rdopt("solve --resume " + grown.string()).code, 2);  // complete again
}

TEST(Cli, SolveBlackboxWritesAVerifiableRunAndRefusesToOverwriteIt) {
  const fs::path out = scratch("bb-run");
  fs::remove_all(out);
  const CommandRun r = run_rdopt(
      "solve --method blackbox --problem problems/arm.yaml --trials 200 --seed 2 --workers 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("trials       200"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("representatives"), std::string::npos) << r.out;
  for (const char* f : {"front.json", "trials.csv", "history.csv"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(lines(slurp(out / "trials.csv")), 201);  // header + one row per trial
  EXPECT_EQ(lines(slurp(out / "history.csv")), 5);   // header + 4 generations
  const CommandRun v = run_rdopt("verify " + (out / "front.json").string() + " --problem problems/arm.yaml");
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("verified"), std::string::npos);
  // A second run into the same folder is refused and touches nothing.
  const std::string before = slurp(out / "front.json");
  const CommandRun again =
      run_rdopt("solve --method blackbox --problem problems/arm.yaml --trials 50 --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("already holds a run"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(out / "front.json"), before);
}

TEST(Cli, SolveRejectsBadBudgetsMethodsAndFolders) {
  const fs::path file = scratch("a-file");
  std::ofstream(file) << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--method annealing --trials 10", "unknown method 'annealing'"},
      {"--trials 0", "--trials: must be positive"},
      {"--trials -3", "--trials: must be a whole number from 1"},
      {"--time 0", "--time must be positive"},
      {"--time -2", "--time must be positive"},
      {"--time 1 --workers 100000", "--workers must be from 1 to 256"},
      {"--time 1 --workers -1", "--workers must be from 1 to 256"},
      {"--time 1 --seed -1", "--seed: must be a whole number from 0, got '-1'"},
      {"--time 1 --seed 18446744073709551616", "--seed: must be at most 18446744073709551615"},  // 2^64
      {"--time nan", "--time must be positive"},
      {"--time inf", "--time inf is no time limit; give --structures as well"},
      {"--method blackbox --time 1e12", "--time 1e+12 is no time limit; give --trials as well"},
      {"--method blackbox --trials 99999999999999999999999", "--trials: must be at most 1000000000000"},
      {"--structures 1000000000001", "--structures: must be at most 1000000000000"},
      {"--structures 3.5", "--structures: must be a whole number from 1"},
  };
  for (const auto& [args, expected] : cases) {
    const fs::path out = scratch("never");
    const CommandRun r = run_rdopt("solve --problem problems/arm.yaml --out " + out.string() + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const CommandRun r =
      run_rdopt("solve --method blackbox --problem problems/arm.yaml --trials 10 --out " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a folder"), std::string::npos) << r.err;
  const CommandRun r2 = run_rdopt("solve --problem problems/arm.yaml --structures 2 --out /proc/rdopt-cannot-exist");
  EXPECT_EQ(r2.code, 2);
  EXPECT_EQ(lines(r2.err), 1) << r2.err;
  const fs::path never = scratch("never-enum");
  const CommandRun r3 = run_rdopt("enumerate --problem problems/arm.yaml --workers 300 --out " + never.string());
  EXPECT_EQ(r3.code, 2);
  EXPECT_NE(r3.err.find("--workers must be from 1 to 256"), std::string::npos) << r3.err;
  EXPECT_FALSE(fs::exists(never));
}

// An infinite or huge --time is no time limit: with --structures it is the
// structure budget's run (the deadline used to overflow and cripple it).
TEST(Cli, AnInfiniteTimeIsNoTimeLimit) {
  const fs::path a = scratch("time-inf"), b = scratch("time-none"), c = scratch("time-huge");
  for (const fs::path& d : {a, b, c}) fs::remove_all(d);
  ASSERT_EQ(run_rdopt("solve --problem problems/arm.yaml --structures 30 --seed 2 --time inf --out " + a.string()).code,
            0);
  ASSERT_EQ(run_rdopt("solve --problem problems/arm.yaml --structures 30 --seed 2 --out " + b.string()).code, 0);
  ASSERT_EQ(
      run_rdopt("solve --problem problems/arm.yaml --structures 30 --seed 2 --time 1e12 --out " + c.string()).code, 0);
  EXPECT_EQ(designs_of(a / "front.json"), designs_of(b / "front.json"));
  EXPECT_EQ(designs_of(c / "front.json"), designs_of(b / "front.json"));
}

// A work budget's front does not depend on the machine's speed: with the
// clock made to run 50x fast (libfaketime, as a slow or loaded machine looks
// to the solver) the hybrid's --structures and the black box's --trials runs
// give the fronts of the real clock, byte for byte.
TEST(Cli, AWorkBudgetsFrontIsTheSameUnderAClockFiftyTimesFast) {
#ifdef RDOPT_SANITIZED
  // ASan's runtime must be the first library loaded, and LD_PRELOAD comes
  // before it; the library's own clock test covers the sanitizer build.
  GTEST_SKIP() << "not with sanitizers (LD_PRELOAD of libfaketime)";
#endif
  std::string lib;
  for (const char* p :
       {"/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1", "/usr/lib/faketime/libfaketimeMT.so.1"}) {
    if (fs::exists(p)) lib = p;
  }
  if (lib.empty()) GTEST_SKIP() << "libfaketime is not installed (scripts/bootstrap.sh installs faketime)";
  const std::string fast = "FAKETIME='+0 x50' LD_PRELOAD=" + lib + " " + RDOPT_BINARY + " ";
  for (const std::string budget : {"--structures 40", "--method blackbox --trials 4000"}) {
    const std::string args = "solve --problem problems/arm.yaml --seed 7 --workers 2 " + budget + " --out ";
    const fs::path real = scratch("clock-real"), faked = scratch("clock-fast");
    fs::remove_all(real);
    fs::remove_all(faked);
    ASSERT_EQ(run_rdopt(args + real.string()).code, 0);
    const CommandRun f = run_rdopt(fast + args + faked.string(), RDOPT_SOURCE_DIR, false);
    ASSERT_EQ(f.code, 0) << f.err;
    EXPECT_EQ(designs_of(faked / "front.json"), designs_of(real / "front.json")) << budget;
  }
}

// A run whose final write fails (here report.html cannot be replaced; a full
// disk alike) is not marked complete: the error says how to resume it, show
// says it is interrupted, and the resumed run writes the front it had.
TEST(Cli, AFailedFinalWriteLeavesTheRunResumable) {
  const fs::path d = scratch("final-write"), direct = scratch("final-write-direct");
  fs::remove_all(d);
  fs::remove_all(direct);
  const std::string args = "solve --method blackbox --problem problems/arm.yaml --seed 6 --workers 2 ";
  ASSERT_EQ(run_rdopt(args + "--trials 300 --out " + d.string()).code, 0);
  ASSERT_EQ(run_rdopt(args + "--trials 600 --out " + direct.string()).code, 0);
  fs::remove(d / "report.html");
  fs::create_directories(d / "report.html" / "in-the-way");
  const CommandRun failed = run_rdopt("solve --resume " + d.string() + " --trials 600");
  EXPECT_EQ(failed.code, 2);
  EXPECT_EQ(failed.err.find("rdopt: error:"), failed.err.rfind("rdopt: error:")) << failed.err;  // one error line
  EXPECT_NE(failed.err.find("cannot write " + (d / "report.html").string()), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("kept resumable (rdopt solve --resume " + d.string() + " writes"), std::string::npos)
      << failed.err;
  const CommandRun shown = run_rdopt("show " + d.string());
  EXPECT_NE(shown.out.find("continue it with: rdopt solve --resume " + d.string()), std::string::npos) << shown.out;
  fs::remove_all(d / "report.html");
  const CommandRun again = run_rdopt("solve --resume " + d.string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(designs_of(d / "front.json"), designs_of(direct / "front.json"));
  EXPECT_TRUE(fs::is_regular_file(d / "report.html"));
  EXPECT_NE(run_rdopt("show " + d.string()).out.find("the run is complete"), std::string::npos);
}

// Waits until a spawned run holds its folder's lock (run.lock names it).
bool wait_for_lock(const fs::path& dir, pid_t pid) {
  for (int i = 0; i < 6000; ++i) {
    std::error_code ec;
    if (fs::exists(dir / "run.lock", ec) && slurp(dir / "run.lock") == std::to_string(pid) + "\n") return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// A live run is locked: a second solve on its folder is refused naming the
// first, show says it runs; Ctrl-C (SIGINT) stops it with its files written,
// exit code 130, and it stays resumable. SIGTERM alike with 143.
TEST(Cli, ALiveRunIsLockedAndASignalStopsItWith128PlusTheSignal) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path d = scratch("live-" + std::to_string(sig));
    fs::remove_all(d);
    const pid_t pid = spawn_rdopt(
        "solve --problem problems/arm.yaml --time 60 --seed 3 --workers 2 --out " + d.string(), scratch("live.log"));
    ASSERT_TRUE(wait_for_lock(d, pid));
    const CommandRun second = run_rdopt("solve --resume " + d.string());
    EXPECT_EQ(second.code, 2);
    EXPECT_EQ(lines(second.err), 1) << second.err;
    EXPECT_NE(second.err.find("in use by a running rdopt (process " + std::to_string(pid) + ")"), std::string::npos)
        << second.err;
    const CommandRun fresh = run_rdopt("solve --problem problems/arm.yaml --time 5 --out " + d.string());
    EXPECT_EQ(fresh.code, 2) << fresh.err;
    const CommandRun shown = run_rdopt("show " + d.string());
    EXPECT_NE((shown.out + shown.err).find("process " + std::to_string(pid)), std::string::npos)
        << shown.out << shown.err;
    std::this_thread::sleep_for(std::chrono::seconds(2));
    ::kill(pid, sig);
    const std::optional<int> ended = wait_for_exit(pid, 120);
    ASSERT_TRUE(ended) << "still running 120 s after the signal";
    const int status = *ended;
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    EXPECT_TRUE(fs::exists(d / "front.json"));
    EXPECT_NE(
        run_rdopt("show " + d.string()).out.find("interrupted; continue it with: rdopt solve --resume " + d.string()),
        std::string::npos);
    EXPECT_EQ(run_rdopt("verify " + (d / "front.json").string()).code, 0);
  }
}

// A resumed run refuses a problem file edited since it started (the targets
// may have moved); restored, it goes on.
TEST(Cli, AResumedRunRefusesAnEditedProblem) {
  const fs::path problem = scratch("edited.yaml"), d = scratch("edited-run");
  fs::remove_all(d);
  fs::copy_file(fs::path(RDOPT_SOURCE_DIR) / "problems/arm.yaml", problem, fs::copy_options::overwrite_existing);
  const std::string original = slurp(problem);
  ASSERT_EQ(run_rdopt("solve --problem " + problem.string() + " --structures 4 --out " + d.string()).code, 0);
  std::ofstream(problem, std::ios::app) << "# edited\n";
  const CommandRun refused = run_rdopt("solve --resume " + d.string() + " --structures 8");
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("has changed since the run started"), std::string::npos) << refused.err;
  std::ofstream(problem) << original;
  EXPECT_EQ(run_rdopt("solve --resume " + d.string() + " --structures 8").code, 0);
}

// A worker stopped (SIGSTOP) in a timed run does not hold it past its time:
// the jobs still running at the end are killed and the run ends normally.
TEST(Cli, AStoppedWorkerDoesNotHoldATimedRunPastItsTime) {
  const fs::path d = scratch("stopped-worker");
  fs::remove_all(d);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = spawn_rdopt("solve --problem problems/arm.yaml --time 5 --seed 1 --workers 2 --out " + d.string(),
                                scratch("stopped-worker.log"));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  pid_t worker = 0;
  ASSERT_TRUE(in >> worker);
  ::kill(worker, SIGSTOP);
  const std::optional<int> ended = wait_for_exit(pid, 120);
  ASSERT_TRUE(ended) << "a 5-s run still going after 120 s";
  const int status = *ended;
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_LT(took, 9.0) << "a 5-s run";
  EXPECT_NE(run_rdopt("show " + d.string()).out.find("the run is complete"), std::string::npos);
}

// A timed black-box run on a large target set (a generation takes seconds)
// starts no trial past its time: it ends near its budget, not a generation later.
TEST(Cli, ATimedBlackboxRunStopsInsideAGeneration) {
  const fs::path problem = scratch("grid300.yaml"), d = scratch("grid300-run");
  fs::remove_all(d);
  {
    std::ofstream f(problem);
    f << "name: grid1200\nchain_axis: -z\nmodules: 6\nreference_point: [1200, 8]\ntargets:\n";
    for (int i = 0; i < 1200; ++i) {
      f << "  - {position: [" << 0.3 + 0.03 * (i % 10) << ", " << -0.2 + 0.08 * (i / 10 % 6) << ", "
        << -0.005 * (i / 60) << "], rpy: [0, -pi/2, 0]}\n";
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const CommandRun r =
      run_rdopt("solve --method blackbox --problem " + problem.string() + " --time 3 --workers 2 --out " + d.string());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 0) << r.err;
  // By the run's own clock (process start and the report excluded, which a
  // loaded machine stretches): a generation of 50 trials on 1,200 targets
  // takes seconds, so stopping only between generations would overshoot.
  const double wall = nlohmann::json::parse(slurp(d / "front.json")).at("wall_time_s").get<double>();
  EXPECT_LT(wall, 5.0) << "a 3-s run";  // 2.9-3.5 s measured on an idle machine, 4.2 s beside two other jobs
  EXPECT_LT(took, 20.0);
  EXPECT_EQ(run_rdopt("verify " + (d / "front.json").string() + " --problem " + problem.string()).code, 0);
}

// A short --time on a task whose slowest structure solves take seconds
// (leg-step, 200 targets): the solves end at the run's end (the sparse
// path's deadline) and every reply that came back counts, so the front is
// never empty; one that is says why.
TEST(Cli, AShortTimedHybridRunKeepsTheStructuresItSolved) {
  const fs::path d = scratch("short-leg-step");
  fs::remove_all(d);
  const CommandRun r = run_rdopt("solve --problem problems/leg-step.yaml --time 2 --workers 2 --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json front = nlohmann::json::parse(slurp(d / "front.json"));
  EXPECT_GT(front.at("designs").size(), 0u) << r.out;
  EXPECT_GT(front.at("evaluations").get<long long>(), 0) << r.out;
  EXPECT_EQ(run_rdopt("verify " + d.string()).code, 0);
}

TEST(Cli, AKilledBlackboxRunResumesToTheUninterruptedFront) {
  kill_and_resume("bb", "solve --method blackbox --problem problems/arm.yaml --trials 6000 --seed 4 --workers 2",
                  200000);
}

TEST(Cli, AKilledHybridRunResumesToTheUninterruptedFront) {
  kill_and_resume("hy", "solve --problem problems/arm.yaml --structures 40 --seed 4 --workers 2", 150000);
}

// The hybrid on the sparse path (Ceres's least squares in the worker
// processes), its --nlp kept in run.sqlite for the resume.
TEST(Cli, AKilledSparsePathHybridRunResumesToTheUninterruptedFront) {
  kill_and_resume("hy-sparse", "solve --problem problems/arm.yaml --structures 40 --seed 4 --workers 2 --nlp sparse",
                  150000);
}

TEST(Cli, ACompleteBlackboxRunExtendsToTheLargerBudgetsFront) {
  extend_run("bb-extend", "solve --method blackbox --problem problems/arm.yaml --seed 3 --workers 2", "--trials 1500",
             "--trials 3000");
  const CommandRun kind = run_rdopt("solve --resume " + scratch("bb-extend-grown").string() + " --structures 40");
  EXPECT_EQ(kind.code, 2);
  EXPECT_NE(kind.err.find("--structures is the hybrid budget"), std::string::npos) << kind.err;
}

TEST(Cli, ACompleteHybridRunExtendsToTheLargerBudgetsFront) {
  extend_run("hy-extend", "solve --problem problems/arm.yaml --seed 2 --workers 2", "--structures 8",
             "--structures 16");
}

TEST(Cli, EnumerateSolvesEveryStructureAndItsFrontVerifies) {
  const fs::path problem = small_problem("two", 2), out = scratch("enum-two");
  fs::remove_all(out);
  const CommandRun r =
      run_rdopt("enumerate --problem " + problem.string() + " --workers 2 --fast --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("canonical"), std::string::npos) << r.out;
  for (const char* f : {"front.json", "structures.csv", "history.csv", "report.html", "run.sqlite"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_EQ(run_rdopt("verify " + (out / "front.json").string() + " --problem " + problem.string()).code, 0);
  // The "wrote" line names every output the folder holds (not the lock or SQLite's side files).
  std::string listed;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    if (n == "run.lock" || n.find("run.sqlite-") == 0) continue;
    names.push_back(n + (e.is_directory() ? "/" : ""));
  }
  const std::size_t at = r.out.find("wrote        " + out.string() + "/{");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::size_t open = r.out.find("/{", at) + 2, close = r.out.find('}', open);
  std::istringstream row(r.out.substr(open, close - open));
  std::vector<std::string> wrote;
  for (std::string n; std::getline(row, n, ',');) wrote.push_back(n);
  std::sort(names.begin(), names.end());
  std::sort(wrote.begin(), wrote.end());
  EXPECT_EQ(wrote, names) << r.out;
  const CommandRun again =
      run_rdopt("enumerate --problem " + problem.string() + " --fast --out " + out.string() + " --resume");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("is complete"), std::string::npos) << again.err;
}

// The hybrid takes long chains (its first generation and pre-screen list only the structures of few DOF); enumerate,
// which lists all 6^N genomes, says why it does not, before it makes a folder.
TEST(Cli, TheHybridSolvesATwelveModuleChainAndEnumerateSaysWhyNot) {
  const fs::path problem = small_problem("twelve", 12), out = scratch("hybrid-twelve"), never = scratch("enum-twelve");
  fs::remove_all(out);
  fs::remove_all(never);
  const CommandRun r = run_rdopt("solve --problem " + problem.string() + " --time 2 --seed 1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(run_rdopt("verify " + out.string()).code, 0);
  const CommandRun e = run_rdopt("enumerate --problem " + problem.string() + " --out " + never.string());
  EXPECT_EQ(e.code, 2);
  EXPECT_EQ(lines(e.err), 1) << e.err;
  EXPECT_NE(e.err.find("12 modules; enumerate lists all 6^N genomes, for problems of at most 10 modules"),
            std::string::npos)
      << e.err;
  EXPECT_FALSE(fs::exists(never));
}

// A problem naming its reference front: solve, the report and show quote the
// run's hypervolume as the % of the reference's that the two front files give.
TEST(Cli, RunsQuoteTheirHypervolumeAsAPercentOfTheReferenceFront) {
  const fs::path problem = small_problem("two-ref", 2), ref = scratch("enum-two-ref"), run = scratch("bb-two-ref");
  fs::remove_all(ref);
  fs::remove_all(run);
  ASSERT_EQ(run_rdopt("enumerate --problem " + problem.string() + " --workers 2 --fast --out " + ref.string()).code, 0);
  std::ofstream(problem, std::ios::app) << "reference_front: " << ref.filename().string() << "/front.json\n";
  const CommandRun r = run_rdopt("solve --method blackbox --problem " + problem.string() +
                                 " --trials 100 --seed 1 --out " + run.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const double hv_ref = nlohmann::json::parse(slurp(ref / "front.json")).at("hypervolume").get<double>();
  const double hv_run = nlohmann::json::parse(slurp(run / "front.json")).at("hypervolume").get<double>();
  char pct[64];
  std::snprintf(pct, sizeof pct, "%.2f %% of the reference front's", 100.0 * hv_run / hv_ref);
  EXPECT_NE(r.out.find(pct), std::string::npos) << pct << "\n" << r.out;
  EXPECT_NE(slurp(run / "report.html").find(pct), std::string::npos) << pct;
  EXPECT_NE(run_rdopt("show " + run.string()).out.find(pct), std::string::npos) << pct;
}

// A large task's reference is a CSV of its front's points (bench/merge_fronts.py):
// its hypervolume comes from the points and the problem's reference point.
TEST(Cli, ACsvReferenceFrontIsQuotedByTheHypervolumeOfItsPoints) {
  const fs::path problem = small_problem("two-csv-ref", 2), run = scratch("bb-two-csv-ref");
  fs::remove_all(run);
  // Against the default reference point (E_task 6, E_design 8): (4, 1) adds
  // (6 - 4) (8 - 1) = 14, (1, 3) adds (4 - 1) (8 - 3) = 15, (5, 3.5) is dominated.
  std::ofstream(scratch("two-csv-ref.csv")) << "modules,dof,L1,L2,e_task,e_design,e_length\n"
                                            << "R F,1,0.1,0.1,4.0,1.0,0.2\n"
                                            << "R R,2,0.5,0.5,1.0,3.0,1.0\n"
                                            << "R R,2,0.7,0.8,5.0,3.5,1.5\n";
  std::ofstream(problem, std::ios::app) << "reference_front: two-csv-ref.csv\n";
  const CommandRun r = run_rdopt("solve --method blackbox --problem " + problem.string() +
                                 " --trials 100 --seed 1 --out " + run.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const double hv_run = nlohmann::json::parse(slurp(run / "front.json")).at("hypervolume").get<double>();
  char pct[64];
  std::snprintf(pct, sizeof pct, "%.2f %% of the reference front's 29.0000", 100.0 * hv_run / 29.0);
  EXPECT_NE(r.out.find(pct), std::string::npos) << pct << "\n" << r.out;
  EXPECT_NE(run_rdopt("show " + run.string()).out.find(pct), std::string::npos) << pct;
}

}  // namespace
