// The exported URDF parsed back with urdfdom: its joints' origins and axes,
// composed independently here, give rdopt's forward kinematics.
// (tests/model/mjcf_test.cpp reads it with MuJoCo as well.)
#include "rdopt/model/urdf.hpp"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/problems/mesh_file.hpp"
#include "fixtures/catalogs.hpp"
#include "fixtures/designs.hpp"

namespace rdopt::model {
namespace {
using namespace rdopt::testing;

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return X;
}

// Walks the single chain from the root link to ee_link; the moving joints take
// q in the order they are met.
struct ParsedChain {
  std::vector<urdf::JointConstSharedPtr> joints;  // every joint, root to tip
  int moving = 0;
};

ParsedChain walk(const urdf::ModelInterface& model) {
  ParsedChain out;
  urdf::LinkConstSharedPtr link = model.getRoot();
  EXPECT_EQ(link->name, "base_link");
  while (!link->child_joints.empty()) {
    EXPECT_EQ(link->child_joints.size(), 1u) << "a serial chain branches at " << link->name;
    const urdf::JointConstSharedPtr j = link->child_joints.front();
    out.joints.push_back(j);
    if (j->type != urdf::Joint::FIXED) ++out.moving;
    link = model.getLink(j->child_link_name);
  }
  EXPECT_EQ(link->name, "ee_link");
  return out;
}

Eigen::Isometry3d urdf_fk(const ParsedChain& chain, const Eigen::VectorXd& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  int k = 0;
  for (const auto& j : chain.joints) {
    X = X * to_eigen(j->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (j->type == urdf::Joint::REVOLUTE) {
      X = X * Eigen::AngleAxisd(q[k++], axis);
    } else if (j->type == urdf::Joint::PRISMATIC) {
      X = X * Eigen::Translation3d(q[k++] * axis);
    }
  }
  return X;
}

TEST(Urdf, ParsedBackFkEqualsRdoptFkForAllTypesAndBothAxes) {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<int> type(0, 5);
  for (int trial = 0; trial < 60; ++trial) {
    Structure types;
    if (trial < 12) {
      types = {rdopt::testing::all_types()[trial % 6], rdopt::testing::all_types()[(trial + 3) % 6]};  // every type
    } else {
      for (int m = 0; m < 6; ++m) types.push_back(rdopt::testing::all_types()[type(rng)]);
    }
    const ChainAxis axis = trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ;
    const Chain chain =
        rdopt::testing::paper_chain(testing::random_design(rng, types), testing::random_pose(rng), axis);
    const std::string xml = to_urdf(chain);
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    ASSERT_TRUE(model) << xml;
    const ParsedChain parsed = walk(*model);
    ASSERT_EQ(parsed.moving, chain.num_joints()) << format_structure(types);
    for (int s = 0; s < 5; ++s) {
      const Eigen::VectorXd q = testing::random_q(rng, chain);
      const Eigen::Isometry3d expected = end_effector_pose(chain, q);
      const Eigen::Isometry3d X = urdf_fk(parsed, q);
      EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-12) << format_structure(types);
      EXPECT_LT((X.linear() - expected.linear()).norm(), 1e-12) << format_structure(types);
    }
  }
}

TEST(Urdf, RandomCatalogsParsedBackFkEqualsRdoptFkWithTheirLimitsAndMasses) {
  std::mt19937_64 rng(43);
  for (int trial = 0; trial < 80; ++trial) {
    const Chain chain =
        random_catalog_chain(rng, random_catalog(rng, 4), 5, trial % 2 ? ChainAxis::kMinusZ : ChainAxis::kPlusZ);
    const std::string xml = to_urdf(chain);
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    ASSERT_TRUE(model) << xml;
    const ParsedChain parsed = walk(*model);
    ASSERT_EQ(parsed.moving, chain.num_joints()) << xml;
    int k = 0;
    for (const auto& j : parsed.joints) {
      if (j->type == urdf::Joint::FIXED) continue;
      EXPECT_NEAR(j->limits->lower, chain.q_lower()[k], 1e-12);
      EXPECT_NEAR(j->limits->upper, chain.q_upper()[k], 1e-12);
      ++k;
    }
    for (int s = 0; s < 3; ++s) {
      const Eigen::VectorXd q = testing::random_q(rng, chain);
      const Eigen::Isometry3d expected = end_effector_pose(chain, q), X = urdf_fk(parsed, q);
      EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-12) << xml;
      EXPECT_LT((X.linear() - expected.linear()).norm(), 1e-12) << xml;
    }
  }
}

