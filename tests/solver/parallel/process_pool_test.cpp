#include "solver/parallel/process_pool.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <set>

#include "solver/parallel/byte_codec.hpp"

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

TEST(ProcessPool, OneWorkerRunsInProcessWithTheSameResults) {
  ProcessPool inline_pool(1, square);
  const auto r = inline_pool.run({job_of(5), job_of(6)});
  EXPECT_EQ(ByteReader(r[1]).f64(), 36.0);
}

TEST(ProcessPool, PropagatesAWorkersException) {
  ProcessPool pool(2, square);
  EXPECT_THROW(pool.run({job_of(1), job_of(-1), job_of(2)}), std::runtime_error);
  EXPECT_EQ(ByteReader(pool.run({job_of(4)}).front()).f64(), 16.0);  // still usable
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

}  // namespace
}  // namespace rdopt::solver
