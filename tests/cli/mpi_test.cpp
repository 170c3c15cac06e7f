// rdopt under mpirun: `mpirun -np 3 rdopt ... --mpi` (rank 0 searches, ranks
// 1 and 2 are its workers) writes the front.json of `--workers 2`, byte for
// byte but for its wall time, for the hybrid, the black box and enumerate; a
// killed worker rank ends the run with one clear line and the run resumes to
// the uninterrupted front. Open MPI as root needs its two confirmations, and
// three ranks on a 2-core machine --oversubscribe.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "cli/run_store.hpp"
#include "cli_fixture.hpp"

namespace {

using namespace rdopt::testing::cli;

const std::string kMpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 3 --oversubscribe " +
                            std::string(RDOPT_BINARY) + " ";

// front.json without its wall time, the one line that may differ between runs.
std::string front_without_time(const fs::path& front) {
  std::istringstream in(slurp(front));
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.find("\"wall_time_s\"") == std::string::npos) out += line + "\n";
  }
  return out;
}

// Where two texts differ (gtest's own diff of 50,000-line strings runs out of memory).
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  for (int n = 1;; ++n) {
    const bool more_a = static_cast<bool>(std::getline(ia, la)), more_b = static_cast<bool>(std::getline(ib, lb));
    if (!more_a && !more_b) return "no difference";
    if (!more_a || !more_b || la != lb) return "line " + std::to_string(n) + ": '" + la + "' vs '" + lb + "'";
  }
}

// The same command under mpirun -np 3 --mpi and with --workers 2.
void same_front_as_local(const std::string& name, const std::string& args) {
  const fs::path mpi = scratch(name + "-mpi"), local = scratch(name + "-local");
  fs::remove_all(mpi);
  fs::remove_all(local);
  const CommandRun m = run_rdopt(kMpirun + args + " --out " + mpi.string() + " --mpi", RDOPT_SOURCE_DIR, false);
  ASSERT_EQ(m.code, 0) << m.out << m.err;
  EXPECT_NE(m.out.find("mpi          3 ranks (rank 0 + 2 workers)"), std::string::npos) << m.out;
  // The same figures in run.sqlite, for scripts; the line's message count among them.
  const auto meta = rdopt::cli::RunStore::read_meta(mpi);
  ASSERT_TRUE(meta.has_value());
  EXPECT_EQ(meta->at("mpi_ranks"), "3");
  EXPECT_NE(m.out.find(": " + meta->at("mpi_messages") + " messages ("), std::string::npos) << m.out;
  EXPECT_GE(std::stod(meta->at("mpi_rank0_busy_percent")), 0.0);
  ASSERT_EQ(run_rdopt(args + " --workers 2 --out " + local.string()).code, 0);
  EXPECT_EQ(rdopt::cli::RunStore::read_meta(local)->count("mpi_messages"), 0u);  // a local run has none
  const std::string front = front_without_time(mpi / "front.json"), expected = front_without_time(local / "front.json");
  EXPECT_GT(lines(front), 100);
  EXPECT_TRUE(front == expected) << first_difference(front, expected);
}

TEST(Mpi, TheHybridsFrontIsTheLocalPoolsByteForByte) {
  same_front_as_local("hy", "solve --problem problems/arm.yaml --structures 40 --seed 4");
}

TEST(Mpi, TheBlackBoxsFrontIsTheLocalThreadsByteForByte) {
  same_front_as_local("bb", "solve --method blackbox --problem problems/arm.yaml --trials 3000 --seed 4");
}

TEST(Mpi, TheEnumerationsFrontIsTheLocalPoolsByteForByte) {
  same_front_as_local("en", "enumerate --problem " + small_problem("mpi-two", 2).string() + " --fast");
}