TEST(Urdf, ACatalogsModuleMassIsSpreadOverItsLinks) {
  std::vector<ModuleSpec> specs(1);
  specs[0].name = "A";
  specs[0].length = {0.2, 0.2};
  specs[0].mass = 0.3;
  specs[0].mass_per_metre = 1.0;
  specs[0].steps = {Step{.kind = Step::Kind::kTranslate, .fraction = 0.25},
                    Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitY(), .range = {-1, 1}},
                    Step{.kind = Step::Kind::kTranslate, .fraction = 0.75}};
  const auto c = std::make_shared<const Catalog>(specs, "mass");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(to_urdf(Chain(c, Design{c->parse("A A"), {0.2, 0.2}})));
  ASSERT_TRUE(model);
  double total = 0;
  for (const auto& [name, link] : model->links_) total += link->inertial ? link->inertial->mass : 0.0;
  EXPECT_NEAR(total, 2 * (0.3 + 1.0 * 0.2), 1e-12);
  EXPECT_NEAR(model->getLink("m1_proximal")->inertial->mass, 0.25 * 0.5, 1e-12);
}

// A link's shape sits about its middle and its inertia about its centre of
// mass: with link_com 0.9 the distal link's (0.1 m from its joint) inertial
// origin is 0.09 m along it, its visual and collision cylinder's 0.05 m.
TEST(Urdf, ALinksShapeIsAboutItsMiddleAndItsInertiaAboutItsCentreOfMass) {
  std::vector<ModuleSpec> specs(1);
  specs[0].name = "A";
  specs[0].length = {0.2, 0.2};
  specs[0].mass = 0.3;
  specs[0].steps = {Step{.kind = Step::Kind::kTranslate, .fraction = 0.5},
                    Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitY(), .range = {-1, 1}},
                    Step{.kind = Step::Kind::kTranslate, .fraction = 0.5}};
  specs[0].link_com = {0.5, 0.9};
  const auto c = std::make_shared<const Catalog>(specs, "com");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(to_urdf(Chain(c, Design{c->parse("A"), {0.2}})));
  ASSERT_TRUE(model);
  const urdf::LinkConstSharedPtr distal = model->getLink("m1_distal");
  EXPECT_NEAR(distal->inertial->origin.position.z, 0.09, 1e-12);
  EXPECT_NEAR(distal->visual->origin.position.z, 0.05, 1e-12);
  EXPECT_NEAR(distal->collision->origin.position.z, 0.05, 1e-12);
  EXPECT_NEAR(model->getLink("m1_proximal")->visual->origin.position.z, 0.05, 1e-12);
}

// A joint step's effort is its URDF limit (N m about a hinge, N along a
// slide); a joint whose step gives none gets RobotOptions::joint_effort.
TEST(Urdf, AJointsEffortIsItsStepsAndTheDefaultWhereItGivesNone) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(to_urdf(rdopt::testing::effort_chain()));
  ASSERT_TRUE(model);
  EXPECT_DOUBLE_EQ(model->getJoint("m1_joint1")->limits->effort, 4.1);
  EXPECT_DOUBLE_EQ(model->getJoint("m1_joint2")->limits->effort, 40);
  EXPECT_DOUBLE_EQ(model->getJoint("m1_joint3")->limits->effort, RobotOptions{}.joint_effort);
}

