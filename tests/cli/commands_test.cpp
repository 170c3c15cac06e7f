// The rdopt binary end to end, command by command: output, files, and one-line
// errors with exit 2.
#include "fixtures/paper_space.hpp"
#include <fstream>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <sstream>
#include <thread>

#include "cli_fixture.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace {

using namespace rdopt::testing::cli;

TEST(Cli, EvalPrintsATableAndWritesVerifiableJson) {
  const fs::path json = scratch("arm-a.json");
  fs::remove(json);
  const CommandRun r = run_rdopt("eval " + kArmA + " --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("E_task"), std::string::npos);
  EXPECT_NE(r.out.find("E_design  5.645000"), std::string::npos) << r.out;
  const rdopt::solver::RunResult run = rdopt::solver::run_result_from_json(slurp(json), rdopt::testing::paper());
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

// --version and every result file name the commit the binary was built
// from (git's own answer for the source tree), so a kept result says which
// build made it; show prints it.
TEST(Cli, VersionAndResultFilesNameTheBuildsCommit) {
  const CommandRun git =
      run_rdopt(std::string("git -C ") + RDOPT_SOURCE_DIR + " rev-parse --short=7 HEAD", RDOPT_SOURCE_DIR, false);
  const std::string commit = git.code == 0 ? git.out.substr(0, git.out.find('\n')) : "unknown";
  const CommandRun v = run_rdopt("--version");
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(v.out.rfind("rdopt 0.", 0), 0u) << v.out;
  EXPECT_NE(v.out.find("(commit " + commit), std::string::npos) << v.out << " vs git's " << commit;
  const fs::path json = scratch("made-by.json");
  fs::remove(json);
  ASSERT_EQ(run_rdopt("eval " + kArmA + " --json " + json.string()).code, 0);
  const auto run = rdopt::solver::run_result_from_json(slurp(json), rdopt::testing::paper());
  EXPECT_EQ(run.made_by + "\n", v.out);
  const CommandRun shown = run_rdopt("show " + json.string());
  EXPECT_NE(shown.out.find("made by      " + run.made_by + "\n"), std::string::npos) << shown.out << shown.err;
  EXPECT_EQ(run.problem_file, "problems/arm.yaml");  // so show and export find the problem by themselves
}

TEST(Cli, UrdfWritesAFileThatCheckUrdfAccepts) {
  const fs::path urdf = scratch("robot.urdf");
  fs::remove(urdf);
  const CommandRun r = run_rdopt("urdf " + kArmA + " -o " + urdf.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(urdf));
  const int status = std::system(("check_urdf " + urdf.string() + " >/dev/null 2>&1").c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "check_urdf rejected " << urdf;
  // A .xml output (or --format mjcf) is MuJoCo's MJCF, which mujoco-compile takes (its output says so; it exits 0
  // either way).
  const fs::path mjcf = scratch("robot.xml"), compiled = scratch("robot-compiled.xml");
  fs::remove(compiled);
  const CommandRun m = run_rdopt("urdf " + kArmA + " -o " + mjcf.string());
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("(mjcf)"), std::string::npos) << m.out;
  EXPECT_NE(slurp(mjcf).find("<mujoco model=\"rdopt_robot\">"), std::string::npos);
  const CommandRun c =
      run_rdopt("mujoco-compile " + mjcf.string() + " " + compiled.string() + " </dev/null", RDOPT_SOURCE_DIR, false);
  EXPECT_NE(c.out.find("Done"), std::string::npos) << c.out;
  EXPECT_EQ(run_rdopt("urdf " + kArmA + " --format sdf -o " + mjcf.string()).code, 2);
}

TEST(Cli, HelpShowsARealExampleForEveryCommand) {
  for (const char* args : {"--help", "eval --help", "urdf --help"}) {
    const CommandRun r = run_rdopt(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_NE(r.out.find("rdopt "), std::string::npos) << args;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << args;
  }
}

TEST(Cli, BadInputGetsOneLineAndExitCode2) {
  const fs::path bad = scratch("bad.yaml");
  std::ofstream(bad) << "chain_axis: +z\nmodules: 6\ncolour: red\ntargets: []\n";
  const fs::path control = scratch("control.yaml"), key = scratch("key.yaml");
  std::ofstream(control)
      << "name: \"a\\x1b[31mred\"\nchain_axis: \"\\x07z\"\nmodules: 2\ntargets:\n  - {position: [0.1, 0, 0.2]}\n";
  std::ofstream(key) << "modules: 2\n[a, b]: 1\ntargets:\n  - {position: [0.1, 0, 0.2]}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "subcommand"},
      {"frobnicate", "frobnicate"},
      {"eval --modules \"P F\" --lengths 0.1,0.1", "--problem"},
      {"eval --problem " + bad.string() + " --modules \"P F O F O F\" --lengths 0.1,0.1,0.1,0.1,0.1,0.1",
       bad.string() + ":3: unknown key 'colour'"},
      {"eval --problem problems/nope.yaml --modules P --lengths 0.1",
       "problems/nope.yaml: cannot open the problem file: No such file or directory"},
      {"eval --problem problems/arm.yaml --modules \"Y R S F F X\" --lengths 0.1,0.1,0.1,0.1,0.1,0.1",
       "unknown module type 'X' (module 6 of \"Y R S F F X\""},
      {"solve --problem problems/arm.yaml --time abc --out " + scratch("never").string(),
       "--time: 'abc' is not a number; see 'rdopt solve --help'"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O\" --lengths 0.1,0.05,0.2,0.1,0.15",
       "problem asks for 6"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15",
       "6 modules but 5 lengths"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.7,0.1,0.15,0.045",
       "length 3 (O) = 0.7 is outside [0.1, 0.5]"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,abc,0.2,0.1,0.15,0.045",
       "--lengths: 'abc' is not a number"},
      {"eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,nan,0.2,0.1,0.15,0.045", "not finite"},
      {"eval " + kArmA + " --json /nonexistent/dir/x.json", "cannot write /nonexistent/dir/x.json"},
      {"eval " + kArmA + " --starts 0", "--starts: Value 0 not in range 1 to 10000"},
      {"eval " + kArmA + " --starts 1000000000", "--starts: Value 1000000000 not in range 1 to 10000"},
      {"eval --problem " + control.string() + " --modules \"P F\" --lengths 0.1,0.1",
       control.string() + ":1: name must not hold control characters"},
      {"eval --problem " + key.string() + " --modules \"P F\" --lengths 0.1,0.1",
       key.string() + ":2: a key in the problem is not a name"},
      {"verify bench/reference/arm.json.gz --tolerance -1", "--tolerance: must be a finite number > 0"},
      {"verify bench/reference/arm.json.gz --tolerance nan", "--tolerance: must be a finite number > 0"},
      {"urdf --modules \"P F\" --lengths 0.1,0.1 --axis y -o x.urdf", "--axis"},
      {"urdf --modules \"P F\" --lengths 0.1,0.1 -o /nonexistent/dir/x.urdf", "cannot write"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --sweep-points 0", "not in range 1 to 1000"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --nlp-tolerance -1",
       "--nlp-tolerance: must be a finite number > 0, got '-1'"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --length-sum nan",
       "--length-sum: must be a finite number > 0, got 'nan'"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --nlp dense",
       "--nlp must be auto, ipopt or sparse, got 'dense'"},
      {"design --problem problems/arm.yaml --modules \"P F O F O F\" --threads -1", "--threads must be from 1 to 256"},
      {"solve --problem problems/arm.yaml --structures 5 --nlp fast --out " + scratch("nlp").string(),
       "--nlp must be auto, ipopt or sparse, got 'fast'"},
  };
  for (const auto& [args, expected] : cases) {
    const CommandRun r = run_rdopt(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("rdopt: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists("/nonexistent/dir/x.json"));
  // A control character in a message is shown escaped, not sent to the terminal.
  std::ofstream(control) << "chain_axis: \"\\x07z\"\nmodules: 2\ntargets:\n  - {position: [0.1, 0, 0.2]}\n";
  const CommandRun axis = run_rdopt("eval --problem " + control.string() + " --modules \"P F\" --lengths 0.1,0.1");
  EXPECT_NE(axis.err.find("got '\\x07z'"), std::string::npos) << axis.err;
  EXPECT_EQ(axis.err.find('\x07'), std::string::npos);
}

// The write fails at the final rename (the target is a directory): the
// temporary file must be gone and nothing else written beside it.
TEST(Cli, AFailedWriteLeavesNoPartialFile) {
  const fs::path dir = scratch("failing");
  fs::remove_all(dir);
  fs::create_directories(dir / "front.json" / "occupied");
  const CommandRun r = run_rdopt("eval " + kArmA + " --json " + (dir / "front.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "front.json");
  }
  EXPECT_EQ(entries, 1);
}

TEST(Cli, VerifyRejectsATamperedFront) {
  const fs::path json = scratch("tamper.json");
  ASSERT_EQ(run_rdopt("eval " + kArmA + " --json " + json.string()).code, 0);
  nlohmann::json j = nlohmann::json::parse(slurp(json));
  // Target 5 is reached exactly, so a small change of q moves its error at first order.
  j["designs"][0]["targets"][4]["q"][0] = j["designs"][0]["targets"][4]["q"][0].get<double>() + 1e-6;
  std::ofstream(json) << j.dump();
  const CommandRun v = run_rdopt("verify " + json.string() + " --problem problems/arm.yaml");
  EXPECT_EQ(v.code, 1);
  EXPECT_NE(v.out.find("target 5: error"), std::string::npos) << v.out;
  j["designs"][0]["lengths"][2] = 0.9;
  std::ofstream(json) << j.dump();
  EXPECT_EQ(run_rdopt("verify " + json.string() + " --problem problems/arm.yaml").code, 1);
  // A design listed twice is found (a front holds each design once).
  nlohmann::json twice = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(run_rdopt("eval " + kArmA + " --json " + json.string()).code, 0);
  twice = nlohmann::json::parse(slurp(json));
  twice["designs"].push_back(twice["designs"][0]);
  std::ofstream(json) << twice.dump();
  const CommandRun dup = run_rdopt("verify " + json.string() + " --problem problems/arm.yaml");
  EXPECT_EQ(dup.code, 1);
  EXPECT_NE(dup.out.find("designs[1] (P F O F O F): the same design as designs[0]"), std::string::npos) << dup.out;
  std::ofstream(json) << "{\"problem\": 3}";
  const CommandRun bad = run_rdopt("verify " + json.string() + " --problem problems/arm.yaml");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  const CommandRun missing = run_rdopt("verify /nonexistent/front.json --problem problems/arm.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.err, "rdopt: error: /nonexistent/front.json: no such file or folder\n");
}

// The report of a real run renders in headless Chromium without script
// errors: the sort script ran (data-ready) and the designs table is there.
TEST(Cli, ReportRendersInHeadlessChromium) {
  const fs::path out = scratch("report-run");
  fs::remove_all(out);
  const CommandRun r =
      run_rdopt("solve --problem problems/arm.yaml --structures 12 --workers 2 --seed 3 --out " + out.string());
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
                          "--disable-component-update --disable-sync --user-data-dir=" +
                          profile.string() + " --enable-logging=stderr --v=0 --dump-dom file://" +
                          fs::absolute(out / "report.html").string() + " >" + (out / "dom.html").string() + " 2>" +
                          (out / "chromium.log").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(out / "chromium.log");
  const std::string dom = slurp(out / "dom.html");
  EXPECT_NE(dom.find("data-ready=\"1\""), std::string::npos) << "the page's script did not run";
  EXPECT_NE(dom.find("<table id=\"designs\">"), std::string::npos);
  EXPECT_NE(dom.find("<tbody>\n<tr"), std::string::npos) << "the designs table has no rows";
  const std::string log = slurp(out / "chromium.log");
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
}

// FIFOs and devices are refused before they are read (a FIFO used to hang, /dev/zero
// to read until memory ran out), wherever rdopt takes a file.
TEST(Cli, FifosAndDevicesAreRefusedNotRead) {
  const fs::path fifo = scratch("a-fifo");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path run = scratch("fifo-run");
  fs::remove_all(run);
  fs::create_directories(run);
  ASSERT_EQ(::mkfifo((run / "front.json").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((run / "run.sqlite").c_str(), 0600), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"eval --problem " + fifo.string() + " --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045",
       "is not a regular file"},
      {"eval --problem /dev/zero --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045",
       "is not a regular file"},
      {"show " + run.string(), "is not a regular file"},
      {"verify " + (run / "front.json").string(), "is not a regular file or a folder"},
      {"solve --resume " + run.string(), "holds no resumable run"},
  };
  for (const auto& [args, expected] : cases) {
    const CommandRun r = run_rdopt("timeout 20 " + std::string(RDOPT_BINARY) + " " + args, RDOPT_SOURCE_DIR, false);
    EXPECT_EQ(r.code, 2) << args << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << ": " << r.err;
  }
}

// Found by fuzz_store: a run.sqlite whose meta table holds a NULL (a tampered
// or corrupt store) crashed its reader (std::string from a null pointer).
TEST(Cli, ATamperedStoreIsRefusedNotACrash) {
  const fs::path d = scratch("tampered-store");
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string crash = slurp(fs::path(RDOPT_SOURCE_DIR) / "tests/fuzz/corpus/store/crash-null-meta-value.bin");
  ASSERT_GT(crash.size(), 1u);
  std::ofstream(d / "run.sqlite", std::ios::binary) << crash.substr(1);  // the first byte picks the fuzzed reader
  for (const std::string& args : {"show " + d.string(), "solve --resume " + d.string()}) {
    const CommandRun r = run_rdopt(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.find("basic_string"), std::string::npos) << r.err;  // what the old reader said
  }
}

}  // namespace

namespace {

// The servo catalog's FK task (bench/fk_task.py): targets its generating design reaches exactly.
TEST(Cli, ACatalogsTaskRunsEndToEndAndItsFrontVerifies) {
  const fs::path out = scratch("servo-fk");
  fs::remove_all(out);
  const CommandRun r =
      run_rdopt("solve --problem problems/servo-fk.yaml --structures 40 --seed 2 --workers 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Tw"), std::string::npos) << r.out;  // the catalog's names
  const std::string json = slurp(out / "front.json");
  EXPECT_NE(json.find("\"catalog\": \"problems/modules/servo.yaml\""), std::string::npos);
  const CommandRun v = run_rdopt("verify " + out.string());
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  // Every URDF the report wrote passes check_urdf (offset axes, a turned elbow, a linear actuator).
  int checked = 0;
  for (const auto& f : fs::directory_iterator(out / "urdf")) {
    const int status = std::system(("check_urdf " + f.path().string() + " >/dev/null 2>&1").c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << f.path();
    ++checked;
  }
  EXPECT_GT(checked, 0);
  // The generating design, evaluated: E_design = 4 joints + 0.765 m.
  const CommandRun e = run_rdopt(
      "eval --problem problems/servo-fk.yaml --modules \"Tw Hy K Hy K Hx\" --lengths 0.09,0.075,0.25,0.075,0.2,0.075");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.out.find("E_design  4.765000"), std::string::npos) << e.out;
  // The black box on the same catalog.
  const fs::path bb = scratch("servo-fk-bb");
  fs::remove_all(bb);
  const CommandRun b =
      run_rdopt("solve --method blackbox --problem problems/servo-fk.yaml --trials 2000 --seed 2 --out " + bb.string());
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(run_rdopt("verify " + bb.string()).code, 0);
}

// Length costs other than 1 through `design` and `enumerate`: the hinge's
// metre costs 3, the link's 1; the designs' E_design and the front verify.
TEST(Cli, DesignAndEnumeratePriceACatalogsLengthCosts) {
  const fs::path dir = scratch("costs");
  fs::remove_all(dir);
  fs::create_directories(dir / "modules");
  std::ofstream(dir / "modules" / "c.yaml")
      << "modules:\n"
         "  - {name: H, length: [0.05, 0.4], length_cost: 3,\n"
         "     steps: [{revolute: {axis: [0, 1, 0], range: [-3, 3]}}, {translate: 1}]}\n"
         "  - {name: K, length: [0.05, 0.4], steps: [{translate: 1}]}\n"
         "  - {name: T, length: [0.05, 0.3], steps: [{revolute: {axis: [0, 0, 1], range: [-pi, pi]}}, {translate: "
         "1}]}\n";
  std::ofstream(dir / "p.yaml") << "chain_axis: +z\nmodules: 2\ncatalog: modules/c.yaml\nreference_point: [3, 4]\n"
                                   "targets:\n"
                                   "  - {position: [0.1478, 0, 0.4777], rpy: [0, 0.3, 0]}\n"
                                   "  - {position: [-0.2823, 0, 0.4127], rpy: [0, -0.6, 0]}\n"
                                   "  - {position: [0.4207, 0, 0.2702], rpy: [0, 1.0, 0]}\n";
  const std::string problem = (dir / "p.yaml").string();
  const CommandRun d = run_rdopt("design --problem " + problem + " --modules \"H K\" --seed 1");
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.out.find("total length in [0.100, 0.800] m, length cost in [0.200, 1.600]"), std::string::npos) << d.out;
  // The reach end costs 1 + 3 x 0.1 + 0.4 (the cheap link at its longest; the
  // targets' 4 decimals leave E_task ~1e-4 there).
  bool cheapest_reach = false;
  std::istringstream rows(d.out);
  for (std::string row; std::getline(rows, row);) {
    double length = 0, task = 0, cost = 0;
    if (std::sscanf(row.c_str(), " %lf %lf %lf", &length, &task, &cost) == 3 && task < 1e-3 && cost < 1.7001) {
      cheapest_reach = true;
    }
  }
  EXPECT_TRUE(cheapest_reach) << d.out;
  const CommandRun below = run_rdopt("design --problem " + problem + " --modules \"H K\" --length-sum 0.19");
  EXPECT_EQ(below.code, 2);
  EXPECT_NE(below.err.find("--length-sum 0.1900 is below the structure's least length cost 0.2000"), std::string::npos)
      << below.err;
  const fs::path out = dir / "ref";
  const CommandRun e = run_rdopt("enumerate --fast --workers 2 --problem " + problem + " --out " + out.string());
  ASSERT_EQ(e.code, 0) << e.err;
  const CommandRun v = run_rdopt("verify " + out.string());
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_NE(slurp(out / "front.json").find("\"H K\""), std::string::npos);
  // E_design's terms as the catalog prices them add up: 1 joint + (3 x 0.1 + 0.3) of length cost, 0.4 m.
  const CommandRun one = run_rdopt("eval --problem " + problem + " --modules \"H K\" --lengths 0.1,0.3");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(one.out.find("E_design  1.600000  (E_joint 1 + E_length 0.600000; 1 joints, total length 0.400000 m)"),
            std::string::npos)
      << one.out;
  // front.json's e_length is that term: e_design = joint cost + e_length for every design.
  const nlohmann::json costed = nlohmann::json::parse(slurp(out / "front.json"));
  for (const auto& design : costed.at("designs")) {
    const double joints = design.at("dof").get<double>();  // every joint costs 1 here
    EXPECT_NEAR(design.at("e_design").get<double>(), joints + design.at("e_length").get<double>(), 1e-12);
  }
}

TEST(Cli, ABadCatalogGetsOneLineAndExitCode2) {
  const fs::path dir = scratch("badcat");
  fs::create_directories(dir / "modules");
  std::ofstream(dir / "modules" / "c.yaml") << "modules:\n  - name: A\n    length: [0.1, 0.2]\n    steps:\n"
                                               "      - revolute: {axis: [0, 0, 0], range: [-1, 1]}\n";
  std::ofstream(dir / "p.yaml") << "chain_axis: +z\nmodules: 2\ncatalog: modules/c.yaml\n"
                                   "targets:\n  - position: [0, 0, 0.3]\n    rpy: [0, 0, 0]\n";
  const CommandRun r =
      run_rdopt("eval --problem " + (dir / "p.yaml").string() + " --modules \"A A\" --lengths 0.1,0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find((dir / "modules" / "c.yaml").string() + ":5: module 'A' step 1: the joint axis is zero"),
            std::string::npos)
      << r.err;
}

}  // namespace

namespace {

// Axis targets (gripper down, free about the vertical): a 4-joint servo arm reaches them, the searches and
// verify use the same error.
TEST(Cli, AxisTargetsAreReachedWithoutTheFreeRotationAndVerify) {
  const CommandRun e = run_rdopt(
      "eval --problem problems/servo-pick.yaml --modules \"Tw Hy K Hy K Hy\" --lengths 0.09,0.075,0.2,0.075,0.2,0.075");
  ASSERT_EQ(e.code, 0) << e.err;
  // The table's columns line up past the longest target name (right-high, 10 characters).
  std::istringstream table(e.out);
  std::size_t error_end = std::string::npos;
  bool bin_left = false;
  int rows = 0;
  for (std::string row; std::getline(table, row);) {
    if (row.rfind("target ", 0) == 0) {
      error_end = row.find("error") + 5;
      continue;
    }
    if (error_end == std::string::npos) continue;
    if (row.empty()) break;  // the table's end
    ++rows;
    ASSERT_GT(row.size(), error_end) << row;
    EXPECT_EQ(row[error_end], ' ') << row;
    EXPECT_NE(row[error_end - 1], ' ') << row;
    if (row.rfind("bin-left ", 0) == 0) bin_left = row.substr(error_end - 8, 8) == "0.000000";
  }
  EXPECT_EQ(rows, 6) << e.out;
  EXPECT_TRUE(bin_left) << e.out;
  const fs::path out = scratch("servo-pick");
  fs::remove_all(out);
  const CommandRun r =
      run_rdopt("solve --problem problems/servo-pick.yaml --structures 30 --seed 1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const CommandRun v = run_rdopt("verify " + out.string());
  EXPECT_EQ(v.code, 0) << v.out << v.err;
}

}  // namespace
