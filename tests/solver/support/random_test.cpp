#include "rdopt/solver/support/random.hpp"

#include <gtest/gtest.h>

namespace rdopt::solver {
namespace {

// Seeds are derived from strings with a hash every library computes alike:
// 64-bit FNV-1a, checked on its published test vectors.
TEST(StableHash, IsFnv1aOnItsPublishedTestVectors) {
  EXPECT_EQ(stable_hash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(stable_hash("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(stable_hash("foobar"), 0x85944171f73967e8ULL);
  static_assert(stable_hash("a") == 0xaf63dc4c8601ec8cULL);  // usable at compile time
}

// The random numbers are splitmix64's: its first outputs from state 0.
TEST(Rng, IsSplitMix64) {
  Rng r(0);
  EXPECT_EQ(r.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(r.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(r.next(), 0x06c45d188009454fULL);
  Rng u(42);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
  }
}

}  // namespace
}  // namespace rdopt::solver
