// A run's store (run.sqlite) damaged after it was written: every row carries
// a checksum, a resume runs SQLite's quick_check, and a damaged store is
// refused with one line naming it - never taken into another front. And a
// complete run's store compacted for keeping.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_fixture.hpp"

namespace rdopt::testing::cli {
namespace {

// A run.sqlite damaged after it was written (a bit flipped anywhere in the
// file, 16 seeded places per method) is refused by --resume with one line
// naming it, or - a flip in unused space - resumes to exactly the front of
// the undamaged store; never to another front, never with another message.
void resume_after_bit_flips(const std::string& name, const std::string& args, const std::string& larger) {
  const fs::path run = scratch(name + "-flips"), copy = scratch(name + "-flipped"), clean = scratch(name + "-clean");
  fs::remove_all(run);
  ASSERT_EQ(run_rdopt(args + " --out " + run.string()).code, 0);
  fs::remove_all(clean);
  fs::copy(run, clean, fs::copy_options::recursive);
  ASSERT_EQ(run_rdopt("solve --resume " + clean.string() + " " + larger).code, 0);
  const std::string expected = designs_of(clean / "front.json");
  const std::string bytes = slurp(run / "run.sqlite");
  ASSERT_GT(bytes.size(), 4096u);
  std::uint64_t state = 0x5eed;
  int refused = 0;
  for (int k = 0; k < 16; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const std::size_t at = static_cast<std::size_t>((state >> 17) % bytes.size());
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ (1 << ((state >> 11) % 8)));
    fs::remove_all(copy);
    fs::copy(run, copy, fs::copy_options::recursive);
    std::ofstream(copy / "run.sqlite", std::ios::binary | std::ios::trunc) << damaged;
    const CommandRun r = run_rdopt("solve --resume " + copy.string() + " " + larger);
    if (r.code == 0) {
      EXPECT_EQ(designs_of(copy / "front.json"), expected) << "byte " << at << ": resumed to another front";
      continue;
    }
    ++refused;
    EXPECT_EQ(r.code, 2) << "byte " << at << ": " << r.err;
    EXPECT_EQ(r.err.find("rdopt: error:"), r.err.rfind("rdopt: error:")) << "byte " << at << ": " << r.err;
    EXPECT_NE(r.err.find("rdopt: error: " + (copy / "run.sqlite").string() + " is damaged: "), std::string::npos)
        << "byte " << at << ": " << r.err;
  }
  EXPECT_GT(refused, 0) << "no flip was caught: the test tells nothing";
  std::printf("%s: %d of 16 flips refused, the others resumed to the same front\n", name.c_str(), refused);
  fs::remove_all(copy);
  fs::remove_all(clean);
}

TEST(Store, ADamagedHybridStoreIsRefusedOrResumesToTheSameFront) {
  resume_after_bit_flips("hybrid", "solve --problem problems/arm.yaml --structures 30 --workers 2 --seed 4",
                         "--structures 31");
}

TEST(Store, ADamagedBlackboxStoreIsRefusedOrResumesToTheSameFront) {
  resume_after_bit_flips("blackbox", "solve --method blackbox --problem problems/arm.yaml --trials 400 --seed 4",
                         "--trials 450");
}

// rdopt compact drops a complete run's stored evaluations: every result file
// and every reader of them (show, export, verify) is as before, the store is
// smaller, and a larger budget is refused instead of replaying nothing.
TEST(Store, ACompactedRunKeepsEveryResultAndIsNotExtended) {
  const fs::path run = scratch("compacted");
  fs::remove_all(run);
  ASSERT_EQ(
      run_rdopt("solve --problem problems/arm.yaml --seed 2 --workers 2 --structures 8 --out " + run.string()).code, 0);
  const std::string front = slurp(run / "front.json"), report = slurp(run / "report.html");
  const fs::path urdf = scratch("compacted-A.urdf");
  ASSERT_EQ(run_rdopt("export " + run.string() + " --label A -o " + urdf.string()).code, 0);
  const std::string exported = slurp(urdf);
  const std::uintmax_t before = fs::file_size(run / "run.sqlite");
  const CommandRun done = run_rdopt("compact " + run.string());
  ASSERT_EQ(done.code, 0) << done.err;
  EXPECT_NE(done.out.find("stored evaluations dropped"), std::string::npos) << done.out;
  EXPECT_EQ(done.out.find(" (0 stored"), std::string::npos) << done.out;
  EXPECT_LT(fs::file_size(run / "run.sqlite"), before);
  EXPECT_EQ(slurp(run / "front.json"), front);
  EXPECT_EQ(slurp(run / "report.html"), report);
  ASSERT_EQ(run_rdopt("export " + run.string() + " --label A -o " + urdf.string()).code, 0);
  EXPECT_EQ(slurp(urdf), exported);
  EXPECT_EQ(run_rdopt("verify " + run.string()).code, 0);
  EXPECT_NE(run_rdopt("show " + run.string()).out.find("complete (compacted: it can no longer be extended)"),
            std::string::npos);
  const CommandRun extend = run_rdopt("solve --resume " + run.string() + " --structures 16");
  EXPECT_EQ(extend.code, 2);
  EXPECT_NE(extend.err.find("was compacted"), std::string::npos) << extend.err;
  EXPECT_EQ(slurp(run / "front.json"), front);
  const CommandRun again = run_rdopt("compact " + run.string());
  EXPECT_EQ(again.code, 0);
  EXPECT_NE(again.out.find("is compacted already"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace rdopt::testing::cli