TEST(Urdf, JointsCarryTheModuleLimitsAndStableNames) {
  const Chain chain(rdopt::testing::paper(),
                    rdopt::testing::make_design("O S P F Y F", {0.2, 0.3, 0.1, 0.05, 0.2, 0.1}),
                    Eigen::Isometry3d::Identity(), ChainAxis::kMinusZ);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(to_urdf(chain));
  ASSERT_TRUE(model);
  const auto j1 = model->getJoint("m1_joint1");
  const auto j2 = model->getJoint("m1_joint2");
  const auto slide = model->getJoint("m2_joint");
  const auto yaw = model->getJoint("m5_joint");
  ASSERT_TRUE(j1 && j2 && slide && yaw);
  EXPECT_EQ(j1->type, urdf::Joint::REVOLUTE);
  EXPECT_DOUBLE_EQ(j1->limits->lower, -0.75 * M_PI);
  EXPECT_DOUBLE_EQ(j2->limits->upper, 0.75 * M_PI);
  EXPECT_EQ(slide->type, urdf::Joint::PRISMATIC);
  EXPECT_DOUBLE_EQ(slide->limits->lower, 0.0);
  EXPECT_DOUBLE_EQ(slide->limits->upper, 0.3);
  EXPECT_DOUBLE_EQ(slide->axis.z, -1.0);  // the chain grows along -z
  EXPECT_DOUBLE_EQ(yaw->limits->upper, 2 * M_PI);
  EXPECT_TRUE(model->getJoint("m3_to_m4"));
  // The cross link of O is a joint housing: a sphere with a mass; every link
  // with geometry has an inertial and its module type's colour.
  const auto cross = model->getLink("m1_cross");
  ASSERT_TRUE(cross->inertial && cross->visual);
  EXPECT_GT(cross->inertial->mass, 0.0);
  EXPECT_NE(dynamic_cast<const urdf::Sphere*>(cross->visual->geometry.get()), nullptr);
  ASSERT_TRUE(model->getMaterial("rdopt_O"));
  EXPECT_NEAR(model->getMaterial("rdopt_O")->color.r, 0x8e / 255.0, 1e-6);  // problems/modules/paper.yaml
  EXPECT_EQ(cross->visual->material_name, "rdopt_O");
  for (const char* name : {"m1_proximal", "m1_distal", "m2_base", "m2_slider", "m4_link"}) {
    const auto link = model->getLink(name);
    ASSERT_TRUE(link) << name;
    ASSERT_TRUE(link->inertial) << name;
    EXPECT_GT(link->inertial->mass, 0.0);
    ASSERT_TRUE(link->visual);
    const auto* cyl = dynamic_cast<const urdf::Cylinder*>(link->visual->geometry.get());
    ASSERT_NE(cyl, nullptr);
    EXPECT_DOUBLE_EQ(cyl->radius, std::string(name) == "m2_slider" ? 0.7 * 0.015 : 0.015);
  }
  const auto* f = dynamic_cast<const urdf::Cylinder*>(model->getLink("m4_link")->visual->geometry.get());
  EXPECT_DOUBLE_EQ(f->length, 0.05);
}

// The robot name is free text: markup characters in it are escaped, and urdfdom reads the name back as given.
TEST(Urdf, TheRobotNameIsEscaped) {
  const Chain chain(rdopt::testing::paper(), rdopt::testing::make_design("R F", {0.1, 0.1}),
                    Eigen::Isometry3d::Identity(), ChainAxis::kPlusZ);
  ExportOptions o;
  o.robot_name = "arm <v2> & \"B\"";
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(to_urdf(chain, o));
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), o.robot_name);
}

