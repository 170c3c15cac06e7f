#include "solver/parallel/process_pool.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rdopt::solver {

namespace {

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

// A message: its size (8 bytes) and its bytes. Status byte first on replies.
bool send(int fd, const std::string& msg) {
  const std::uint64_t n = msg.size();
  return write_all(fd, &n, sizeof n) && write_all(fd, msg.data(), msg.size());
}

bool receive(int fd, std::string& msg) {
  std::uint64_t n = 0;
  if (!read_all(fd, &n, sizeof n)) return false;
  msg.resize(n);
  return read_all(fd, msg.data(), n);
}

}  // namespace

ProcessPool::ProcessPool(int workers, Work work) : workers_(std::max(1, workers)), work_(std::move(work)) {
  if (workers_ < 2) return;
  for (int w = 0; w < workers_; ++w) {
    int down[2] = {-1, -1}, up[2] = {-1, -1};
    const bool piped = ::pipe(down) == 0 && ::pipe(up) == 0;
    const pid_t pid = piped ? ::fork() : -1;
    if (pid < 0) {
      // The workers started so far get EOF and are reaped: no half-built pool stays behind.
      const std::string why = std::strerror(errno);  // of the pipe or the fork that failed
      for (int fd : {down[0], down[1], up[0], up[1]}) {
        if (fd >= 0) ::close(fd);
      }
      release();
      throw std::runtime_error(std::string("ProcessPool: ") + (piped ? "fork" : "pipe") + " failed for worker " +
                               std::to_string(w + 1) + " of " + std::to_string(workers_) + ": " + why);
    }
    if (pid == 0) {
      // The worker: close what belongs to the parent and the other workers.
      ::close(down[1]);
      ::close(up[0]);
      for (const Worker& other : children_) {
        ::close(other.to_child);
        ::close(other.from_child);
      }
      std::string job;
      while (receive(down[0], job)) {
        std::string reply;
        try {
          reply = std::string(1, '\1') + work_(job);
        } catch (const std::exception& e) {
          reply = std::string(1, '\0') + e.what();
        }
        if (!send(up[1], reply)) break;
      }
      ::_exit(0);
    }
    ::close(down[0]);
    ::close(up[1]);
    children_.push_back({pid, down[1], up[0]});
  }
}

ProcessPool::~ProcessPool() { release(); }

void ProcessPool::release() {
  for (Worker& w : children_) {
    ::close(w.to_child);  // EOF: the worker leaves its loop
    ::close(w.from_child);
  }
  for (Worker& w : children_) {
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  children_.clear();
}

std::vector<std::string> ProcessPool::run(const std::vector<std::string>& jobs) {
  std::vector<std::string> results(jobs.size());
  if (children_.empty()) {
    for (std::size_t i = 0; i < jobs.size(); ++i) results[i] = work_(jobs[i]);
    return results;
  }
  std::vector<long long> running(children_.size(), -1);
  std::size_t next = 0, done = 0;
  auto dispatch = [&](std::size_t w) {
    if (next >= jobs.size()) return;
    if (!send(children_[w].to_child, jobs[next])) throw std::runtime_error("ProcessPool: a worker died");
    running[w] = static_cast<long long>(next++);
  };
  for (std::size_t w = 0; w < children_.size(); ++w) dispatch(w);
  std::string error;
  while (done < jobs.size()) {
    std::vector<pollfd> fds;
    for (std::size_t w = 0; w < children_.size(); ++w) {
      fds.push_back({children_[w].from_child, static_cast<short>(running[w] >= 0 ? POLLIN : 0), 0});
    }
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("ProcessPool: poll failed");
    }
    for (std::size_t w = 0; w < children_.size(); ++w) {
      if (running[w] < 0 || (fds[w].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      std::string reply;
      if (!receive(children_[w].from_child, reply) || reply.empty()) {
        throw std::runtime_error("ProcessPool: a worker died (job " + std::to_string(running[w]) + ")");
      }
      if (reply[0] != '\1' && error.empty()) error = reply.substr(1);
      results[static_cast<std::size_t>(running[w])] = reply.substr(1);
      running[w] = -1;
      ++done;
      dispatch(w);
    }
  }
  if (!error.empty()) throw std::runtime_error("worker: " + error);
  return results;
}

}  // namespace rdopt::solver
