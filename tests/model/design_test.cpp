#include "fixtures/designs.hpp"
#include "rdopt/model/design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

TEST(Structure, ParsesSpacedCommaAndRunTogetherForms) {
  const Structure expected = {rdopt::testing::kPitch, rdopt::testing::kFixed,   rdopt::testing::kTwoAxis,
                              rdopt::testing::kFixed, rdopt::testing::kTwoAxis, rdopt::testing::kFixed};
  EXPECT_EQ(parse_structure("P F O F O F"), expected);
  EXPECT_EQ(parse_structure("P,F,O,F,O,F"), expected);
  EXPECT_EQ(parse_structure("PFOFOF"), expected);
  EXPECT_EQ(format_structure(expected), "P F O F O F");
}

TEST(Structure, RejectsUnknownLetterNamingIt) {
  try {
    parse_structure("P F X F");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'X'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(module 3 of \"P F X F\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_structure("p f o"), std::invalid_argument);  // lower case is not a type
  EXPECT_THROW(parse_structure(""), std::invalid_argument);
  EXPECT_THROW(parse_structure("   "), std::invalid_argument);
}

TEST(Module, BoundsFollowTheSpec) {
  EXPECT_DOUBLE_EQ(length_bounds(rdopt::testing::kYaw).lower, 0.01);
  EXPECT_DOUBLE_EQ(length_bounds(rdopt::testing::kFixed).lower, 0.01);
  for (ModuleType t :
       {rdopt::testing::kRoll, rdopt::testing::kPitch, rdopt::testing::kTwoAxis, rdopt::testing::kSlide}) {
    EXPECT_DOUBLE_EQ(length_bounds(t).lower, 0.1);
  }
  for (ModuleType t : rdopt::testing::all_types()) EXPECT_DOUBLE_EQ(length_bounds(t).upper, 0.5);
  EXPECT_DOUBLE_EQ((*paper())[rdopt::testing::kRoll].joint_range(0, 0.2).upper, 3 * M_PI / 4);
  EXPECT_DOUBLE_EQ((*paper())[rdopt::testing::kYaw].joint_range(0, 0.2).lower, -2 * M_PI);
  EXPECT_DOUBLE_EQ((*paper())[rdopt::testing::kSlide].joint_range(0, 0.3).upper, 0.3);
  EXPECT_DOUBLE_EQ((*paper())[rdopt::testing::kSlide].joint_range(0, 0.3).lower, 0.0);
  EXPECT_EQ(dof(rdopt::testing::kTwoAxis), 2);
  EXPECT_EQ(dof(rdopt::testing::kFixed), 0);
}

TEST(Design, RejectsWrongCountOutOfBoundsAndNonFiniteLengthsWithTheValues) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message([] { rdopt::testing::make_design("P F", {0.2}); }).find("2 modules but 1 lengths"),
            std::string::npos);
  EXPECT_NE(message([] {
              rdopt::testing::make_design("P F", {0.2, 0.1}, 6);
            }).find("problem asks for 6"),
            std::string::npos);
  const std::string low = message([] { rdopt::testing::make_design("P F", {0.05, 0.1}); });
  EXPECT_NE(low.find("0.05"), std::string::npos) << low;
  EXPECT_NE(low.find("[0.1, 0.5]"), std::string::npos) << low;
  EXPECT_NE(message([] { rdopt::testing::make_design("F", {0.6}); }).find("0.6"), std::string::npos);
  EXPECT_NE(message([] { rdopt::testing::make_design("S", {std::nan("")}); }).find("not finite"), std::string::npos);
  EXPECT_NE(
      message([] { rdopt::testing::make_design("Y", {std::numeric_limits<double>::infinity()}); }).find("not finite"),
      std::string::npos);
  EXPECT_NO_THROW(rdopt::testing::make_design("Y F", {0.01, 0.5}));  // bounds are inclusive
}

// The 16 designs the paper published (docs/spec.md), with their DOF counted by
// hand from the letters: the E_design of each, given lengths that sum to the
// published E_length = E_design - DOF, is the published value.
struct Published {
  const char* task;
  const char* label;
  const char* modules;
  int dof;  // counted by hand
  double e_design;
};
const Published kPublished[] = {
    {"ARM", "A", "P F O F O F", 5, 5.645},  {"ARM", "B", "O S P F Y F", 5, 5.448},
    {"ARM", "C", "P F R O F F", 4, 4.638},  {"ARM", "D", "R F P F Y F", 3, 3.594},
    {"ARM", "E", "F P S F F P", 3, 3.441},  {"LEG", "A", "O F F O F O", 6, 6.820},
    {"LEG", "B", "O F R P F P", 5, 5.904},  {"LEG", "C", "O S F F O F", 5, 5.531},
    {"LEG", "D", "O F F P F P", 4, 4.819},  {"LEG", "E", "P F F P F P", 3, 3.820},
    {"LEG", "F", "P S F P F F", 3, 3.531},  {"WIDE", "A", "Y P F P P S", 5, 5.452},
    {"WIDE", "B", "Y P S P F P", 5, 5.448}, {"WIDE", "C", "Y P F F P S", 4, 4.440},
    {"WIDE", "D", "Y P S P F F", 4, 4.391}, {"WIDE", "E", "Y P F F S F", 3, 3.358},
};

TEST(Design, EDesignOfEveryPublishedDesignEqualsThePublishedValue) {
  for (const Published& p : kPublished) {
    SCOPED_TRACE(std::string(p.task) + " " + p.label);
    const Structure types = parse_structure(p.modules);
    ASSERT_EQ(types.size(), 6u);
    EXPECT_EQ(joint_count(types), p.dof);
    // Spread E_length over the modules: start at each lower bound and fill the
    // remaining capacity proportionally.
    const double e_length = p.e_design - p.dof;
    double lower = 0, capacity = 0;
    for (ModuleType t : types) {
      lower += length_bounds(t).lower;
      capacity += length_bounds(t).upper - length_bounds(t).lower;
    }
    ASSERT_GE(e_length, lower);
    const double fraction = (e_length - lower) / capacity;
    std::vector<double> lengths;
    for (ModuleType t : types) {
      const Interval b = length_bounds(t);
      lengths.push_back(b.lower + fraction * (b.upper - b.lower));
    }
    const Design d = rdopt::testing::make_design(p.modules, lengths, 6);
    EXPECT_NEAR(total_length(d), e_length, 1e-12);
    EXPECT_NEAR(e_design(*paper(), d), p.e_design, 1e-12);
  }
}

}  // namespace
}  // namespace rdopt::model
