#include "rdopt/solver/parallel/byte_codec.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "rdopt/solver/parallel/jobs.hpp"

namespace rdopt::solver {
namespace {

TEST(ByteCodec, RoundTripsAndRejectsTruncatedRecords) {
  ByteWriter w;
  w.i64(-7);
  w.str("P F O");
  const double v[] = {1.5, -2.25};
  w.f64s(v, 2);
  ByteReader r(w.bytes());
  EXPECT_EQ(r.i64(), -7);
  EXPECT_EQ(r.str(), "P F O");
  EXPECT_EQ(r.f64s(), (std::vector<double>{1.5, -2.25}));
  const std::string cut = w.bytes().substr(0, 12);
  ByteReader bad(cut);
  bad.i64();
  EXPECT_THROW(bad.str(), std::runtime_error);
}

// A struct of every built-in kind, with its field list.
enum class Colour { kRed = 3, kBlue = 7 };
struct Everything {
  bool flag = false;
  int i = 0;
  std::uint64_t u = 0;
  Colour colour = Colour::kRed;
  double x = 0;
  std::string text;
  std::optional<double> maybe;
  std::optional<int> none;
  std::chrono::duration<double> seconds{0};
  std::chrono::nanoseconds nanos{0};
  std::chrono::steady_clock::time_point when;
  std::vector<std::vector<double>> nested;
  std::pair<int, std::string> both;
  Eigen::VectorXd q;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, Everything>
void fields(V& v, T& e) {
  v(e.flag, e.i, e.u, e.colour, e.x, e.text, e.maybe, e.none, e.seconds, e.nanos, e.when, e.nested, e.both, e.q);
}

TEST(ByteCodec, EveryBuiltInKindRoundTrips) {
  Everything e;
  e.flag = true;
  e.i = -42;
  e.u = std::numeric_limits<std::uint64_t>::max();
  e.colour = Colour::kBlue;
  e.x = -0.1;
  e.text = std::string("a\0b", 3);
  e.maybe = 2.5;
  e.seconds = std::chrono::duration<double>(0.125);
  e.nanos = std::chrono::nanoseconds(-123456789);
  e.when = std::chrono::steady_clock::now();
  e.nested = {{}, {1.0, 2.0}, {-3.0}};
  e.both = {5, "five"};
  e.q = Eigen::Vector3d(1, -2, 3);
  const std::string bytes = encode_record(e);
  const Everything back = decode_record<Everything>(bytes);
  EXPECT_EQ(back.flag, e.flag);
  EXPECT_EQ(back.i, e.i);
  EXPECT_EQ(back.u, e.u);
  EXPECT_EQ(back.colour, e.colour);
  EXPECT_EQ(back.x, e.x);
  EXPECT_EQ(back.text, e.text);
  EXPECT_EQ(back.maybe, e.maybe);
  EXPECT_FALSE(back.none.has_value());
  EXPECT_EQ(back.seconds, e.seconds);
  EXPECT_EQ(back.nanos, e.nanos);
  EXPECT_EQ(back.when, e.when);
  EXPECT_EQ(back.nested, e.nested);
  EXPECT_EQ(back.both, e.both);
  EXPECT_EQ(back.q, e.q);
  EXPECT_EQ(encode_record(back), bytes);
  FieldCount count;
  fields(count, e);
  EXPECT_EQ(count.n, member_count<Everything>());
  // Truncated, too long, or a count the rest cannot hold: an error, not a crash.
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    EXPECT_THROW(decode_record<Everything>(bytes.substr(0, cut)), std::runtime_error) << cut;
  }
  EXPECT_THROW(decode_record<Everything>(bytes + "x"), std::runtime_error);
  ByteWriter huge;
  huge.i64(std::numeric_limits<long long>::max());
  EXPECT_THROW(decode_record<std::vector<double>>(huge.bytes()), std::runtime_error);
  ByteWriter negative;
  negative.i64(-1);
  EXPECT_THROW(decode_record<std::string>(negative.bytes()), std::runtime_error);
}

// A field list that leaves a member out fails here: every struct that crosses
// a process boundary or enters a store names all its members.
TEST(ByteCodec, EveryFieldListNamesEveryMember) {
  auto listed = [](const auto& x) {
    FieldCount count;
    fields(count, x);
    return count.n;
  };
  EXPECT_EQ(listed(IkOptions{}), member_count<IkOptions>());
  EXPECT_EQ(listed(StructureSolveOptions{}), member_count<StructureSolveOptions>());
  EXPECT_EQ(listed(StructureSolveSummary{}), member_count<StructureSolveSummary>());
  EXPECT_EQ(listed(Solution{}), member_count<Solution>());
  EXPECT_EQ(listed(StructureJob{}), member_count<StructureJob>());
  EXPECT_EQ(listed(ScreenJob{}), member_count<ScreenJob>());
  EXPECT_EQ(listed(FrontReply{}), member_count<FrontReply>());
  EXPECT_EQ(member_count<IkOptions>(), 7u);  // the counter itself counts right
}

}  // namespace
}  // namespace rdopt::solver
