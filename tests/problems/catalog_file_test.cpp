// Catalog files: the shipped paper.yaml, a problem naming a catalog and the
// types a search may use, and bad catalogs refused with "file:line: what".
#include "rdopt/problems/catalog_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures/designs.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/problems/problem.hpp"

namespace rdopt::problems {
namespace {
using namespace rdopt::testing;

const std::string kModules = std::string(RDOPT_SOURCE_DIR) + "/problems/modules/";

const char* const kGood = R"(name: two
modules:
  - name: J
    length: [0.05, 0.3]
    joint_cost: 2
    steps:
      - translate: 0.5
      - revolute: {axis: [0, 1, 0], range: [-pi/2, pi/2]}
      - offset: [0.02, 0, 0.01]
      - translate: 0.5
  - name: L
    length: 0.2
    steps:
      - rotate: {rpy: [0, 0, pi/2]}
      - translate: 1
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string load_error(const std::filesystem::path& problem) {
  try {
    (void)load_problem(problem);
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_catalog(text, "cat.yaml");
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CatalogFile, ReadsModulesStepsAndCosts) {
  const model::CatalogPtr c = parse_catalog(kGood, "cat.yaml");
  ASSERT_EQ(c->size(), 2);
  const model::ModuleSpec& j = (*c)[*c->find("J")];
  EXPECT_EQ(j.dof(), 1);
  EXPECT_EQ(j.joint_cost, 2.0);
  EXPECT_EQ(j.length_cost, 1.0);
  EXPECT_EQ(j.steps.size(), 4u);
  EXPECT_EQ(j.steps[2].vector, Eigen::Vector3d(0.02, 0, 0.01));
  EXPECT_EQ(j.joint_range(0, 0.1).upper, M_PI / 2);
  const model::ModuleSpec& l = (*c)[*c->find("L")];
  EXPECT_EQ(l.length.lower, 0.2);
  EXPECT_EQ(l.length.upper, 0.2);  // a fixed length
  EXPECT_LT((l.steps[0].rotation - Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))).norm(),
            1e-15);
}

TEST(CatalogFile, AJointStepsEffortIsItsLimitAndAbsentIsUnlimited) {
  const model::CatalogPtr c =
      parse_catalog(replace(kGood, "range: [-pi/2, pi/2]}", "range: [-pi/2, pi/2], effort: 4.1}"), "cat.yaml");
  const model::ModuleSpec& j = (*c)[*c->find("J")];
  EXPECT_EQ(j.steps[static_cast<std::size_t>(j.joint_steps()[0])].effort, 4.1);
  EXPECT_FALSE(j.steps[0].effort.has_value());  // a translate has none
  EXPECT_FALSE(parse_catalog(kGood, "cat.yaml")->operator[](*c->find("J")).steps[1].effort.has_value());
}

// A module's link_com: one fraction per link (J: a joint, two links);
// absent, the even spread (an empty list).
TEST(CatalogFile, AModulesLinkComPlacesEachLinksCentreOfMass) {
  const model::CatalogPtr c =
      parse_catalog(replace(kGood, "    joint_cost: 2", "    joint_cost: 2\n    link_com: [0.8, 0.25]"), "cat.yaml");
  EXPECT_EQ((*c)[*c->find("J")].link_com, (std::vector<double>{0.8, 0.25}));
  EXPECT_TRUE(parse_catalog(kGood, "cat.yaml")->operator[](*c->find("J")).link_com.empty());
}

// A module's radius is its links' (the exported cylinders and the obstacle
// capsules, docs/spec.md "Obstacles"), a slide's rod 0.7 of it; absent, the
// default link radius, so the paper's exports are unchanged.
TEST(CatalogFile, AModulesRadiusIsItsLinksRadius) {
  const model::CatalogPtr c =
      parse_catalog(replace(kGood, "    joint_cost: 2", "    joint_cost: 2\n    radius: 0.03"), "cat.yaml");
  EXPECT_EQ((*c)[*c->find("J")].radius, 0.03);
  EXPECT_FALSE((*c)[*c->find("L")].radius.has_value());
  const model::Chain chain(c, model::Design{{*c->find("J"), *c->find("L")}, {0.2, 0.2}}, Eigen::Isometry3d::Identity(),
                           model::ChainAxis::kPlusZ);
  const model::RobotModel robot = model::robot_model(chain);
  int radii = 0;
  for (const model::RobotBody& b : robot.bodies) {
    if (b.shape == model::RobotBody::Shape::kNone) continue;
    EXPECT_EQ(b.radius, b.module == 0 ? 0.03 : model::RobotOptions{}.link_radius) << b.name;
    ++radii;
  }
  EXPECT_EQ(radii, 3);  // J's two links, L's one
}

TEST(CatalogFile, ThePaperCatalogOnDiskIsTheDefault) {
  const model::CatalogPtr file = load_catalog(kModules + "paper.yaml");
  const model::Catalog& embedded = *paper_catalog();
  ASSERT_EQ(file->size(), embedded.size());
  for (model::ModuleType t : embedded.types()) {
    const model::ModuleSpec &a = (*file)[t], &b = embedded[t];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.length.lower, b.length.lower);
    EXPECT_EQ(a.length.upper, b.length.upper);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i) EXPECT_EQ(a.steps[i].range.upper, b.steps[i].range.upper);
  }
  const Problem arm = load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  EXPECT_EQ(arm.catalog, paper_catalog());
  EXPECT_EQ(arm.types, paper_catalog()->types());
}

