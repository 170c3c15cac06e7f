// The session clock of a resumed run: it stands while the session replays
// stored evaluations and runs from its first computed one.
#include "rdopt/solver/support/clock.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace rdopt::solver {
namespace {

void wait_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

TEST(SessionClock, AFreshSessionCountsFromItsStartOnTopOfTheOffset) {
  const SessionClock clock(100.0);
  wait_ms(30);
  EXPECT_GE(clock.elapsed(), 100.029);
  EXPECT_LT(clock.elapsed(), 110.0);
}

TEST(SessionClock, StandsWhileReplayingAndRunsFromTheFirstComputation) {
  SessionClock clock(50.0);
  clock.replayed();
  const double at_replay = clock.elapsed();
  wait_ms(40);
  EXPECT_EQ(clock.elapsed(), at_replay);  // the replay is not counted
  clock.replayed();
  EXPECT_EQ(clock.elapsed(), at_replay);
  const Clock::time_point resumed = Clock::now();
  clock.computing();
  wait_ms(30);
  const double live = clock.elapsed() - at_replay;
  const double since = std::chrono::duration<double>(Clock::now() - resumed).count();
  EXPECT_GE(live, 0.029);
  EXPECT_LE(live, since);  // counted from computing(): the 40 ms of replay would put it 0.04 above
  // Once something was computed, a later stored reply does not stop it.
  clock.replayed();
  const double before = clock.elapsed();
  wait_ms(20);
  EXPECT_GE(clock.elapsed(), before + 0.019);
}

}  // namespace
}  // namespace rdopt::solver
