#include "fixtures/paper_space.hpp"
#include "solver/front/result.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

// Found by fuzz_result: a number JSON cannot hold (1e999) made the parser
// throw a type the reader did not turn into its error (std::terminate).
TEST(RunResultFromJson, RefusesANumberOutOfRangeWithItsOwnError) {
  const std::string text =
      R"({"problem": "arm", "method": "m", "reference_point": [6, 8], "hypervolume": 1e999, "designs": []})";
  try {
    (void)run_result_from_json(text, rdopt::testing::paper());
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)run_result_from_json(R"({"problem": "arm", "designs": [{"e_task": 1e400}]})", rdopt::testing::paper()),
               std::invalid_argument);
}

}  // namespace
}  // namespace rdopt::solver