TEST(CatalogFile, AProblemNamesItsCatalogRelativeToItselfAndRestrictsTypes) {
  const auto dir = std::filesystem::temp_directory_path() / ("rdopt-catalog-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "modules");
  std::ofstream(dir / "modules" / "two.yaml") << kGood;
  std::ofstream(dir / "task.yaml") << "chain_axis: +z\nmodules: 2\ncatalog: modules/two.yaml\ntypes: [L]\n"
                                      "targets:\n  - position: [0, 0, 0.4]\n    rpy: [0, 0, 0]\n";
  const Problem p = load_problem(dir / "task.yaml");
  EXPECT_EQ(p.catalog->names(), "J L");
  ASSERT_EQ(p.types.size(), 1u);
  EXPECT_EQ(p.catalog->format(p.types), "L");
  std::ofstream(dir / "bad.yaml") << "chain_axis: +z\nmodules: 2\ncatalog: modules/two.yaml\ntypes: [L, Q]\n"
                                     "targets:\n  - position: [0, 0, 0.4]\n    rpy: [0, 0, 0]\n";
  EXPECT_EQ(load_error(dir / "bad.yaml").rfind((dir / "bad.yaml").string() + ":4: unknown module type 'Q' in types", 0),
            0u)
      << load_error(dir / "bad.yaml");
  std::ofstream(dir / "gone.yaml") << "chain_axis: +z\nmodules: 2\ncatalog: modules/none.yaml\n"
                                      "targets:\n  - position: [0, 0, 0.4]\n    rpy: [0, 0, 0]\n";
  // A missing catalog is reported at the line of the problem that names it.
  EXPECT_EQ(load_error(dir / "gone.yaml"), (dir / "gone.yaml").string() + ":3: catalog " +
                                               (dir / "modules" / "none.yaml").string() +
                                               ": cannot open the catalog file: No such file or directory");
  std::filesystem::remove_all(dir);
}

TEST(CatalogFile, RejectsBadCatalogsWithFileLineAndReason) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {replace(kGood, "      - translate: 0.5\n      - revolute", "      - twist: 0.5\n      - revolute"),
       "cat.yaml:7: module 'J' step 1: unknown step 'twist'"},
      {replace(kGood, "axis: [0, 1, 0]", "axis: [0, 0, 0]"), "cat.yaml:8: module 'J' step 2: the joint axis is zero"},
      {replace(kGood, "range: [-pi/2, pi/2]", "range: [1, -1]"),
       "cat.yaml:8: module 'J' step 2: the range's lower end is above its upper end"},
      {replace(kGood, "range: [-pi/2, pi/2]", "range: [0.3, 0.3]"),
       "cat.yaml:8: module 'J' step 2: the range is a single value"},
      {replace(kGood, "length: [0.05, 0.3]", "length: [0, 0.3]"),
       "cat.yaml:4: module 'J': a length bound must be positive"},
      {replace(kGood, "    joint_cost: 2", "    joint_cost: 2\n    radius: 0"),
       "cat.yaml:6: module 'J': radius must be positive, at most 1 m"},
      {replace(kGood, "length: [0.05, 0.3]", "length: [-0.1, 0.3]"),
       "cat.yaml:4: module 'J': a length bound must be positive"},
      {replace(kGood, "length: [0.05, 0.3]", "length: [0.4, 0.3]"),
       "cat.yaml:4: module 'J': the length's lower bound is above"},
      {replace(kGood, "length: [0.05, 0.3]", "length: [0.05, .nan]"), "cat.yaml:4: module 'J' length[1] is not finite"},
      {replace(kGood, "  - name: L", "  - name: J"), "cat.yaml:11: module 'J' is defined twice"},
      {replace(kGood, "    joint_cost: 2", "    joint_cost: -2"),
       "cat.yaml:5: module 'J': joint_cost must not be negative"},
      {replace(kGood, "    joint_cost: 2", "    weight: 2"), "cat.yaml:5: unknown key 'weight' in module 1"},
      {replace(kGood, "    joint_cost: 2", "    link_com: [0.5]"),
       "cat.yaml:5: module 'J' link_com (one fraction per link) must be a list of 2 numbers"},
      {replace(kGood, "    joint_cost: 2", "    link_com: [0.5, 1.5]"),
       "cat.yaml:5: module 'J': a link_com fraction must lie in [0, 1]"},
      // A mass or cost near the largest double would write inf into an inertia or E_design.
      {replace(kGood, "    joint_cost: 2", "    mass: 1e308"), "cat.yaml:5: module 'J': mass must be at most 1e6 kg"},
      {replace(kGood, "    joint_cost: 2", "    length_cost: 2e6"),
       "cat.yaml:5: module 'J': length_cost must be at most 1e6"},
      {replace(kGood, "axis: [0, 1, 0]", "axis: [0, 1e-300, 0]"),
       "cat.yaml:8: module 'J' step 2: the joint axis is zero"},
      {replace(kGood, "      - offset: [0.02, 0, 0.01]", "      - offset: [0.02, 0]"),
       "cat.yaml:9: module 'J' step 3 offset must be a list of 3 numbers"},
      {replace(kGood, "rotate: {rpy: [0, 0, pi/2]}", "rotate: {}"),
       "cat.yaml:14: module 'L' step 1: rotate takes one of"},
      {replace(kGood, "revolute: {axis: [0, 1, 0], range: [-pi/2, pi/2]}", "revolute: {axis: [0, 1, 0]}"),
       "cat.yaml:8: missing field 'range' in module 'J' step 2 revolute"},
      {replace(kGood, "revolute: {axis: [0, 1, 0], range: [-pi/2, pi/2]}",
               "revolute: {axis: [0, 1, 0], range: [-1, 1], proportional: true}"),
       "cat.yaml:8: unknown key 'proportional' in module 'J' step 2 revolute"},
      {replace(kGood, "    steps:\n      - rotate", "    steps: []\n    _:\n      - rotate"), "cat.yaml:"},
      {replace(kGood, "  - name: L\n", "  - name: \"L M\"\n"),
       "cat.yaml:11: module 'L M': a name must not hold blanks"},
      // Loads (docs/spec.md, "Loads"): an effort is positive and finite, and a joint step's.
      {replace(kGood, "range: [-pi/2, pi/2]}", "range: [-pi/2, pi/2], effort: 0}"),
       "cat.yaml:8: module 'J' step 2: effort must be a positive number (N m;"},
      {replace(kGood, "range: [-pi/2, pi/2]}", "range: [-pi/2, pi/2], effort: -3}"),
       "cat.yaml:8: module 'J' step 2: effort must be a positive number"},
      {replace(kGood, "range: [-pi/2, pi/2]}", "range: [-pi/2, pi/2], effort: .inf}"),
       "cat.yaml:8: module 'J' step 2 effort is not finite: .inf"},
      {replace(kGood, "    length: 0.2\n", "    length: 0.2\n    effort: 4\n"),
       "cat.yaml:13: module 2: effort belongs to a joint step"},
      {replace(kGood, "      - translate: 1\n", "      - translate: {effort: 4}\n"),
       "cat.yaml:15: module 'L' step 2 translate (a fraction of L) must be a number"},
      {"modules: []\n", "cat.yaml:1: modules must be a non-empty list"},
      {"", "cat.yaml:1: empty catalog file"},
      {replace(kGood, "  - name: J", "  - nom: J"), "cat.yaml:3: unknown key 'nom' in module 1"},
      {replace(kGood,
               "name: L\n    length: 0.2\n    steps:\n      - rotate: {rpy: [0, 0, pi/2]}\n      - translate: 1\n",
               "name: L\n    length: 0.2\n    steps:\n      - rotate: {rpy: [0, 0, pi/2]}\n      - translate: 1\n    "
               "colour: blue\n"),
       "cat.yaml:16: module 'L': colour must be \"#rrggbb\""},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_EQ(e.rfind(c.expected, 0), 0u) << "got: " << e << "\nexpected: " << c.expected;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace rdopt::problems
