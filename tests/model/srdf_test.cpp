// The SRDF read with TinyXML against the URDF of the same chain (read with
// urdfdom): its group is the URDF's chain, each group state sets every moving
// joint of the URDF to the state's value, within the joint's limits, and the
// collision pairs it disables name the URDF's links.
#include <gtest/gtest.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <set>

#include "rdopt/model/urdf.hpp"
#include "fixtures/catalogs.hpp"
#include "fixtures/designs.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

TEST(Srdf, GroupStatesSetTheUrdfsJointsToTheStates) {
  std::mt19937_64 rng(29);
  for (int trial = 0; trial < 20; ++trial) {
    const Chain chain = trial < 10 ? paper_chain(random_design(rng, parse_structure("O S P F Y R")), random_pose(rng))
                                   : random_catalog_chain(rng, random_catalog(rng, 4), 5, ChainAxis::kMinusZ);
    std::vector<NamedState> states;
    for (int k = 0; k < 4; ++k) states.push_back({"target_" + std::to_string(k + 1), random_q(rng, chain)});
    ExportOptions o;
    o.robot_name = "r&d";
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(to_urdf(chain, o));
    ASSERT_TRUE(model);
    std::vector<std::string> moving;  // the URDF's moving joints, root to tip
    for (urdf::LinkConstSharedPtr link = model->getRoot(); !link->child_joints.empty();
         link = model->getLink(link->child_joints.front()->child_link_name)) {
      if (link->child_joints.front()->type != urdf::Joint::FIXED) moving.push_back(link->child_joints.front()->name);
    }

    TiXmlDocument doc;
    doc.Parse(to_srdf(chain, states, o).c_str());
    ASSERT_FALSE(doc.Error()) << doc.ErrorDesc();
    const TiXmlElement* robot = doc.FirstChildElement("robot");
    ASSERT_TRUE(robot);
    EXPECT_STREQ(robot->Attribute("name"), "r&d");
    const TiXmlElement* group = robot->FirstChildElement("group");
    ASSERT_TRUE(group);
    const TiXmlElement* c = group->FirstChildElement("chain");
    ASSERT_TRUE(c);
    EXPECT_TRUE(model->getLink(c->Attribute("base_link")));
    EXPECT_EQ(std::string(c->Attribute("tip_link")), "ee_link");
    int k = 0;
    for (const TiXmlElement* s = robot->FirstChildElement("group_state"); s;
         s = s->NextSiblingElement("group_state"), ++k) {
      ASSERT_LT(k, 4);
      EXPECT_EQ(s->Attribute("name"), states[k].name);
      EXPECT_STREQ(s->Attribute("group"), group->Attribute("name"));
      std::vector<std::string> names;
      for (const TiXmlElement* j = s->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
        const std::string name = j->Attribute("name");
        const int i = static_cast<int>(names.size());
        names.push_back(name);
        const double value = std::stod(j->Attribute("value"));
        ASSERT_LT(i, chain.num_joints());
        EXPECT_EQ(value, states[k].q[i]);  // shortest round-trip text: the same double
        const auto joint = model->getJoint(name);
        ASSERT_TRUE(joint) << name;
        EXPECT_GE(value, joint->limits->lower - 1e-12);
        EXPECT_LE(value, joint->limits->upper + 1e-12);
      }
      EXPECT_EQ(names, moving);
    }
    EXPECT_EQ(k, 4);
    int pairs = 0;
    for (const TiXmlElement* d = robot->FirstChildElement("disable_collisions"); d;
         d = d->NextSiblingElement("disable_collisions"), ++pairs) {
      const auto a = model->getLink(d->Attribute("link1")), b = model->getLink(d->Attribute("link2"));
      ASSERT_TRUE(a && b);
      EXPECT_TRUE(a->collision && b->collision) << "only links that can collide";
    }
    EXPECT_GT(pairs, 0);
  }
}

// An O module's housing touches its proximal and distal links: both pairs are
// disabled, and the proximal and distal links, which meet in the housing, too.
TEST(Srdf, LinksThatTouchThroughAJointHousingAreDisabled) {
  const Chain chain(paper(), testing::make_design("O F", {0.2, 0.1}));
  TiXmlDocument doc;
  doc.Parse(to_srdf(chain, {}).c_str());
  std::set<std::pair<std::string, std::string>> pairs;
  for (const TiXmlElement* d = doc.FirstChildElement("robot")->FirstChildElement("disable_collisions"); d;
       d = d->NextSiblingElement("disable_collisions")) {
    pairs.insert({d->Attribute("link1"), d->Attribute("link2")});
  }
  const std::set<std::pair<std::string, std::string>> expected = {
      {"m1_proximal", "m1_cross"}, {"m1_proximal", "m1_distal"}, {"m1_cross", "m1_distal"}, {"m1_distal", "m2_link"}};
  EXPECT_EQ(pairs, expected);
}

}  // namespace
}  // namespace rdopt::model