// The workcell URDF parsed back by urdfdom: one link per obstacle under
// world, fixed at the obstacle's pose, its shape's sizes as given (a
// capsule as a cylinder and two end spheres, a plane as a box whose top face
// lies on it); a name as markup comes back as the same text; a mesh's STL,
// read back by the problems' mesh reader, holds its triangles (to float32).
TEST(WorkcellUrdf, ParsesBackToTheObstaclesPosesAndShapes) {
  std::vector<Obstacle> obstacles(6);
  const Obstacle::Shape shapes[] = {Obstacle::Shape::kBox,     Obstacle::Shape::kCylinder, Obstacle::Shape::kSphere,
                                    Obstacle::Shape::kCapsule, Obstacle::Shape::kPlane,    Obstacle::Shape::kMesh};
  for (int i = 0; i < 6; ++i) {
    Obstacle& o = obstacles[i];
    o.shape = shapes[i];
    o.name = std::string(shape_name(o.shape)) + "_" + std::to_string(i);
    o.X_WO.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(0.3 + 0.2 * i, Eigen::Vector3d(1, -1, 2).normalized()));
    o.X_WO.translation() = Eigen::Vector3d(0.1 * i, -0.05 * i, 0.2);
  }
  obstacles[0].name = "<b>&\"shelf\"";
  obstacles[0].size = {0.3, 0.8, 0.02};
  obstacles[1].radius = 0.05, obstacles[1].length = 0.6;
  obstacles[2].radius = 0.1;
  obstacles[3].radius = 0.02, obstacles[3].length = 0.8;
  obstacles[4].normal = Eigen::Vector3d(0, 0.6, 0.8), obstacles[4].offset = -0.1;
  obstacles[5].vertices = {{0, 0, 0}, {0.2, 0, 0}, {0, 0.3, 0}, {0, 0, 0.1}};
  obstacles[5].triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  Workcell cell{obstacles, 0.01, false, 0.0};
  const std::string text = to_workcell_urdf(cell, "cell", {"", "", "", "", "", "cell-mesh6.stl"});
  const urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(text);
  ASSERT_TRUE(m) << text;
  EXPECT_EQ(m->getRoot()->name, "world");
  ASSERT_EQ(m->getRoot()->child_links.size(), 6u);
  for (const Obstacle& o : obstacles) {
    const urdf::LinkConstSharedPtr link = m->getLink(o.name);
    ASSERT_TRUE(link) << o.name;
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    EXPECT_EQ(joint->type, urdf::Joint::FIXED);
    const Eigen::Isometry3d X = to_eigen(joint->parent_to_joint_origin_transform);
    std::vector<urdf::GeometrySharedPtr> g;
    for (const auto& c : link->collision_array) g.push_back(c->geometry);
    EXPECT_EQ(link->visual_array.size(), g.size());
    const auto as = [](const urdf::GeometrySharedPtr& p, auto* type) {
      return std::dynamic_pointer_cast<std::remove_pointer_t<decltype(type)>>(p);
    };
    if (o.shape == Obstacle::Shape::kPlane) {  // z along the normal, the box's top face on the plane
      EXPECT_NEAR((X.linear().col(2) - o.normal).norm(), 0.0, 1e-12);
      EXPECT_NEAR(o.normal.dot(X * Eigen::Vector3d(0.3, -0.2, 0.0)), o.offset, 1e-12);
      ASSERT_EQ(g.size(), 1u);
      const auto box = as(g[0], static_cast<urdf::Box*>(nullptr));
      ASSERT_TRUE(box);
      EXPECT_EQ(box->dim.z, 1.0);
      EXPECT_NEAR(link->collision_array[0]->origin.position.z + 0.5 * box->dim.z, 0.0, 1e-15);
      continue;
    }
    EXPECT_NEAR((X.matrix() - o.X_WO.matrix()).norm(), 0.0, 1e-12) << o.name;
    switch (o.shape) {
      case Obstacle::Shape::kBox: {
        const auto box = as(g.at(0), static_cast<urdf::Box*>(nullptr));
        ASSERT_TRUE(box);
        EXPECT_EQ(Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z), o.size);
        break;
      }
      case Obstacle::Shape::kCylinder: {
        const auto c = as(g.at(0), static_cast<urdf::Cylinder*>(nullptr));
        ASSERT_TRUE(c);
        EXPECT_EQ(c->radius, o.radius);
        EXPECT_EQ(c->length, o.length);
        break;
      }
      case Obstacle::Shape::kSphere:
        ASSERT_TRUE(as(g.at(0), static_cast<urdf::Sphere*>(nullptr)));
        EXPECT_EQ(as(g.at(0), static_cast<urdf::Sphere*>(nullptr))->radius, o.radius);
        break;
      case Obstacle::Shape::kCapsule: {
        ASSERT_EQ(g.size(), 3u);
        EXPECT_TRUE(as(g[0], static_cast<urdf::Cylinder*>(nullptr)));
        for (int end : {1, 2}) {
          ASSERT_TRUE(as(g[end], static_cast<urdf::Sphere*>(nullptr)));
          EXPECT_EQ(std::abs(link->collision_array[end]->origin.position.z), 0.5 * o.length);
        }
        break;
      }
      case Obstacle::Shape::kMesh: {
        const auto mesh = as(g.at(0), static_cast<urdf::Mesh*>(nullptr));
        ASSERT_TRUE(mesh);
        EXPECT_EQ(mesh->filename, "cell-mesh6.stl");
        Obstacle back;
        problems::parse_mesh(to_stl(o), "cell-mesh6.stl", back);
        ASSERT_EQ(back.triangles.size(), o.triangles.size());
        for (std::size_t t = 0; t < o.triangles.size(); ++t) {
          for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR((back.vertices[back.triangles[t][k]] - o.vertices[o.triangles[t][k]]).norm(), 0.0, 1e-7);
          }
        }
        break;
      }
      default:
        break;
    }
  }
}

}  // namespace
}  // namespace rdopt::model
