#include "rdopt/solver/parallel/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace rdopt::solver {

namespace {

// What a transfer came to: done, the other end closed (or an error), or the
// deadline passed with the other end not reading or writing (a hung worker).
enum class Io { kDone, kClosed, kTimedOut };

// Waits until fd is ready for `events` or the deadline passes.
bool wait_for(int fd, short events, std::optional<Clock::time_point> until) {
  while (true) {
    int timeout = -1;
    if (until) {
      const double ms = std::chrono::duration<double, std::milli>(*until - Clock::now()).count();
      if (ms <= 0) return false;
      timeout = ms > 3.6e6 ? 3600000 : static_cast<int>(std::ceil(ms));
    }
    pollfd p{fd, events, 0};
    const int r = ::poll(&p, 1, timeout);
    if (r > 0) return true;
    if (r < 0 && errno != EINTR) return true;  // let the transfer report the error
  }
}

// Moves n bytes through fd (write or read), waiting when a non-blocking fd
// would block, until the deadline (none: as long as it takes).
template <bool kWrite>
Io transfer(int fd, void* data, std::size_t n, std::optional<Clock::time_point> until) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = kWrite ? ::write(fd, p, n) : ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (!wait_for(fd, kWrite ? POLLOUT : POLLIN, until)) return Io::kTimedOut;
      continue;
    }
    if (k <= 0) return Io::kClosed;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return Io::kDone;
}

// A message: its size (8 bytes) and its bytes. Status byte first on replies.
Io send(int fd, const std::string& msg, std::optional<Clock::time_point> until = std::nullopt) {
  std::uint64_t n = msg.size();
  const Io head = transfer<true>(fd, &n, sizeof n, until);
  return head != Io::kDone ? head : transfer<true>(fd, const_cast<char*>(msg.data()), msg.size(), until);
}

Io receive(int fd, std::string& msg, std::optional<Clock::time_point> until = std::nullopt) {
  std::uint64_t n = 0;
  const Io head = transfer<false>(fd, &n, sizeof n, until);
  if (head != Io::kDone) return head;
  msg.resize(n);
  return transfer<false>(fd, msg.data(), n, until);
}

}  // namespace

ProcessPool::ProcessPool(int workers, Work work, double silence_limit_s)
    : workers_(std::max(1, workers)), silence_limit_s_(silence_limit_s), work_(std::move(work)) {
  if (workers_ < 2) return;
  const pid_t parent = ::getpid();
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
      // The worker dies with its parent (at once, not at its next read).
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(0);
      // The worker: close what belongs to the parent and the other workers.
      ::close(down[1]);
      ::close(up[0]);
      for (const Worker& other : children_) {
        ::close(other.to_child);
        ::close(other.from_child);
      }
      std::string job;
      while (receive(down[0], job) == Io::kDone) {
        std::string reply;
        try {
          reply = std::string(1, '\1') + work_(job);
        } catch (const std::exception& e) {
          reply = std::string(1, '\0') + e.what();
        }
        if (send(up[1], reply) != Io::kDone) break;
      }
      ::_exit(0);
    }
    ::close(down[0]);
    ::close(up[1]);
    // The parent's ends do not block: a worker that stops reading or writing is seen.
    ::fcntl(down[1], F_SETFL, ::fcntl(down[1], F_GETFL) | O_NONBLOCK);
    ::fcntl(up[0], F_SETFL, ::fcntl(up[0], F_GETFL) | O_NONBLOCK);
    children_.push_back({pid, down[1], up[0]});
  }
  carried_.resize(children_.size());
}

ProcessPool::~ProcessPool() { release(); }

void ProcessPool::kill_all() {
  for (Worker& w : children_) ::kill(w.pid, SIGKILL);
  release();
}

