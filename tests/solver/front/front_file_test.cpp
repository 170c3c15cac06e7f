#include "fixtures/paper_space.hpp"
#include "rdopt/solver/types/result.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/solver/front/front_file.hpp"
#include "rdopt/solver/inner/evaluate.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include <nlohmann/json.hpp>
#include <numbers>

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

// A design of a problem with loads carries, per joint, its largest torque,
// the target where it occurs, its effort and its load, and the design's
// largest load: the pitch at 30 degrees holds 2.4525 sin 30 N m.
TEST(FrontJson, ADesignOfAProblemWithLoadsCarriesItsJointsLoads) {
  const problems::Problem p = testing::pitch_payload_problem(2.0);
  RunResult run = run_result_of(p, "hybrid", 1);
  run.designs = {recompute(p, {{model::ModuleType{0}}, {0.4}}, {Eigen::VectorXd::Constant(1, std::numbers::pi / 6)})};
  const nlohmann::json j = nlohmann::json::parse(to_json(run));
  const nlohmann::json& d = j["designs"][0];
  ASSERT_EQ(d["loads"].size(), 1u);
  EXPECT_NEAR(d["loads"][0]["torque"].get<double>(), -2.4525 * 0.5, 1e-12);
  EXPECT_EQ(d["loads"][0]["target"], 0);
  EXPECT_EQ(d["loads"][0]["effort"], 2.0);
  EXPECT_NEAR(d["max_load"].get<double>(), 2.4525 * 0.5 / 2.0, 1e-12);
  // Without loads, no such fields (the paper's fronts are unchanged).
  RunResult plain = run_result_of(testing::shipped_problem("arm"), "hybrid", 1);
  plain.designs = {recompute(testing::shipped_problem("arm"),
                             testing::make_design("F F F F F F", std::vector<double>(6, 0.05)),
                             std::vector<Eigen::VectorXd>(7))};
  EXPECT_FALSE(nlohmann::json::parse(to_json(plain))["designs"][0].contains("loads"));
}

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
  EXPECT_THROW(
      (void)run_result_from_json(R"({"problem": "arm", "designs": [{"e_task": 1e400}]})", rdopt::testing::paper()),
      std::invalid_argument);
}

// A front's per-target values in a targets file read back to the bit, as the
// inline JSON does (errors and joint vectors; the position and angle errors,
// not stored, as NaN); a file of another size or content, or none, is refused.
TEST(RunResultFromJson, ATargetsFileReadsBackAsTheInlineFront) {
  const problems::Problem& arm = rdopt::testing::shipped_problem("arm");
  RunResult run;
  run.catalog = arm.catalog;
  run.problem = "arm";
  run.method = "test";
  for (const char* modules : {"P F O F O F", "F F F F F F", "R S Y P O F"}) {
    DesignResult d;
    d.design = model::make_design(*arm.catalog, modules, std::vector<double>(6, 0.15));
    const int J = arm.catalog->joint_count(d.design.types);
    for (std::size_t t = 0; t < arm.targets.size(); ++t) {
      d.targets.push_back(
          {Eigen::VectorXd::LinSpaced(J, -1.0 / (t + 3), 1.0 / 7), 0.1 / (t + 1), 0.05, 0.02, std::nullopt});
    }
    d.e_task = 1.5;
    d.e_design = 4.2;
    run.designs.push_back(d);
  }
  TargetsFile file{"front.targets.f64", {}};
  const std::string text = to_json(run, &file);
  EXPECT_EQ(text.find("\"q\""), std::string::npos);  // no joint vector in the JSON
  std::size_t values = 0;
  for (const auto& d : run.designs) values += d.targets.size() * (1 + d.targets[0].q.size());
  EXPECT_EQ(file.bytes.size(), 8 * values);
  const auto reader = [&](const std::string& name) {
    EXPECT_EQ(name, "front.targets.f64");
    return file.bytes;
  };
  const RunResult back = run_result_from_json(text, arm.catalog, reader);
  const RunResult inline_back = run_result_from_json(to_json(run), arm.catalog);
  ASSERT_EQ(back.designs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(back.designs[i].targets.size(), arm.targets.size());
    for (std::size_t t = 0; t < arm.targets.size(); ++t) {
      EXPECT_EQ(back.designs[i].targets[t].q, inline_back.designs[i].targets[t].q);
      EXPECT_EQ(back.designs[i].targets[t].error, inline_back.designs[i].targets[t].error);
      EXPECT_TRUE(std::isnan(back.designs[i].targets[t].position_error));
    }
  }
  EXPECT_THROW((void)run_result_from_json(text, arm.catalog), std::invalid_argument);  // no reader
  std::string flipped = file.bytes;
  flipped[17] = static_cast<char>(flipped[17] ^ 4);
  EXPECT_THROW((void)run_result_from_json(text, arm.catalog, [&](const std::string&) { return flipped; }),
               std::invalid_argument);
  EXPECT_THROW((void)run_result_from_json(text, arm.catalog, [&](const std::string&) { return file.bytes.substr(8); }),
               std::invalid_argument);
}

}  // namespace
}  // namespace rdopt::solver
