// The clock every deadline and wall-clock budget of the library reads: the
// machine's monotonic clock, which a test may make run faster or slower (to
// show that a work budget's front does not depend on the machine's speed).
// The rate is process-wide and inherited by worker processes forked after it
// is set; time points are steady_clock's, so they can travel between them.
#pragma once

#include <atomic>
#include <chrono>

namespace rdopt::solver {

class Clock {
 public:
  using duration = std::chrono::steady_clock::duration;
  using time_point = std::chrono::steady_clock::time_point;

  /// The machine's monotonic time, elapsed time scaled by the rate since it was set.
  static time_point now() {
    const time_point real = std::chrono::steady_clock::now();
    const double r = rate_.load(std::memory_order_relaxed);
    if (r == 1.0) return real;
    const time_point origin(duration(origin_.load(std::memory_order_relaxed)));
    return origin + std::chrono::duration_cast<duration>((real - origin) * r);
  }

  /// Elapsed time runs `rate` times as fast as the machine's from now on (1:
  /// the machine's own). For tests; set it before any worker is forked.
  static void set_rate(double rate) {
    const time_point t = now();
    origin_.store(t.time_since_epoch().count(), std::memory_order_relaxed);
    rate_.store(rate, std::memory_order_relaxed);
  }

 private:
  static inline std::atomic<double> rate_{1.0};
  static inline std::atomic<duration::rep> origin_{0};
};

/// A run's elapsed wall time over its sessions: what earlier sessions spent,
/// plus this session's, except that a session which begins by replaying
/// stored evaluations does not count the replay. A resumed or extended run
/// replays its earlier work from the store before it computes anything new;
/// that work was paid for by the earlier sessions, and charging it again
/// cut timed runs short (a 600-s run extended by 2 s spent them replaying a
/// fifth of its 5,623 stored solves, and ended with a third of its front).
class SessionClock {
 public:
  explicit SessionClock(double offset_s = 0) : offset_s_(offset_s) {}

  double elapsed() const { return offset_s_ + spent_s_ + (running_ ? seconds(Clock::now() - since_) : 0.0); }
  /// An evaluation was taken from the store: until one is computed, the clock stands.
  void replayed() {
    if (computing_ || !running_) return;
    spent_s_ += seconds(Clock::now() - since_);
    running_ = false;
  }
  /// An evaluation is computed: the replay, if any, is over and the clock runs.
  void computing() {
    if (computing_) return;
    computing_ = true;
    if (!running_) since_ = Clock::now();
    running_ = true;
  }

 private:
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
  double offset_s_;
  double spent_s_ = 0;
  bool running_ = true, computing_ = false;
  Clock::time_point since_ = Clock::now();
};

}  // namespace rdopt::solver
