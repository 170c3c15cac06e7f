// StopOnSignal's armed line (cli/common.hpp), in forked children: once
// exit_at_once arms it, a SIGTERM prints it and exits with 128 + 15 also
// after the run's StopOnSignal scope has ended (rank 0 writing the run's
// files when mpirun ends the job); unarmed, the signal's default stays.
#include "cli/common.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <string>

namespace rdopt::cli {
namespace {

struct Ended {
  int status = 0;
  std::string err;
};

// Runs `body` in a child whose stderr is a pipe; its status and what it wrote.
template <class F>
Ended in_child(const F& body) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    body();
    ::_exit(0);
  }
  ::close(fds[1]);
  Ended e;
  char buffer[256];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) e.err.append(buffer, static_cast<std::size_t>(n));
  ::close(fds[0]);
  ::waitpid(child, &e.status, 0);
  return e;
}

TEST(StopOnSignal, AnArmedLineOutlivesTheRunsScope) {
  const Ended e = in_child([] {
    StopOnSignal::exit_at_once("rdopt: error: rank 0 was stopped by a signal");
    { StopOnSignal during_the_search; }
    std::raise(SIGTERM);  // while the run's files are written
  });
  ASSERT_TRUE(WIFEXITED(e.status));
  EXPECT_EQ(WEXITSTATUS(e.status), 128 + SIGTERM);
  EXPECT_EQ(e.err, "rdopt: error: rank 0 was stopped by a signal\n");
}

TEST(StopOnSignal, UnarmedTheSignalsDefaultComesBackAfterTheScope) {
  const Ended e = in_child([] {
    { StopOnSignal during_the_search; }
    std::raise(SIGTERM);
  });
  ASSERT_TRUE(WIFSIGNALED(e.status));
  EXPECT_EQ(WTERMSIG(e.status), SIGTERM);
  EXPECT_TRUE(e.err.empty()) << e.err;
}

}  // namespace
}  // namespace rdopt::cli