// kill -9 of worker rank 1 mid-run: mpirun ends the job, whose log says
// from its start where the replies are and how to go on; resumed (here on local
// workers, as many as the MPI job had), the run reaches the designs of an
// uninterrupted one (its front.json names the problem by its absolute path).
TEST(Mpi, AKilledWorkerRankEndsTheRunAndItResumesToTheUninterruptedFront) {
  const std::string args = "solve --problem problems/arm.yaml --structures 120 --seed 4";
  const fs::path whole = scratch("mpi-kill-whole"), cut = scratch("mpi-kill-cut"), log = scratch("mpi-kill.log");
  fs::remove_all(whole);
  fs::remove_all(cut);
  ASSERT_EQ(run_rdopt(args + " --workers 2 --out " + whole.string()).code, 0);
  const pid_t launcher = ::fork();
  if (launcher == 0) {
    ::setsid();  // mpirun ends a failed job's process group: not this test's
    const std::string cmd = "cd " + std::string(RDOPT_SOURCE_DIR) + " && exec env " + kMpirun + args + " --out " +
                            cut.string() + " --mpi >" + log.string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Rank 1 by its environment, found as soon as it runs; killed once some
  // replies are stored (the WAL passes 100 kB in the run's first 0.1 s, its
  // search ends near 1.8 s; a kill while rank 0 writes the run's files must
  // get the same line, cli/common_test.cpp).
  pid_t rank1 = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto waited = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  while (rank1 == 0 && waited() < 60) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::error_code ec;
    for (const auto& p : fs::directory_iterator("/proc", ec)) {
      const std::string env = slurp(p.path() / "environ"), cmdline = slurp(p.path() / "cmdline");
      if (cmdline.find(cut.string()) != std::string::npos && cmdline.rfind("mpirun", 0) != 0 &&
          env.find(std::string("OMPI_COMM_WORLD_RANK=1") + '\0') != std::string::npos) {
        rank1 = static_cast<pid_t>(std::stol(p.path().filename().string()));
      }
    }
  }
  ASSERT_NE(rank1, 0) << "no worker rank 1 found: " << slurp(log);
  for (std::error_code ec; waited() < 60; std::this_thread::sleep_for(std::chrono::milliseconds(5))) {
    if (fs::exists(cut / "run.sqlite-wal", ec) && fs::file_size(cut / "run.sqlite-wal", ec) >= 100000) break;
  }
  ::kill(rank1, SIGKILL);
  const std::optional<int> ended = wait_for_exit(launcher, 60);
  ASSERT_TRUE(ended) << "mpirun still going 60 s after a rank died";
  EXPECT_NE(*ended, 0);
  // Open MPI 4.1 ends the job by SIGKILL, mostly with no SIGTERM before it
  // that rank 0 could answer (its line then is best effort): the run's first
  // lines say how to go on.
  const std::string said = slurp(log);
  EXPECT_NE(
      said.find("rdopt: note: mpirun ends the whole job when a rank dies; every reply is stored in " + cut.string() +
                "/run.sqlite as it arrives, so a run ended so continues with: mpirun -np 3 "
                "rdopt solve --resume " +
                cut.string() + " --mpi"),
      std::string::npos)
      << said;
  const CommandRun again = run_rdopt("solve --resume " + cut.string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("taken from run.sqlite"), std::string::npos) << again.out;
  EXPECT_EQ(designs_of(cut / "front.json"), designs_of(whole / "front.json"));
}

// A run resumed under mpirun needs as many workers as it started with (one
// line otherwise), and then extends to the front of a run started with the
// larger budget; --workers has no meaning under --mpi.
TEST(Mpi, AResumeUnderMpirunNeedsTheRunsWorkerCountAndExtendsTheRun) {
  const std::string args = "solve --problem problems/arm.yaml --seed 2";
  const fs::path d = scratch("mpi-resume"), direct = scratch("mpi-resume-direct");
  fs::remove_all(d);
  fs::remove_all(direct);
  ASSERT_EQ(run_rdopt(args + " --structures 8 --workers 2 --out " + d.string()).code, 0);
  ASSERT_EQ(run_rdopt(args + " --structures 16 --workers 2 --out " + direct.string()).code, 0);
  const std::string four = std::string(kMpirun).replace(kMpirun.find("-np 3"), 5, "-np 4");
  const CommandRun refused =
      run_rdopt(four + "solve --resume " + d.string() + " --structures 16 --mpi", RDOPT_SOURCE_DIR, false);
  EXPECT_NE(refused.code, 0);
  EXPECT_NE(refused.err.find("was started with 2 workers; resume it under mpirun -np 3"), std::string::npos)
      << refused.err;
  const CommandRun resumed =
      run_rdopt(kMpirun + "solve --resume " + d.string() + " --structures 16 --mpi", RDOPT_SOURCE_DIR, false);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("taken from run.sqlite"), std::string::npos) << resumed.out;
  EXPECT_EQ(designs_of(d / "front.json"), designs_of(direct / "front.json"));
  const CommandRun workers =
      run_rdopt(kMpirun + args + " --structures 8 --workers 2 --out " + scratch("mpi-workers-2").string() + " --mpi",
                RDOPT_SOURCE_DIR, false);
  EXPECT_NE(workers.code, 0);
  EXPECT_NE(workers.err.find("--workers: under --mpi the workers are the MPI job's ranks"), std::string::npos)
      << workers.err;
}

// Without a launcher, --mpi is one line and exit code 2 (MPI is not started).
TEST(Cli, MpiWithoutALauncherSaysSoInOneLine) {
  for (const std::string cmd :
       {"solve --problem problems/arm.yaml --structures 8 --out ", "enumerate --problem problems/arm.yaml --out "}) {
    const CommandRun r = run_rdopt(cmd + scratch("no-launcher").string() + " --mpi");
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--mpi: this process was not started by an MPI launcher; run 'mpirun -np K rdopt"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(scratch("no-launcher")));
  }
}

}  // namespace