void ProcessPool::release() {
  // A spare still running is not waited for.
  for (std::size_t w = 0; w < children_.size() && w < carried_.size(); ++w) {
    if (carried_[w]) ::kill(children_[w].pid, SIGKILL);
  }
  carried_.assign(carried_.size(), std::nullopt);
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

std::vector<std::string> ProcessPool::run_here(const std::vector<std::string>& jobs, const OnReply& on_reply,
                                               std::size_t required) {
  std::vector<std::string> results(jobs.size());
  for (std::size_t i = 0; i < std::min(required, jobs.size()); ++i) {  // one worker never waits: no spares
    const Clock::time_point start = Clock::now();
    results[i] = work_(jobs[i]);
    count_job(std::chrono::duration<double>(Clock::now() - start).count());
    if (on_reply) on_reply(i, results[i]);
  }
  return results;
}

WorkerHung ProcessPool::hung_worker(std::size_t w) {
  const std::string what = "a worker (process " + std::to_string(children_[w].pid) + ") was silent for " +
                           std::to_string(static_cast<long long>(silence_limit_s_)) + " s on one job; killed it";
  kill_all();
  return WorkerHung(what);
}

std::vector<std::string> ProcessPool::run(const std::vector<std::string>& jobs,
                                          std::optional<Clock::time_point> stop_at, const OnReply& on_reply,
                                          std::size_t required) {
  if (workers_ < 2) return run_here(jobs, on_reply, required);
  required = std::min(required, jobs.size());
  std::vector<std::string> results(jobs.size());
  if (children_.empty()) throw std::runtime_error("ProcessPool: its workers were killed");
  WorkerSlots slots(jobs, carried_);
  const auto silence = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(silence_limit_s_));
  // A transfer waits until the worker's silence limit or the stop time,
  // whichever is first (a stopped worker's pipe fills up on a large job).
  auto until = [&](Clock::time_point limit) { return stop_at ? std::min(limit, *stop_at) : limit; };
  auto timed_out = [&](std::size_t w) {
    if (stop_at && Clock::now() >= *stop_at) throw stopped();
    throw hung_worker(w);
  };
  auto dispatch = [&](std::size_t w) {
    const std::optional<std::size_t> next = slots.start_next(w);
    if (!next) return;
    const Io sent = send(children_[w].to_child, jobs[*next], until(slots.since(w) + silence));
    if (sent == Io::kTimedOut) timed_out(w);
    if (sent == Io::kClosed) throw std::runtime_error("ProcessPool: a worker died");
  };
  for (std::size_t w = 0; w < children_.size(); ++w) {
    if (!slots.busy(w)) dispatch(w);
  }
  std::string error;
  for (std::size_t required_done = 0; required_done < required;) {
    for (const std::size_t w : wait_for_replies(slots, stop_at)) {
      std::string reply;
      const Io got = receive(children_[w].from_child, reply, until(Clock::now() + silence));
      if (got == Io::kTimedOut) timed_out(w);
      if (got == Io::kClosed || reply.empty()) throw std::runtime_error("ProcessPool: a worker died");
      count_job(std::chrono::duration<double>(Clock::now() - slots.since(w)).count());
      const bool ok = reply[0] == '\1';
      if (slots.late(w)) {
        if (ok) late_spares_.emplace_back(*slots.finish(w), reply.substr(1));
      } else {
        const std::size_t job = slots.job(w);
        (void)slots.finish(w);
        results[job] = reply.substr(1);
        if (!ok && job < required && error.empty()) error = results[job];
        if (!ok && job >= required) results[job].clear();
        if (ok && on_reply) on_reply(job, results[job]);
        required_done += job < required;
      }
      dispatch(w);
    }
  }
  // Every free worker takes a spare; what still runs goes on, and the next run takes it back.
  for (std::size_t w = 0; w < children_.size(); ++w) {
    if (!slots.busy(w)) dispatch(w);
  }
  slots.carry_out(carried_);
  if (!error.empty()) throw std::runtime_error("worker: " + error);
  return results;
}

std::vector<std::size_t> ProcessPool::wait_for_replies(const WorkerSlots& slots,
                                                       std::optional<Clock::time_point> stop_at) {
  const auto silence = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(silence_limit_s_));
  while (true) {
    // Wait at most until the stop time or the first worker's silence limit.
    const Clock::time_point now = Clock::now();
    if (stop_at && now >= *stop_at) throw stopped();
    Clock::time_point wake = stop_at.value_or(now + std::chrono::hours(1));
    for (std::size_t w = 0; w < children_.size(); ++w) {
      if (!slots.busy(w)) continue;
      if (now - slots.since(w) >= silence) throw hung_worker(w);
      wake = std::min(wake, slots.since(w) + silence);
    }
    const double wait_ms = std::chrono::duration<double, std::milli>(wake - now).count();
    const int timeout = static_cast<int>(std::ceil(std::clamp(wait_ms, 0.0, 3.6e6)));
    std::vector<pollfd> fds;
    for (std::size_t w = 0; w < children_.size(); ++w) {
      fds.push_back({children_[w].from_child, static_cast<short>(slots.busy(w) ? POLLIN : 0), 0});
    }
    const Clock::time_point waiting = Clock::now();
    const int polled = ::poll(fds.data(), fds.size(), timeout);
    usage_.wait_s += std::chrono::duration<double>(Clock::now() - waiting).count();
    if (polled < 0 && errno != EINTR) throw std::runtime_error("ProcessPool: poll failed");
    std::vector<std::size_t> ready;
    for (std::size_t w = 0; polled > 0 && w < children_.size(); ++w) {
      if (slots.busy(w) && (fds[w].revents & (POLLIN | POLLHUP | POLLERR)) != 0) ready.push_back(w);
    }
    if (!ready.empty()) return ready;
  }
}

PoolStopped ProcessPool::stopped() {
  kill_all();
  return PoolStopped("ProcessPool: stopped at its stop time");
}

}  // namespace rdopt::solver
