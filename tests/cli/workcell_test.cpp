// Problems with a workcell through the command line (docs/spec.md,
// "Obstacles"): what the commands say of them, a target inside an obstacle
// named as a warning, a solved front that verify re-checks, and MuJoCo's
// collision detection over every exported design of a front and of the
// obstacle-free front of the same targets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "fixtures/mujoco.hpp"
#include "cli/load_front.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace {

using namespace rdopt::testing::cli;

// A ball over a two-module arm: eval names each target's closest pair and
// the least clearance; a target inside the ball is a warning and the run
// goes on; the exports carry the ball (MJCF geom, URDF capsule ends).
TEST(Cli, AWorkcellIsHeldAndATargetInsideAnObstacleIsAWarning) {
  const fs::path walled = scratch("walled.yaml");
  std::ofstream(walled) << "chain_axis: +z\nmodules: 2\nclearance: 0.005\n"
                           "targets:\n  - {position: [0.1, 0, 0.2], kind: position, name: near}\n"
                           "  - {position: [0.3, 0, 0.3], kind: position, name: buried}\n"
                           "obstacles:\n  - {name: ball, shape: sphere, radius: 0.05, position: [0.3, 0, 0.3]}\n";
  const CommandRun r = run_rdopt("eval --problem " + walled.string() + " --modules \"P F\" --lengths 0.1,0.1");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("gives a workcell (1 obstacles): every pose of its designs keeps its links 0.005 m clear"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("warning: " + walled.string() + ": target 2 (buried) is inside obstacle \"ball\""),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("target 1 (near) is inside"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("closest   target"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ball"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("clearance 0.005 m asked"), std::string::npos) << r.out;
  const fs::path xml = scratch("walled.xml");
  ASSERT_EQ(
      run_rdopt("urdf --problem " + walled.string() + " --modules \"P F\" --lengths 0.1,0.1 -o " + xml.string()).code,
      0);
  const std::string mjcf = slurp(xml);
  EXPECT_NE(mjcf.find("<geom name=\"ball\" type=\"sphere\" pos=\"0.3 0 0.3\" size=\"0.05\" contype=\"0\""),
            std::string::npos)
      << mjcf;
  EXPECT_NE(mjcf.find("type=\"capsule\""), std::string::npos) << mjcf;
}

// The bookshelf (problems/bookshelf.yaml) solved on a small budget: every
// design of its front keeps 1 cm from the boards and from itself, as verify
// re-checks by FCL; front.json names each design's closest pairs.
TEST(Cli, ABookshelfFrontKeepsItsClearanceAndVerifies) {
  const fs::path dir = scratch("bookshelf");
  fs::remove_all(dir);
  const CommandRun r =
      run_rdopt("solve --problem problems/bookshelf.yaml --structures 6 --seed 1 --urdf none --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("clear."), std::string::npos) << r.out;
  const CommandRun v = run_rdopt("verify " + (dir / "front.json").string());
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("every link keeps 0.01 m from every obstacle and from its non-neighbours at every target"),
            std::string::npos)
      << v.out;
  const nlohmann::json front = nlohmann::json::parse(slurp(dir / "front.json"));
  ASSERT_FALSE(front["designs"].empty());
  // The obstacles for ROS tools beside the robots, as `rdopt workcell` writes them.
  const fs::path cell = scratch("bookshelf-cell.urdf");
  const CommandRun w = run_rdopt("workcell --problem problems/bookshelf.yaml -o " + cell.string());
  ASSERT_EQ(w.code, 0) << w.err;
  EXPECT_EQ(w.out, "wrote " + cell.string() + ": 7 obstacles as links fixed to world\n");
  EXPECT_EQ(slurp(dir / "urdf" / "workcell.urdf"), slurp(cell));
  const CommandRun none = run_rdopt("workcell --problem problems/arm.yaml -o " + cell.string());
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.err, "rdopt: error: problems/arm.yaml: the problem gives no obstacles\n");
  for (const auto& d : front["designs"]) {
    EXPECT_GE(d["clearance"].get<double>(), 0.01 - 1e-9) << d["modules"];
    ASSERT_EQ(d["closest"].size(), 4u);
  }
}

// The Ceres IK backend holds no pose constraints: solve and design refuse it
// for a problem with a workcell or torque limits (one line, exit 2, no run
// folder), and take it for one without.
TEST(Cli, TheCeresBackendIsRefusedWhereThePosesAreConstrained) {
  const fs::path out = scratch("ceres-shelf");
  fs::remove_all(out);
  const CommandRun shelf = run_rdopt(
      "solve --problem problems/bookshelf.yaml --ik-backend ceres --method blackbox "
      "--trials 50 --out " +
      out.string());
  EXPECT_EQ(shelf.code, 2);
  EXPECT_NE(shelf.err.find("rdopt: error: problems/bookshelf.yaml: --ik-backend ceres holds no torque limits and no "
                           "clearances, and the problem gives a workcell; use --ik-backend lm\n"),
            std::string::npos)
      << shelf.err;
  EXPECT_FALSE(fs::exists(out));
  const CommandRun loaded =
      run_rdopt("design --problem problems/servo-pick-load.yaml --modules \"TwL HyL K Hy K\" --ik-backend ceres");
  EXPECT_EQ(loaded.code, 2);
  EXPECT_NE(loaded.err.find("the problem gives torque limits; use --ik-backend lm"), std::string::npos) << loaded.err;
  const CommandRun free = run_rdopt("design --problem problems/arm.yaml --modules \"P F O F O F\" --ik-backend ceres");
  EXPECT_EQ(free.code, 0) << free.err;
}

// machine-tend's workcell as `rdopt workcell` writes it: MuJoCo loads the
// URDF world with its enclosure mesh (a binary STL beside it, 96 faces)
// and places the chuck where the problem does.
TEST(Cli, TheWorkcellUrdfLoadsInMujocoWithItsMesh) {
  const fs::path dir = scratch("machine-cell");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path urdf = dir / "cell.urdf";
  const CommandRun r = run_rdopt("workcell --problem problems/machine-tend.yaml -o " + urdf.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + urdf.string() + ": 3 obstacles as links fixed to world, meshes " +
                       (dir / "cell-mesh1.stl").string() + "\n");
  char error[1000] = "";
  mjModel* m = mj_loadXML(urdf.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nmesh, 1);
  EXPECT_EQ(m->mesh_facenum[0], 96);
  const int chuck = mj_name2id(m, mjOBJ_BODY, "chuck");
  ASSERT_GE(chuck, 0);
  EXPECT_NEAR(m->body_pos[3 * chuck], 0.7, 1e-12);
  EXPECT_NEAR(m->body_pos[3 * chuck + 2], 0.22, 1e-12);
  mj_deleteModel(m);
}

// The bookshelf's front, each design exported as MJCF by `rdopt export`
// and loaded in MuJoCo: at every keyframe (target) MuJoCo's collision
// detection, the clearance as every geom's margin, finds no link nearer an
// obstacle or a non-neighbour link than the clearance (less 1e-4 m:
// libccd's convex tests are looser than FCL's).
//
// The front of the same targets without the shelf, exported into the
// shelf: MuJoCo finds contacts on some of its designs, at exactly the poses
// where the solver's closest pair is nearer than the clearance (skipping,
// as tests/solver/inner/clearance_contacts_test.cpp does, poses within
// 1e-4 m of it, and the two kinds MuJoCo does not test: a first link, welded
// to the world, against world geoms, and a link whose axis is inside a box).
TEST(Cli, MujocoFindsNoContactOnABookshelfFrontAndFindsTheFreeFrontsOnes) {
  const std::string shelf_file = std::string(RDOPT_SOURCE_DIR) + "/problems/bookshelf.yaml";
  const fs::path held = scratch("shelf-held"), free = scratch("shelf-free"), free_file = scratch("shelf-free.yaml");
  {
    std::ifstream in(shelf_file);
    std::ofstream out(free_file);
    for (std::string line; std::getline(in, line);) {
      const bool workcell = line.starts_with("clearance:") || line.starts_with("self_collision:") ||
                            line.starts_with("obstacles:") || line.find("shape:") != std::string::npos;
      if (!workcell) out << line << "\n";
    }
  }
  for (const auto& [dir, file] : {std::pair{held, fs::path(shelf_file)}, std::pair{free, free_file}}) {
    fs::remove_all(dir);
    const CommandRun r = run_rdopt("solve --problem " + file.string() +
                                   " --structures 12 --seed 1 --workers 2 --urdf none --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const rdopt::problems::Problem shelf = rdopt::problems::load_problem(shelf_file);
  const double clearance = shelf.workcell.clearance;
  const rdopt::cli::Front front = rdopt::cli::load_front(held.string());
  ASSERT_GT(front.run.designs.size(), 50u);
  const fs::path xml = scratch("shelf-design.xml");
  for (std::size_t i = 0; i < front.run.designs.size(); ++i) {
    const CommandRun r = run_rdopt("export " + held.string() + " --index " + std::to_string(i) + " -o " + xml.string());
    ASSERT_EQ(r.code, 0) << r.err;
    rdopt::testing::MujocoModel mj(slurp(xml));
    ASSERT_TRUE(mj.ok()) << mj.error();
    ASSERT_EQ(mj.model().nkey, mj.model().nq > 0 ? 4 : 0);  // a design without joints: one pose
    for (int k = mj.model().nkey > 0 ? 0 : -1; k < mj.model().nkey; ++k) {
      const std::vector<std::string> near = mj.contacts_at_key(k, clearance - 1e-4);
      EXPECT_TRUE(near.empty()) << "design " << i << " at target " << k + 1 << ": " << near.front();
    }
  }
  const rdopt::cli::Front open = rdopt::cli::load_front(free.string());
  std::size_t colliding = 0, poses = 0;
  for (const rdopt::solver::DesignResult& d : open.run.designs) {
    std::vector<rdopt::model::NamedState> keys;
    std::vector<Eigen::VectorXd> q;
    for (std::size_t t = 0; t < d.targets.size(); ++t) {
      keys.push_back({"t" + std::to_string(t), d.targets[t].q});
      q.push_back(d.targets[t].q);
    }
    const std::vector<rdopt::solver::ClosestPair> pairs = rdopt::solver::closest_pairs(shelf, d.design, q);
    rdopt::testing::MujocoModel mj(rdopt::model::to_mjcf(shelf.make_chain(d.design), keys, shelf.export_options("f")));
    ASSERT_TRUE(mj.ok()) << mj.error();
    bool collides = false;
    for (std::size_t t = 0; t < keys.size(); ++t) {
      const int key = mj.model().nkey > 0 ? static_cast<int>(t) : -1;  // a design without joints: qpos0
      const rdopt::solver::ClosestPair& c = pairs[t];
      const bool too_near = c.distance < clearance;
      collides = collides || (too_near && !mj.contacts_at_key(key, clearance).empty());
      if (std::abs(c.distance - clearance) < 1e-4 || c.link == "m1_proximal" || c.distance < -0.015) continue;
      const std::vector<std::string> near = mj.contacts_at_key(key, clearance);
      EXPECT_EQ(!near.empty(), too_near) << shelf.format(d.design.types) << " at target " << t + 1 << ": solver's "
                                         << c.link << " / " << c.other << " " << c.distance << ", MuJoCo "
                                         << (near.empty() ? "none" : near.front());
      ++poses;
    }
    colliding += collides;
  }
  EXPECT_GT(colliding, 10u) << "of " << open.run.designs.size();
  EXPECT_GT(poses, 2 * open.run.designs.size());
  std::printf("MuJoCo: 0 of %zu held designs touch; %zu of %zu obstacle-free designs do (%zu poses compared)\n",
              front.run.designs.size(), colliding, open.run.designs.size(), poses);
}

}  // namespace
