// `rdopt enumerate` end to end: a killed enumeration, whole or one part of
// it, resumes to the uninterrupted run's front; `--part` covers the canonical
// structures once and refuses what is not K/N.
#include <gtest/gtest.h>

#include <fstream>

#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_fixture.hpp"

namespace {

using namespace rdopt::testing::cli;

TEST(Cli, AKilledEnumerationResumesToTheUninterruptedFront) {
  const fs::path problem = small_problem("three", 3), whole = scratch("enum-whole"), cut = scratch("enum-cut");
  fs::remove_all(whole);
  fs::remove_all(cut);
  const std::string args =
      "enumerate --problem " + problem.string() + " --workers 2 --fast --batch 4 --fill-rounds 0 --out ";
  ASSERT_EQ(run_rdopt(args + whole.string()).code, 0);
  const pid_t pid = spawn_rdopt(args + cut.string(), scratch("enum-cut.log"));
  const int status = kill_once_stored(pid, cut, 60000);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the enumeration finished before it was killed";
  const CommandRun shown = run_rdopt("show " + cut.string());
  EXPECT_NE((shown.out + shown.err).find(problem.string() + " --fast --out " + cut.string() + " --resume"),
            std::string::npos)
      << shown.out << shown.err;
  const CommandRun resumed = run_rdopt(args + cut.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("from the store"), std::string::npos) << resumed.out;
  EXPECT_EQ(designs_of(cut / "front.json"), designs_of(whole / "front.json"));
}

// `enumerate --part K/N`: the parts cover the canonical structures once, each
// says which part it is, and a killed part resumes (by the command `show`
// gives) to the uninterrupted part's front; a bad part is one line and exit 2.
TEST(Cli, AnEnumerationPartSaysWhichPartAndResumesAsThatPart) {
  const fs::path problem = small_problem("three-parts", 3), whole = scratch("enum-part-whole"),
                 cut = scratch("enum-part-cut"), other = scratch("enum-part-other");
  for (const fs::path& d : {whole, cut, other}) fs::remove_all(d);
  const std::string args = "enumerate --problem " + problem.string() + " --workers 2 --fast --batch 2 --fill-rounds 0 ";
  const CommandRun first = run_rdopt(args + "--part 1/2 --out " + whole.string());
  ASSERT_EQ(first.code, 0) << first.err;
  const CommandRun second = run_rdopt(args + "--part 2/2 --out " + other.string());
  ASSERT_EQ(second.code, 0) << second.err;
  std::size_t in1 = 0, in2 = 0, all1 = 0, all2 = 0;
  ASSERT_EQ(std::sscanf(first.out.substr(first.out.find("part         1/2")).c_str(),
                        "part 1/2: %zu of the %zu canonical structures", &in1, &all1),
            2)
      << first.out;
  ASSERT_EQ(std::sscanf(second.out.substr(second.out.find("part         2/2")).c_str(),
                        "part 2/2: %zu of the %zu canonical structures", &in2, &all2),
            2)
      << second.out;
  EXPECT_EQ(all1, all2);
  EXPECT_EQ(in1 + in2, all1);
  EXPECT_EQ(in1, (all1 + 1) / 2);

  const pid_t pid = spawn_rdopt(args + "--part 1/2 --out " + cut.string(), scratch("enum-part-cut.log"));
  const int status = kill_once_stored(pid, cut, 40000);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the part finished before it was killed";
  const CommandRun shown = run_rdopt("show " + cut.string());
  const std::string resume =
      "rdopt enumerate --problem " + problem.string() + " --fast --part 1/2 --out " + cut.string() + " --resume";
  EXPECT_NE((shown.out + shown.err).find(resume), std::string::npos) << shown.out << shown.err;
  const CommandRun wrong =
      run_rdopt("enumerate --problem " + problem.string() + " --fast --part 2/2 --out " + cut.string() + " --resume");
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.err.find("the run was started with --part 1/2, not --part 2/2"), std::string::npos) << wrong.err;
  const CommandRun resumed = run_rdopt(resume.substr(6) + " --workers 2 --batch 2 --fill-rounds 0");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("from the store"), std::string::npos) << resumed.out;
  EXPECT_EQ(designs_of(cut / "front.json"), designs_of(whole / "front.json"));

  for (const char* bad : {"0/2", "3/2", "1/0", "x/2", "1/2/3", "2"}) {
    const CommandRun r = run_rdopt(args + "--part " + bad + " --out " + scratch("enum-part-bad").string());
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--part: '" + std::string(bad) + "' is not K/N"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(scratch("enum-part-bad"))) << bad;
  }
}

// --bound-front: a CSV front's points prune as the run's own front would (a
// point at (0, 0) dominates every structure's best: none is solved); a file
// that is not a front, or none, is one line and exit 2, with no run folder.
TEST(Cli, AnEnumerationPrunesByABoundFrontsPointsAndRefusesABadOne) {
  const fs::path problem = small_problem("bound-front", 2), out = scratch("enum-bound");
  const fs::path corner = scratch("bound-corner.csv"), bad = scratch("bound-bad.csv");
  std::ofstream(corner) << "modules,dof,e_task,e_design\nP F,1,0,0\n";
  std::ofstream(bad) << "modules,dof,e_task\nP F,1,0\n";
  const std::string args = "enumerate --problem " + problem.string() + " --workers 2 --fast --fill-rounds 0 ";
  fs::remove_all(out);
  const CommandRun pruned = run_rdopt(args + "--bound-front " + corner.string() + " --out " + out.string());
  ASSERT_EQ(pruned.code, 0) << pruned.err;
  EXPECT_NE(pruned.out.find(": 0 solved now, 0 from the store, "), std::string::npos) << pruned.out;
  for (const fs::path& file : {bad, scratch("bound-missing.csv")}) {
    fs::remove_all(out);
    const CommandRun r = run_rdopt(args + "--bound-front " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << file;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--bound-front: " + file.string()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << file;
  }
}

}  // namespace
