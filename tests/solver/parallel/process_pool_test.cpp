#include "rdopt/solver/parallel/process_pool.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "rdopt/solver/parallel/byte_codec.hpp"

namespace rdopt::solver {
namespace {

std::string square(const std::string& job) {
  ByteReader r(job);
  const double x = r.f64();
  if (x < 0) throw std::runtime_error("negative input");
  ByteWriter w;
  w.f64(x * x);
  w.i64(::getpid());
  return w.bytes();
}

std::string job_of(double x) {
  ByteWriter w;
  w.f64(x);
  return w.bytes();
}

TEST(ProcessPool, ReturnsResultsInJobOrderFromSeveralProcesses) {
  ProcessPool pool(2, square);
  std::vector<std::string> jobs;
  for (int i = 0; i < 40; ++i) jobs.push_back(job_of(i));
  const auto results = pool.run(jobs);
  ASSERT_EQ(results.size(), 40u);
  std::set<long long> pids;
  for (int i = 0; i < 40; ++i) {
    ByteReader r(results[i]);
    EXPECT_EQ(r.f64(), static_cast<double>(i * i));
    pids.insert(r.i64());
  }
  EXPECT_FALSE(pids.count(::getpid()));  // not run in this process
  EXPECT_GE(pids.size(), 1u);
  // The pool is reusable.
  EXPECT_EQ(ByteReader(pool.run({job_of(3)}).front()).f64(), 9.0);
}

// One worker runs the jobs in this process (the pid each reply carries is
// ours), with the replies of forked workers, in job order.
TEST(ProcessPool, OneWorkerRunsInProcessWithTheSameResults) {
  ProcessPool inline_pool(1, square), forked(2, square);
  std::vector<std::string> jobs;
  for (int i = 0; i < 12; ++i) jobs.push_back(job_of(0.5 * i));
  const auto in_process = inline_pool.run(jobs), elsewhere = forked.run(jobs);
  ASSERT_EQ(in_process.size(), jobs.size());
  ASSERT_EQ(elsewhere.size(), jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    ByteReader a(in_process[i]), b(elsewhere[i]);
    const double x = a.f64();
    EXPECT_EQ(x, 0.25 * static_cast<double>(i * i));
    EXPECT_EQ(x, b.f64());
    EXPECT_EQ(a.i64(), ::getpid()) << i;
    EXPECT_NE(b.i64(), ::getpid()) << i;
  }
}

TEST(ProcessPool, PropagatesAWorkersException) {
  ProcessPool pool(2, square);
  EXPECT_THROW(pool.run({job_of(1), job_of(-1), job_of(2)}), std::runtime_error);
  EXPECT_EQ(ByteReader(pool.run({job_of(4)}).front()).f64(), 16.0);  // still usable
}

// Each successful reply is handed to on_reply as it arrives, before run()
// returns or throws (a failed job's is not): what a store keeps of a batch
// that ends in an error.
TEST(ProcessPool, OnReplySeesEverySuccessfulReplyBeforeRunThrows) {
  for (int workers : {1, 2}) {
    ProcessPool pool(workers, square);
    std::map<std::size_t, double> seen;
    const auto keep = [&](std::size_t job, const std::string& reply) { seen[job] = ByteReader(reply).f64(); };
    const std::vector<std::string> jobs = {job_of(1), job_of(2), job_of(-1), job_of(3)};
    if (workers == 1) {
      EXPECT_THROW(pool.run(jobs, std::nullopt, keep), std::runtime_error);  // in process: stops at the failure
      EXPECT_EQ(seen, (std::map<std::size_t, double>{{0, 1.0}, {1, 4.0}}));
    } else {
      EXPECT_THROW(pool.run(jobs, std::nullopt, keep), std::runtime_error);
      EXPECT_EQ(seen, (std::map<std::size_t, double>{{0, 1.0}, {1, 4.0}, {3, 9.0}}));
    }
  }
}

// Out of file descriptors part-way (a low RLIMIT_NOFILE, in a child process
// of the test): the constructor throws and leaves no worker behind.
TEST(ProcessPool, AFailedStartReapsTheWorkersItStarted) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const rlimit low{32, 32};
    if (::setrlimit(RLIMIT_NOFILE, &low) != 0) ::_exit(10);
    int code = 11;  // no exception
    try {
      ProcessPool pool(64, square);  // 4 descriptors a worker
    } catch (const std::runtime_error& e) {
      const bool named = std::string(e.what()).find("pipe failed for worker") != std::string::npos;
      // Every worker started was reaped: this process has no children left.
      code = !named ? 12 : (::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD) ? 0 : 13;
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: setrlimit, 11: no exception, 12: another message, 13: workers left";
}

// A job that never ends (x = 1000: it sleeps), else square.
std::string square_or_hang(const std::string& job) {
  if (ByteReader(job).f64() == 1000) ::sleep(600);
  return square(job);
}

// The child processes of `pid` (its main thread's).
std::vector<pid_t> children_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> out;
  for (pid_t c; in >> c;) out.push_back(c);
  return out;
}

bool alive(pid_t pid) { return ::kill(pid, 0) == 0; }

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// A worker silent past the silence limit is taken for hung: killed, and run()
// throws WorkerHung; a stop time kills the running jobs and throws PoolStopped.
TEST(ProcessPool, AHungWorkerIsKilledAtTheSilenceLimitAndAllAtTheStopTime) {
  {
    ProcessPool pool(2, square_or_hang, 0.5);
    const std::vector<pid_t> workers = children_of(::getpid());
    ASSERT_EQ(workers.size(), 2u);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_THROW(pool.run({job_of(2), job_of(1000), job_of(3)}), WorkerHung);
    EXPECT_LT(seconds_since(t0), 3.0);
    for (pid_t w : workers) EXPECT_FALSE(alive(w)) << w;      // killed and reaped
    EXPECT_THROW(pool.run({job_of(2)}), std::runtime_error);  // no workers left
  }
  {
    ProcessPool pool(2, square_or_hang);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_THROW(pool.run({job_of(1000), job_of(1000)}, Clock::now() + std::chrono::milliseconds(300)), PoolStopped);
    EXPECT_LT(seconds_since(t0), 2.0);
  }
  {  // A stopped (SIGSTOP) worker is silent too.
    ProcessPool pool(2, square, 0.5);
    const std::vector<pid_t> workers = children_of(::getpid());
    ASSERT_EQ(workers.size(), 2u);
    ::kill(workers[0], SIGSTOP);
    std::vector<std::string> jobs;
    for (int i = 0; i < 10; ++i) jobs.push_back(job_of(i));
    EXPECT_THROW(pool.run(jobs), WorkerHung);
    EXPECT_FALSE(alive(workers[0]));
  }
  {  // A stopped worker's pipe fills up on a job larger than the pipe: the
     // send, too, ends at the stop time (it waited for the silence limit).
    ProcessPool pool(
        2, [](const std::string& job) { return std::to_string(job.size()); }, 600.0);
    const std::vector<pid_t> workers = children_of(::getpid());
    ASSERT_EQ(workers.size(), 2u);
    for (pid_t w : workers) ::kill(w, SIGSTOP);
    const std::string large(1 << 20, 'x');
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_THROW(pool.run({large, large}, Clock::now() + std::chrono::milliseconds(300)), PoolStopped);
    EXPECT_LT(seconds_since(t0), 2.0);
    for (pid_t w : workers) EXPECT_FALSE(alive(w)) << w;
  }
}

// Workers die with their parent at once (PR_SET_PDEATHSIG), not at their next read.
TEST(ProcessPool, WorkersDieWithTheirParent) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t parent = ::fork();
  if (parent == 0) {
    ProcessPool pool(2, square_or_hang);
    const char c = 'x';
    (void)!::write(ready[1], &c, 1);
    pool.run({job_of(1000), job_of(1000)});  // both busy; killed from outside
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::vector<pid_t> workers = children_of(parent);
  ASSERT_EQ(workers.size(), 2u);
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  // Orphans are reaped by whoever adopts them: a dead worker is gone, or a zombie for a while.
  auto dead = [](pid_t w) {
    std::ifstream stat("/proc/" + std::to_string(w) + "/stat");
    std::string line;
    std::getline(stat, line);
    return line.empty() || line.find(") Z ") != std::string::npos;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (seconds_since(t0) < 5.0 && !(dead(workers[0]) && dead(workers[1]))) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(dead(workers[0]) && dead(workers[1]));
  EXPECT_LT(seconds_since(t0), 1.0);
  ::close(ready[0]);
  ::close(ready[1]);
}

// Spares (jobs from index `required` on) run on a worker that would wait
// while a required job still runs. The required job here waits until a
// flag file exists, which on_reply creates once every spare has replied:
// it returns "1" only if all spares ran beside it. A failed spare is no
// error; one worker (in process) runs none.
TEST(ProcessPool, SparesRunOnlyBesideARequiredJobAndTheirFailuresAreNoErrors) {
  const std::string flag = ::testing::TempDir() + "rdopt_spares_flag_" + std::to_string(::getpid());
  std::remove(flag.c_str());
  auto work = [flag](const std::string& job) {
    if (ByteReader(job).f64() != 1000) return square(job);
    bool seen = false;
    for (int i = 0; i < 2000 && !seen; ++i) {  // at most 20 s
      seen = std::ifstream(flag).good();
      if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ByteWriter w;
    w.f64(seen ? 1 : 0);
    return w.bytes();
  };
  ProcessPool pool(2, work);
  const std::vector<std::string> jobs = {job_of(1000), job_of(2), job_of(-1), job_of(3), job_of(4)};
  std::set<std::size_t> replied;
  const auto on_reply = [&](std::size_t job, const std::string&) {
    replied.insert(job);
    if (replied == std::set<std::size_t>{1, 3, 4}) std::ofstream(flag) << "go";
  };
  const std::vector<std::string> r = pool.run(jobs, std::nullopt, on_reply, 1);
  std::remove(flag.c_str());
  ASSERT_EQ(r.size(), jobs.size());
  EXPECT_EQ(ByteReader(r[0]).f64(), 1.0) << "the spares did not all run beside the required job";
  EXPECT_EQ(ByteReader(r[1]).f64(), 4.0);
  EXPECT_TRUE(r[2].empty());  // the failed spare
  EXPECT_EQ(ByteReader(r[3]).f64(), 9.0);
  EXPECT_EQ(ByteReader(r[4]).f64(), 16.0);

  ProcessPool inline_pool(1, square);
  const std::vector<std::string> one = inline_pool.run({job_of(2), job_of(3)}, std::nullopt, nullptr, 1);
  EXPECT_EQ(ByteReader(one[0]).f64(), 4.0);
  EXPECT_TRUE(one[1].empty());
}

// A spare still running when its batch is done goes on while the caller
// works: the next run takes it as its own job of the same bytes (it is not
// run again), and hands out the reply of one it does not hold as a late
// spare. The spares here wait for a flag file, so they are surely still
// running when the first run returns; every job run is logged once.
TEST(ProcessPool, SparesStillRunningGoOnAndALaterRunTakesThemBack) {
  const std::string dir = ::testing::TempDir() + "rdopt_carried_" + std::to_string(::getpid());
  const std::string flag = dir + ".flag", log = dir + ".log";
  std::remove(flag.c_str());
  std::remove(log.c_str());
  auto work = [flag, log](const std::string& job) {
    const double x = ByteReader(job).f64();
    std::ofstream(log, std::ios::app) << x << "\n";
    for (int i = 0; x >= 100 && i < 2000 && !std::ifstream(flag).good(); ++i)  // at most 20 s
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return square(job);
  };
  ProcessPool pool(2, work);
  const std::vector<std::string> first = pool.run({job_of(1), job_of(100), job_of(200)}, std::nullopt, nullptr, 1);
  EXPECT_EQ(ByteReader(first[0]).f64(), 1.0);
  EXPECT_TRUE(first[1].empty() && first[2].empty());  // both spares still wait for the flag
  EXPECT_TRUE(pool.take_late_spares().empty());

  std::ofstream(flag) << "go";
  const std::vector<std::string> second = pool.run({job_of(200), job_of(3)});
  EXPECT_EQ(ByteReader(second[0]).f64(), 40000.0);
  EXPECT_EQ(ByteReader(second[1]).f64(), 9.0);
  std::vector<std::pair<std::string, std::string>> late = pool.take_late_spares();
  for (int k = 0; late.empty() && k < 100; ++k) {  // the spare 100 comes back during one of these runs
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    (void)pool.run({job_of(10 + k)});
    late = pool.take_late_spares();
  }
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].first, job_of(100));
  EXPECT_EQ(ByteReader(late[0].second).f64(), 10000.0);
  EXPECT_TRUE(pool.take_late_spares().empty());  // handed out once

  std::map<double, int> runs;
  std::ifstream in(log);
  for (double x; in >> x;) ++runs[x];
  for (double x : {1.0, 100.0, 200.0, 3.0}) EXPECT_EQ(runs[x], 1) << x;
  EXPECT_GE(pool.usage().jobs, 4);
  EXPECT_GT(pool.usage().busy_s, 0.0);
  std::remove(flag.c_str());
  std::remove(log.c_str());
}

}  // namespace
}  // namespace rdopt::solver
