// A run folder is self-contained: it keeps the problem, catalog and target
// files it was solved on (DIR/problem/), so show, export, verify and
// --resume work wherever it is moved, from any directory; a problem edited
// after the run is never used silently; a damaged copy is named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"

namespace rdopt::testing::cli {
namespace {

// A task with a catalog and a targets CSV beside it, in a folder of its own.
fs::path make_task(const fs::path& tree) {
  fs::remove_all(tree);
  fs::create_directories(tree / "modules");
  fs::copy_file(fs::path(RDOPT_SOURCE_DIR) / "problems/modules/servo.yaml", tree / "modules/servo.yaml");
  std::ofstream(tree / "pick.csv") << "x,y,z,kind,ax,ay,az,name\n0.25,0.15,0.05,axis,0,0,-1,left\n"
                                      "0.25,-0.15,0.05,axis,0,0,-1,right\n0.15,0,0.15,axis,0,0,-1,high\n";
  std::ofstream(tree / "pick.yaml") << "name: pick\nchain_axis: +z\nmodules: 4\ncatalog: modules/servo.yaml\n"
                                       "targets_csv: pick.csv\n";
  return tree / "pick.yaml";
}

// `run` moved to a scratch folder of that name (anything there before removed).
fs::path moved_away(const fs::path& run, const std::string& name) {
  const fs::path to = scratch(name);
  fs::remove_all(to);
  fs::rename(run, to);
  return to;
}

TEST(RunFolder, KeepsItsProblemFilesAndWorksWhereverItIsMoved) {
  const fs::path tree = scratch("self-contained");
  make_task(tree);
  // Started from the task's folder with relative names, as a user would.
  ASSERT_EQ(run_rdopt("solve --problem pick.yaml --structures 6 --workers 1 --out runs/r", tree.string()).code, 0);
  const fs::path run = tree / "runs/r";
  for (const char* f : {"pick.yaml", "modules/servo.yaml", "pick.csv", "files.json"}) {
    EXPECT_TRUE(fs::is_regular_file(run / "problem" / f)) << f;
  }
  EXPECT_EQ(slurp(run / "problem/modules/servo.yaml"), slurp(tree / "modules/servo.yaml"));
  const std::string front = slurp(run / "front.json");
  EXPECT_NE(front.find("\"problem_hash\""), std::string::npos);

  // Moved away from the task, used from another folder and from inside it
  // (the report's own hint, "rdopt export . --index N"); the task deleted.
  const fs::path moved = moved_away(run, "self-contained-moved");
  fs::remove_all(tree);
  const CommandRun shown = run_rdopt("show " + moved.string(), "/");
  ASSERT_EQ(shown.code, 0) << shown.err;
  EXPECT_NE(shown.out.find("problem      pick"), std::string::npos) << shown.out;
  const CommandRun exported = run_rdopt("export . --index 0 -o " + scratch("moved.xml").string(), moved.string());
  ASSERT_EQ(exported.code, 0) << exported.err;
  const CommandRun verified = run_rdopt("verify " + moved.string(), "/");
  EXPECT_EQ(verified.code, 0) << verified.out << verified.err;

  // The task made again and edited (its root 0.2 m up): the run keeps
  // reporting what it was solved on, and refuses the edited file if given.
  make_task(tree);
  std::ofstream(tree / "pick.yaml", std::ios::app) << "root: {position: [0, 0, 0.2]}\n";
  const CommandRun own = run_rdopt("export " + moved.string() + " --index 0 -o " + scratch("own.xml").string(), "/");
  ASSERT_EQ(own.code, 0) << own.err;
  const CommandRun edited = run_rdopt("export " + moved.string() + " --index 0 --problem " +
                                          (tree / "pick.yaml").string() + " -o " + scratch("edited.xml").string(),
                                      "/");
  EXPECT_EQ(edited.code, 2);
  EXPECT_EQ(lines(edited.err), 1) << edited.err;
  EXPECT_NE(edited.err.find("is not the problem " + (moved / "front.json").string() + " was solved on"),
            std::string::npos)
      << edited.err;
  EXPECT_FALSE(fs::exists(scratch("edited.xml")));
  // A front file on its own (no copy beside it) finds the task it names, sees it was edited, and refuses it.
  const fs::path alone = tree / "runs/alone";
  fs::create_directories(alone);
  fs::copy_file(moved / "front.json", alone / "front.json");
  const CommandRun stale =
      run_rdopt("export " + alone.string() + " --index 0 -o " + scratch("stale.xml").string(), tree.string());
  EXPECT_EQ(stale.code, 2);
  EXPECT_NE(stale.err.find("pick.yaml is not the problem"), std::string::npos) << stale.err;
  EXPECT_NE(stale.err.find("pass the problem it was solved on with --problem"), std::string::npos) << stale.err;
  // verify takes another problem with a note (its errors say how they differ).
  const CommandRun noted = run_rdopt("verify " + moved.string() + " --problem " + (tree / "pick.yaml").string(), "/");
  EXPECT_EQ(noted.code, 1) << noted.out << noted.err;
  EXPECT_NE(noted.out.find("note: "), std::string::npos) << noted.out;

  // A damaged copy is named, not used.
  std::ofstream(moved / "problem/pick.csv", std::ios::app) << "0.1,0.1,0.1,axis,0,0,-1,extra\n";
  const CommandRun damaged = run_rdopt("show " + moved.string(), "/");
  EXPECT_EQ(damaged.code, 2);
  EXPECT_NE(damaged.err.find("the run's copy of its problem is damaged"), std::string::npos) << damaged.err;
  EXPECT_NE(damaged.err.find("pick.csv"), std::string::npos) << damaged.err;
  fs::remove_all(tree);
  fs::remove_all(moved);
}

// A killed run of a task with a catalog resumes (the content hash does not
// depend on the path the problem was given by: the run starts from a relative
// name and resumes from the absolute one it stores), and a moved one resumes
// on its own copy; an edited original is refused.
TEST(RunFolder, AKilledRunOfACatalogTaskResumesAlsoMoved) {
  const fs::path tree = scratch("resume-catalog");
  make_task(tree);
  const fs::path cut = tree / "cut";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = "cd " + tree.string() + " && exec " + std::string(RDOPT_BINARY) +
                            " solve --problem pick.yaml --structures 400 --workers 1 --out cut >/dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const int status = kill_once_stored(pid, cut, 60000);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
  const std::string original = slurp(tree / "pick.csv");
  std::ofstream(tree / "pick.csv", std::ios::app) << "0.1,0.1,0.1,axis,0,0,-1,extra\n";
  const CommandRun refused = run_rdopt("solve --resume " + cut.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("pick.csv has changed since the run started"), std::string::npos) << refused.err;
  std::ofstream(tree / "pick.csv", std::ios::trunc) << original;  // the original back as it was
  const fs::path moved = moved_away(cut, "resume-catalog-moved");
  fs::remove_all(tree);
  const CommandRun resumed = run_rdopt("solve --resume " + moved.string(), "/");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("taken from run.sqlite"), std::string::npos) << resumed.out;
  EXPECT_EQ(run_rdopt("verify " + moved.string(), "/").code, 0);
  fs::remove_all(moved);
}

}  // namespace
}  // namespace rdopt::testing::cli
