// The rdopt binary end to end: output, files, and one-line errors with exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "problems/problem.hpp"
#include "fixtures/problems.hpp"
#include "solver/front/result.hpp"

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int code;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs rdopt with `args` (shell syntax) from the source directory, or from `cwd`.
CommandRun rdopt(const std::string& args, const std::string& cwd = RDOPT_SOURCE_DIR) {
  const fs::path dir = fs::temp_directory_path() / ("rdopt_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = "cd " + cwd + " && " + RDOPT_BINARY + " " + args +
                          " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rdopt_cli_files_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

const std::string kArmA =
    "--problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045";

TEST(Cli, EvalPrintsATableAndWritesVerifiableJson) {
  const fs::path json = scratch("arm-a.json");
  fs::remove(json);
  const CommandRun r = rdopt("eval " + kArmA + " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("E_task"), std::string::npos);
  EXPECT_NE(r.out.find("E_design  5.645000"), std::string::npos) << r.out;
  const rdopt::solver::RunResult run = rdopt::solver::run_result_from_json(slurp(json));
  ASSERT_EQ(run.designs.size(), 1u);
  const auto& d = run.designs[0];
  EXPECT_EQ(run.problem, "arm");
  EXPECT_EQ(d.targets.size(), 7u);
  // Recompute every error by FK from the reported joint vectors.
  const auto problem = rdopt::testing::shipped_problem("arm");
  std::vector<Eigen::VectorXd> q;
  for (const auto& t : d.targets) q.push_back(t.q);
  const auto again = rdopt::solver::recompute(problem, d.design, q);
  EXPECT_NEAR(again.e_task, d.e_task, 1e-12);
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(again.targets[i].error, d.targets[i].error, 1e-12);
  EXPECT_NEAR(d.e_design, 5.645, 1e-12);
  // The table shows the same E_task.
  char expected[64];
  std::snprintf(expected, sizeof expected, "E_task    %.6f", d.e_task);
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
}

TEST(Cli, UrdfWritesAFileThatCheckUrdfAccepts) {
  const fs::path urdf = scratch("robot.urdf");
  fs::remove(urdf);
  const CommandRun r = rdopt("urdf " + kArmA + " -o " + urdf.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(urdf));
  const int status = std::system(("check_urdf " + urdf.string() + " >/dev/null 2>&1").c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "check_urdf rejected " << urdf;
}

TEST(Cli, HelpShowsARealExampleForEveryCommand) {
  for (const char* args : {"--help", "eval --help", "urdf --help"}) {
    const CommandRun r = rdopt(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_NE(r.out.find("rdopt "), std::string::npos) << args;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << args;
  }
}

TEST(Cli, BadInputGetsOneLineAndExitCode2) {
  const fs::path bad = scratch("bad.yaml");
  std::ofstream(bad) << "chain_axis: +z\nmodules: 6\ncolour: red\ntargets: []\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "subcommand"},
      {"frobnicate", "frobnicate"},
      {"eval --modules \"P F\" --lengths 0.1,0.1", "--problem"},
      {"eval --problem " + bad.string() + " --modules \"P F O F O F\" --lengths 0.1,0.1,0.1,0.1,0.1,0.1",
       bad.string() + ":3: unknown key 'colour'"},
      {"eval --problem problems/nope.yaml --modules P --lengths 0.1", "problems/nope.yaml:1: cannot open"},
      {"eval --problem problems/arm.yaml --modules \"P F X F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045",
       "unknown module type 'X'"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O\" --lengths 0.1,0.05,0.2,0.1,0.15",
       "problem asks for 6"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15",
       "6 modules but 5 lengths"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.7,0.1,0.15,0.045",
       "length 3 (O) = 0.7 is outside [0.1, 0.5]"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,abc,0.2,0.1,0.15,0.045",
       "--lengths: 'abc' is not a number"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,nan,0.2,0.1,0.15,0.045",
       "not finite"},
      {"eval " + kArmA + " --json /nonexistent/dir/x.json", "cannot write /nonexistent/dir/x.json"},
      {"eval " + kArmA + " --starts 0", "--starts must be at least 1"},
      {"urdf --modules \"P F\" --lengths 0.1,0.1 --axis y -o x.urdf", "--axis"},
      {"urdf --modules \"P F\" --lengths 0.1,0.1 -o /nonexistent/dir/x.urdf", "cannot write"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --sweep-points 0", "not in range 1 to 1000"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --nlp-tolerance -1",
       "--nlp-tolerance: must be a finite number > 0, got '-1'"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --length-sum nan",
       "--length-sum: must be a finite number > 0, got 'nan'"},
  };
  for (const auto& [args, expected] : cases) {
    const CommandRun r = rdopt(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("rdopt: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists("/nonexistent/dir/x.json"));
}

// The write fails at the final rename (the target is a directory): the
// temporary file must be gone and nothing else written beside it.
TEST(Cli, AFailedWriteLeavesNoPartialFile) {
  const fs::path dir = scratch("failing");
  fs::remove_all(dir);
  fs::create_directories(dir / "front.json" / "occupied");
  const CommandRun r = rdopt("eval " + kArmA + " --json " + (dir / "front.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "front.json");
  }
  EXPECT_EQ(entries, 1);
}

TEST(Cli, SolveBlackboxWritesAVerifiableRunAndRefusesToOverwriteIt) {
  const fs::path out = scratch("bb-run");
  fs::remove_all(out);
  const CommandRun r = rdopt("solve --method blackbox --problem problems/arm.yaml --trials 200 --seed 2 --workers 2 --out " +
                             out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("trials       200"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("representatives"), std::string::npos) << r.out;
  for (const char* f : {"front.json", "trials.csv", "history.csv"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(lines(slurp(out / "trials.csv")), 201);  // header + one row per trial
  EXPECT_EQ(lines(slurp(out / "history.csv")), 5);  // header + 4 generations
  const CommandRun v = rdopt("verify " + (out / "front.json").string() + " --problem problems/arm.yaml");
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("verified"), std::string::npos);
  // A second run into the same folder is refused and touches nothing.
  const std::string before = slurp(out / "front.json");
  const CommandRun again = rdopt("solve --method blackbox --problem problems/arm.yaml --trials 50 --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("already holds a run"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(out / "front.json"), before);
}

TEST(Cli, VerifyRejectsATamperedFront) {
  const fs::path json = scratch("tamper.json");
  ASSERT_EQ(rdopt("eval " + kArmA + " --json " + json.string()).code, 0);
  nlohmann::json j = nlohmann::json::parse(slurp(json));
  // Target 5 is reached exactly, so a small change of q moves its error at first order.
  j["designs"][0]["targets"][4]["q"][0] = j["designs"][0]["targets"][4]["q"][0].get<double>() + 1e-6;
  std::ofstream(json) << j.dump();
  const CommandRun v = rdopt("verify " + json.string() + " --problem problems/arm.yaml");
  EXPECT_EQ(v.code, 1);
  EXPECT_NE(v.out.find("target 5: error"), std::string::npos) << v.out;
  j["designs"][0]["lengths"][2] = 0.9;
  std::ofstream(json) << j.dump();
  EXPECT_EQ(rdopt("verify " + json.string() + " --problem problems/arm.yaml").code, 1);
  std::ofstream(json) << "{\"problem\": 3}";
  const CommandRun bad = rdopt("verify " + json.string() + " --problem problems/arm.yaml");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  const CommandRun missing = rdopt("verify /nonexistent/front.json --problem problems/arm.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.err, "rdopt: error: /nonexistent/front.json: no such file or folder\n");
}

TEST(Cli, SolveRejectsBadBudgetsMethodsAndFolders) {
  const fs::path file = scratch("a-file");
  std::ofstream(file) << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--method annealing --trials 10", "unknown method 'annealing'"},
      {"--trials 0", "--trials must be positive"},
      {"--trials -3", "--trials must be positive"},
      {"--time 0", "--time must be positive"},
      {"--time -2", "--time must be positive"},
      {"--time 1 --workers 100000", "--workers must be from 1 to 256"},
      {"--time 1 --workers -1", "--workers must be from 1 to 256"},
      {"--time 1 --seed -1", "--seed: must be a whole number from 0, got '-1'"},
      {"--time 1 --seed 18446744073709551616", "--seed: must be at most 18446744073709551615"},  // 2^64
  };
  for (const auto& [args, expected] : cases) {
    const fs::path out = scratch("never");
    const CommandRun r = rdopt("solve --problem problems/arm.yaml --out " + out.string() + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const CommandRun r = rdopt("solve --method blackbox --problem problems/arm.yaml --trials 10 --out " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a folder"), std::string::npos) << r.err;
  const CommandRun r2 = rdopt("solve --problem problems/arm.yaml --structures 2 --out /proc/rdopt-cannot-exist");
  EXPECT_EQ(r2.code, 2);
  EXPECT_EQ(lines(r2.err), 1) << r2.err;
  const fs::path never = scratch("never-enum");
  const CommandRun r3 = rdopt("enumerate --problem problems/arm.yaml --workers 300 --out " + never.string());
  EXPECT_EQ(r3.code, 2);
  EXPECT_NE(r3.err.find("--workers must be from 1 to 256"), std::string::npos) << r3.err;
  EXPECT_FALSE(fs::exists(never));
}

// export writes the URDF the run folder holds for a design (by index), or a
// representative's (by label); bad indices and labels get one line.
TEST(Cli, ExportWritesTheRunsUrdfOfADesign) {
  const fs::path run = scratch("export-run"), urdf = scratch("export.urdf");
  fs::remove_all(run);
  ASSERT_EQ(rdopt("solve --method blackbox --problem problems/arm.yaml --trials 1000 --seed 1 --out " + run.string()).code, 0);
  // urdf/dNNNN.urdf: the designs inside the reference box, by index in front.json.
  std::vector<fs::path> kept;
  for (const auto& f : fs::directory_iterator(run / "urdf")) kept.push_back(f.path());
  ASSERT_FALSE(kept.empty());
  std::sort(kept.begin(), kept.end());
  const fs::path last = kept.back();
  const int index = std::stoi(last.stem().string().substr(1));
  const CommandRun one = rdopt("export " + run.string() + " --index " + std::to_string(index) + " -o " + urdf.string());
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(slurp(urdf), slurp(last)) << last;
  const CommandRun a = rdopt("export " + run.string() + " --label A -o " + urdf.string());
  EXPECT_EQ(a.code, 0) << a.err;
  const std::size_t n = nlohmann::json::parse(slurp(run / "front.json")).at("designs").size();
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--index " + std::to_string(n), "the front has " + std::to_string(n) + " designs"},
      {"--index -1", "--index: Value -1 not in range 0"},
      {"--label ZZ", "--label ZZ: the run's representatives are A"},
      {"", "give --label or --index"},
      {"--label A --problem problems/leg.yaml", "problems/leg.yaml is problem 'leg', the run is for 'arm'"},
  };
  for (const auto& [args, expected] : bad) {
    const CommandRun r = rdopt("export " + run.string() + " " + args + " -o " + urdf.string());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  // The run names its problem as given, relative to where it was started: a copy of the run under tree/runs/ with
  // the problem at tree/problems/ is found from any directory, by the folders above the run (and with it the
  // problem's reference front, for show's percentage).
  const fs::path tree = scratch("export-tree");
  fs::remove_all(tree);
  fs::create_directories(tree / "problems");
  fs::create_directories(tree / "runs" / "arm");
  fs::copy_file(fs::path(RDOPT_SOURCE_DIR) / "problems" / "arm.yaml", tree / "problems" / "arm.yaml");
  fs::copy_file(run / "front.json", tree / "runs" / "arm" / "front.json");
  fs::create_directory_symlink(fs::path(RDOPT_SOURCE_DIR) / "bench", tree / "bench");  // the reference front
  ASSERT_EQ(rdopt::solver::run_result_from_json(slurp(run / "front.json")).problem_file, "problems/arm.yaml");
  const CommandRun moved = rdopt("export " + (tree / "runs" / "arm").string() + " --index " + std::to_string(index) +
                                     " -o " + urdf.string(),
                                 "/");
  ASSERT_EQ(moved.code, 0) << moved.err;
  EXPECT_EQ(slurp(urdf), slurp(last));
  const CommandRun shown = rdopt("show " + (tree / "runs" / "arm").string(), "/");
  ASSERT_EQ(shown.code, 0) << shown.err;
  EXPECT_NE(shown.out.find("% of the reference front's"), std::string::npos) << shown.out;
  // verify takes the run folder and the problem the run names.
  const CommandRun verified = rdopt("verify " + (tree / "runs" / "arm").string(), "/");
  EXPECT_EQ(verified.code, 0) << verified.out << verified.err;
  // A front file names its run as well as its folder does.
  const CommandRun by_file = rdopt("show " + (tree / "runs" / "arm" / "front.json").string(), "/");
  ASSERT_EQ(by_file.code, 0) << by_file.err;
  EXPECT_EQ(by_file.out.substr(by_file.out.find('\n')), shown.out.substr(shown.out.find('\n')));
}

// A picture of a design on many targets has at most 16 panels, at evenly
// spaced targets (the first and the last among them), and says so; on ARM's
// 7 targets, one panel each.
TEST(Cli, DrawShowsAtMostSixteenPanels) {
  const fs::path many = scratch("forty.yaml");
  {
    std::ofstream f(many);
    f << "name: forty\nroot:\n  position: [0, 0, 0]\n  rpy: [0, 0, 0]\nchain_axis: -z\nmodules: 6\n"
         "reference_point: [40, 8]\ntargets:\n";
    for (int t = 0; t < 40; ++t) f << "  - {position: [0.3, " << 0.01 * t - 0.2 << ", -0.1], rpy: [0, -pi/2, 0]}\n";
  }
  auto panels = [](const std::string& svg) {
    std::vector<int> numbers;  // the panel numbers, as drawn
    std::size_t at = 0;
    const std::string mark = "fill=\"#111\" text-anchor=\"middle\" >";
    while ((at = svg.find(mark, at)) != std::string::npos) {
      at += mark.size();
      numbers.push_back(std::stoi(svg.substr(at, svg.find('<', at) - at)));
    }
    return numbers;
  };
  const fs::path svg = scratch("forty.svg");
  const std::string design = " --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o ";
  ASSERT_EQ(rdopt("draw --problem " + many.string() + design + svg.string()).code, 0);
  const std::string s40 = slurp(svg);
  const std::vector<int> expect = {1, 4, 6, 9, 11, 14, 17, 19, 22, 24, 27, 30, 32, 35, 37, 40};  // round(1 + 39 k / 15)
  EXPECT_EQ(panels(s40), expect);
  EXPECT_NE(s40.find("16 of 40 targets shown"), std::string::npos);
  ASSERT_EQ(rdopt("draw --problem problems/arm.yaml" + design + svg.string()).code, 0);
  const std::string s7 = slurp(svg);
  EXPECT_EQ(panels(s7), (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(s7.find("targets shown"), std::string::npos);
}

// The report of a real run renders in headless Chromium without script
// errors: the sort script ran (data-ready) and the designs table is there.
TEST(Cli, ReportRendersInHeadlessChromium) {
  const fs::path out = scratch("report-run");
  fs::remove_all(out);
  const CommandRun r = rdopt("solve --problem problems/arm.yaml --structures 12 --workers 2 --seed 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"report.html", "front.svg", "designs/A.svg", "structures.csv"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const std::string html = slurp(out / "report.html");
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org"));  // no network resources, only the SVG namespace
  EXPECT_NE(html.find("<table id=\"designs\">"), std::string::npos);
  // Every URDF the table links to exists.
  std::size_t at = 0, links = 0;
  while ((at = html.find("href=\"urdf/", at)) != std::string::npos) {
    const std::size_t end = html.find('"', at + 6);
    EXPECT_TRUE(fs::exists(out / html.substr(at + 6, end - at - 6))) << html.substr(at + 6, end - at - 6);
    at = end;
    ++links;
  }
  EXPECT_GT(links, 0u);
  const char* chromium = nullptr;
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (fs::exists(c)) chromium = c;
  }
  if (chromium == nullptr) GTEST_SKIP() << "Chromium is not installed (apt-get install chromium): report not rendered";
  const fs::path profile = scratch("chromium-profile");
  const std::string cmd = std::string(chromium) +
                          " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking "
                          "--disable-component-update --disable-sync --user-data-dir=" + profile.string() +
                          " --enable-logging=stderr --v=0 --dump-dom file://" + fs::absolute(out / "report.html").string() +
                          " >" + (out / "dom.html").string() + " 2>" + (out / "chromium.log").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(out / "chromium.log");
  const std::string dom = slurp(out / "dom.html");
  EXPECT_NE(dom.find("data-ready=\"1\""), std::string::npos) << "the page's script did not run";
  EXPECT_NE(dom.find("<table id=\"designs\">"), std::string::npos);
  EXPECT_NE(dom.find("<tbody>\n<tr"), std::string::npos) << "the designs table has no rows";
  const std::string log = slurp(out / "chromium.log");
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
}

}  // namespace

namespace {

// Starts rdopt in the background, returns its pid.
pid_t spawn_rdopt(const std::string& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = std::string("cd ") + RDOPT_SOURCE_DIR + " && exec " + RDOPT_BINARY + " " + args + " >" +
                            log.string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

std::string designs_of(const fs::path& front) {
  nlohmann::json j = nlohmann::json::parse(slurp(front));
  return j["designs"].dump() + j["hypervolume"].dump();
}

// kill -9 mid-run, resume, and get exactly the front of an uninterrupted run.
void kill_and_resume(const std::string& name, const std::string& args, std::uintmax_t wal_bytes) {
  const fs::path whole = scratch(name + "-whole"), cut = scratch(name + "-cut");
  fs::remove_all(whole);
  fs::remove_all(cut);
  ASSERT_EQ(rdopt(args + " --out " + whole.string()).code, 0);
  const pid_t pid = spawn_rdopt(args + " --out " + cut.string(), scratch(name + "-cut.log"));
  // Wait until some batches are committed (the write-ahead log grows), then kill -9.
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path wal = cut / "run.sqlite-wal";
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 60) {
    std::error_code ec;
    if (fs::exists(wal, ec) && fs::file_size(wal, ec) >= wal_bytes) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed; kill it sooner";
  ASSERT_TRUE(fs::exists(cut / "run.sqlite"));
  // show says how to continue it, whether or not a snapshot was written (every 10 s).
  const CommandRun shown = rdopt("show " + cut.string());
  EXPECT_NE((shown.out + shown.err).find("'rdopt solve --resume " + cut.string() + "' continues it"), std::string::npos)
      << shown.out << shown.err;
  // Other settings are not taken silently: the run keeps those it started with.
  const CommandRun changed = rdopt("solve --resume " + cut.string() + " --seed 5");
  EXPECT_EQ(changed.code, 2);
  EXPECT_NE(changed.err.find("give no --seed"), std::string::npos) << changed.err;
  const CommandRun again = rdopt("solve --resume " + cut.string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("taken from run.sqlite"), std::string::npos) << again.out;
  EXPECT_EQ(designs_of(cut / "front.json"), designs_of(whole / "front.json"));
  EXPECT_EQ(rdopt("verify " + (cut / "front.json").string() + " --problem problems/arm.yaml").code, 0);
  // A complete run is not resumed again.
  const CommandRun done = rdopt("solve --resume " + cut.string());
  EXPECT_EQ(done.code, 2);
  EXPECT_NE(done.err.find("is complete"), std::string::npos) << done.err;
  EXPECT_NE(rdopt("show " + cut.string()).out.find("run.sqlite: the run is complete"), std::string::npos);
}

TEST(Cli, AKilledBlackboxRunResumesToTheUninterruptedFront) {
  kill_and_resume("bb", "solve --method blackbox --problem problems/arm.yaml --trials 6000 --seed 4 --workers 2", 200000);
}

TEST(Cli, AKilledHybridRunResumesToTheUninterruptedFront) {
  kill_and_resume("hy", "solve --problem problems/arm.yaml --structures 40 --seed 4 --workers 2", 150000);
}

// A complete run given a larger budget of its kind goes on to the front of a run started with that budget
// (the replay takes every stored evaluation); a smaller budget, or one of another kind, is refused.
void extend_run(const std::string& name, const std::string& args, const std::string& small, const std::string& large) {
  const fs::path direct = scratch(name + "-direct"), grown = scratch(name + "-grown");
  fs::remove_all(direct);
  fs::remove_all(grown);
  ASSERT_EQ(rdopt(args + " " + large + " --out " + direct.string()).code, 0);
  ASSERT_EQ(rdopt(args + " " + small + " --out " + grown.string()).code, 0);
  const std::string before = designs_of(grown / "front.json");
  const CommandRun same = rdopt("solve --resume " + grown.string() + " " + small);
  EXPECT_EQ(same.code, 2);
  EXPECT_NE(same.err.find("must be above the run's"), std::string::npos) << same.err;
  const CommandRun timed = rdopt("solve --resume " + grown.string() + " --time 30");
  EXPECT_EQ(timed.code, 2);
  EXPECT_NE(timed.err.find("the run has no time budget to raise"), std::string::npos) << timed.err;
  EXPECT_EQ(designs_of(grown / "front.json"), before);  // refused: nothing touched
  const CommandRun more = rdopt("solve --resume " + grown.string() + " " + large);
  ASSERT_EQ(more.code, 0) << more.err;
  EXPECT_NE(more.out.find("taken from run.sqlite"), std::string::npos) << more.out;
  EXPECT_NE(designs_of(grown / "front.json"), before);
  EXPECT_EQ(designs_of(grown / "front.json"), designs_of(direct / "front.json"));
  EXPECT_EQ(rdopt("verify " + grown.string()).code, 0);
  EXPECT_EQ(rdopt("solve --resume " + grown.string()).code, 2);  // complete again
}

TEST(Cli, ACompleteBlackboxRunExtendsToTheLargerBudgetsFront) {
  extend_run("bb-extend", "solve --method blackbox --problem problems/arm.yaml --seed 3 --workers 2", "--trials 1500",
             "--trials 3000");
  const CommandRun kind = rdopt("solve --resume " + scratch("bb-extend-grown").string() + " --structures 40");
  EXPECT_EQ(kind.code, 2);
  EXPECT_NE(kind.err.find("--structures is the hybrid budget"), std::string::npos) << kind.err;
}

TEST(Cli, ACompleteHybridRunExtendsToTheLargerBudgetsFront) {
  extend_run("hy-extend", "solve --problem problems/arm.yaml --seed 2 --workers 2", "--structures 8", "--structures 16");
}


fs::path small_problem(const std::string& name, int modules) {
  const fs::path p = scratch(name + ".yaml");
  std::ofstream(p) << "name: " << name << "\nchain_axis: +z\nmodules: " << modules << "\ntargets:\n"
                   << "  - {position: [0.15, 0.0, 0.2], rpy: [0, 0.8, 0]}\n"
                   << "  - {position: [0.0, 0.1, 0.3], rpy: [0, 0, 0]}\n"
                   << "  - {position: [-0.2, 0.0, 0.1], rpy: [0, -1.2, 0]}\n";
  return p;
}

TEST(Cli, EnumerateSolvesEveryStructureAndItsFrontVerifies) {
  const fs::path problem = small_problem("two", 2), out = scratch("enum-two");
  fs::remove_all(out);
  const CommandRun r = rdopt("enumerate --problem " + problem.string() + " --workers 2 --fast --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("canonical"), std::string::npos) << r.out;
  for (const char* f : {"front.json", "structures.csv", "history.csv", "report.html", "run.sqlite"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_EQ(rdopt("verify " + (out / "front.json").string() + " --problem " + problem.string()).code, 0);
  const CommandRun again = rdopt("enumerate --problem " + problem.string() + " --fast --out " + out.string() + " --resume");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("is complete"), std::string::npos) << again.err;
}

// The hybrid takes long chains (its first generation and pre-screen list only the structures of few DOF); enumerate,
// which lists all 6^N genomes, says why it does not, before it makes a folder.
TEST(Cli, TheHybridSolvesATwelveModuleChainAndEnumerateSaysWhyNot) {
  const fs::path problem = small_problem("twelve", 12), out = scratch("hybrid-twelve"), never = scratch("enum-twelve");
  fs::remove_all(out);
  fs::remove_all(never);
  const CommandRun r = rdopt("solve --problem " + problem.string() + " --time 2 --seed 1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(rdopt("verify " + out.string()).code, 0);
  const CommandRun e = rdopt("enumerate --problem " + problem.string() + " --out " + never.string());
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
  ASSERT_EQ(rdopt("enumerate --problem " + problem.string() + " --workers 2 --fast --out " + ref.string()).code, 0);
  std::ofstream(problem, std::ios::app) << "reference_front: " << ref.filename().string() << "/front.json\n";
  const CommandRun r = rdopt("solve --method blackbox --problem " + problem.string() + " --trials 100 --seed 1 --out " +
                             run.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const double hv_ref = nlohmann::json::parse(slurp(ref / "front.json")).at("hypervolume").get<double>();
  const double hv_run = nlohmann::json::parse(slurp(run / "front.json")).at("hypervolume").get<double>();
  char pct[64];
  std::snprintf(pct, sizeof pct, "%.2f %% of the reference front's", 100.0 * hv_run / hv_ref);
  EXPECT_NE(r.out.find(pct), std::string::npos) << pct << "\n" << r.out;
  EXPECT_NE(slurp(run / "report.html").find(pct), std::string::npos) << pct;
  EXPECT_NE(rdopt("show " + run.string()).out.find(pct), std::string::npos) << pct;
}

TEST(Cli, AKilledEnumerationResumesToTheUninterruptedFront) {
  const fs::path problem = small_problem("three", 3), whole = scratch("enum-whole"), cut = scratch("enum-cut");
  fs::remove_all(whole);
  fs::remove_all(cut);
  const std::string args = "enumerate --problem " + problem.string() + " --workers 2 --fast --batch 4 --fill-rounds 0 --out ";
  ASSERT_EQ(rdopt(args + whole.string()).code, 0);
  const pid_t pid = spawn_rdopt(args + cut.string(), scratch("enum-cut.log"));
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path wal = cut / "run.sqlite-wal";
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 60) {
    std::error_code ec;
    if (fs::exists(wal, ec) && fs::file_size(wal, ec) >= 60000) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the enumeration finished before it was killed";
  const CommandRun shown = rdopt("show " + cut.string());
  EXPECT_NE((shown.out + shown.err).find(problem.string() + " --fast --out " + cut.string() + " --resume' continues it"),
            std::string::npos)
      << shown.out << shown.err;
  const CommandRun resumed = rdopt(args + cut.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("from the store"), std::string::npos) << resumed.out;
  EXPECT_EQ(designs_of(cut / "front.json"), designs_of(whole / "front.json"));
}

}  // namespace
