// rdopt export in its three formats, read back by parsers unrelated to rdopt
// (MuJoCo's compiler and library, TinyXML), and the report's --urdf choice.
#include <gtest/gtest.h>
#include <tinyxml.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "fixtures/designs.hpp"
#include "fixtures/mujoco.hpp"
#include "rdopt/problems/text_file.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/problems/catalog_file.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/front/front_file.hpp"
#include "rdopt/solver/front/representatives.hpp"

namespace rdopt::testing::cli {
namespace {

int designs_inside_the_box(const fs::path& run) {
  const nlohmann::json front = nlohmann::json::parse(slurp(run / "front.json"));
  const auto box = front.at("reference_point");
  int inside = 0;
  for (const auto& d : front.at("designs")) {
    inside +=
        d.at("e_task").get<double>() < box[0].get<double>() && d.at("e_design").get<double>() < box[1].get<double>();
  }
  return inside;
}

int urdf_files(const fs::path& run) {
  int n = 0;
  for (const auto& f : fs::directory_iterator(run / "urdf")) n += f.path().extension() == ".urdf";
  return n;
}

// export writes the URDF the run folder holds for a design (by index), or a
// representative's (by label); bad indices and labels get one line.
TEST(CliExport, ExportWritesTheRunsUrdfOfADesign) {
  const fs::path run = scratch("export-run"), urdf = scratch("export.urdf");
  fs::remove_all(run);
  ASSERT_EQ(run_rdopt("solve --method blackbox --problem problems/arm.yaml --trials 1000 --seed 1 --urdf all --out " +
                      run.string())
                .code,
            0);
  // --urdf all: urdf/dNNNN.urdf for every design inside the reference box, by index in front.json.
  std::vector<fs::path> kept;
  for (const auto& f : fs::directory_iterator(run / "urdf")) kept.push_back(f.path());
  EXPECT_EQ(static_cast<int>(kept.size()), designs_inside_the_box(run));
  ASSERT_FALSE(kept.empty());
  std::sort(kept.begin(), kept.end());
  const fs::path last = kept.back();
  const int index = std::stoi(last.stem().string().substr(1));
  const CommandRun one =
      run_rdopt("export " + run.string() + " --index " + std::to_string(index) + " -o " + urdf.string());
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(slurp(urdf), slurp(last)) << last;
  const CommandRun a = run_rdopt("export " + run.string() + " --label A -o " + urdf.string());
  EXPECT_EQ(a.code, 0) << a.err;
  const std::size_t n = nlohmann::json::parse(slurp(run / "front.json")).at("designs").size();
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--index " + std::to_string(n), "the front has " + std::to_string(n) + " designs"},
      {"--index -1", "--index: Value -1 not in range 0"},
      {"--label ZZ", "--label ZZ: the run's representatives are A"},
      {"", "give --label or --index"},
      {"--label A --problem problems/leg.yaml", "problems/leg.yaml is problem 'leg', the run is for 'arm'"},
  };
  for (const auto& [args, expected] : bad) {
    const CommandRun r = run_rdopt("export " + run.string() + " " + args + " -o " + urdf.string());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  // The run names its problem as given, relative to where it was started: a copy of the run under tree/runs/ with
  // the problem at tree/problems/ is found from any directory, by the folders above the run (and with it the
  // problem's reference front, for show's percentage).
  const fs::path tree = scratch("export-tree");
  fs::remove_all(tree);
  fs::create_directories(tree / "problems");
  fs::create_directories(tree / "runs" / "arm");
  fs::copy_file(fs::path(RDOPT_SOURCE_DIR) / "problems" / "arm.yaml", tree / "problems" / "arm.yaml");
  fs::copy_file(run / "front.json", tree / "runs" / "arm" / "front.json");
  fs::create_directory_symlink(fs::path(RDOPT_SOURCE_DIR) / "bench", tree / "bench");  // the reference front
  ASSERT_EQ(rdopt::solver::run_result_from_json(slurp(run / "front.json"), rdopt::testing::paper()).problem_file,
            "problems/arm.yaml");
  const CommandRun moved = run_rdopt(
      "export " + (tree / "runs" / "arm").string() + " --index " + std::to_string(index) + " -o " + urdf.string(), "/");
  ASSERT_EQ(moved.code, 0) << moved.err;
  EXPECT_EQ(slurp(urdf), slurp(last));
  const CommandRun shown = run_rdopt("show " + (tree / "runs" / "arm").string(), "/");
  ASSERT_EQ(shown.code, 0) << shown.err;
  EXPECT_NE(shown.out.find("% of the reference front's"), std::string::npos) << shown.out;
  // verify takes the run folder and the problem the run names.
  const CommandRun verified = run_rdopt("verify " + (tree / "runs" / "arm").string(), "/");
  EXPECT_EQ(verified.code, 0) << verified.out << verified.err;
  // A front file names its run as well as its folder does.
  const CommandRun by_file = run_rdopt("show " + (tree / "runs" / "arm" / "front.json").string(), "/");
  ASSERT_EQ(by_file.code, 0) << by_file.err;
  EXPECT_EQ(by_file.out.substr(by_file.out.find('\n')), shown.out.substr(shown.out.find('\n')));
}

// The default writes the representatives' URDFs only, none writes none; the
// table then gives the export command for each design.
TEST(CliExport, UrdfFilesAreTheRepresentativesByDefaultOrNone) {
  const fs::path run = scratch("urdf-choice");
  for (const char* choice : {"representatives", "none"}) {
    fs::remove_all(run);
    const std::string flag = std::string(choice) == "representatives" ? "" : " --urdf none";
    const CommandRun r = run_rdopt("solve --method blackbox --problem problems/arm.yaml --trials 300 --seed 2" + flag +
                                   " --out " + run.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const model::CatalogPtr catalog = problems::load_problem(fs::path(RDOPT_SOURCE_DIR) / "problems/arm.yaml").catalog;
    const solver::RunResult front = solver::run_result_from_json(slurp(run / "front.json"), catalog);
    int reps_inside = 0;
    for (std::size_t i : solver::representatives(front)) {
      const auto& d = front.designs[i];
      reps_inside += d.e_task < front.reference_point[0] && d.e_design < front.reference_point[1];
    }
    EXPECT_EQ(urdf_files(run), std::string(choice) == "none" ? 0 : reps_inside) << choice;
    const std::string html = slurp(run / "report.html");
    EXPECT_NE(html.find("<code>rdopt export . --index "), std::string::npos) << choice;
  }
  const CommandRun bad = run_rdopt("solve --problem problems/arm.yaml --time 1 --urdf some --out " + run.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--urdf: some not in {all,representatives,none}"), std::string::npos) << bad.err;
}

// A large target set's report stays small and its pictures light: 6,000
// position targets give a report of the page's share of the targets (the
// first 50 and evenly spaced ones, 5,000 in all, each with its index) and
// the representatives' errors and joints at those, a designs table that
// summarises the per-target errors, and pictures that draw the other
// targets once per pixel cell. (The explorer on it: tests/cli/report_test.js.)
TEST(CliExport, ALargeTargetSetsReportCarriesAShareOfItsTargets) {
  const fs::path dir = scratch("large-report"), run = dir / "run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "t.csv");
    csv << "x,y,z,kind\n";
    for (int i = 0; i < 6000; ++i) {
      csv << 0.25 + 0.3 * ((i * 37) % 101) / 100.0 << "," << -0.3 + 0.6 * ((i * 53) % 97) / 96.0 << ","
          << -0.05 - 0.3 * ((i * 71) % 89) / 88.0 << ",position\n";
    }
    std::ofstream(dir / "t.yaml") << "chain_axis: -z\nmodules: 6\nreference_point: [6000, 8]\ntargets_csv: t.csv\n";
  }
  const CommandRun r =
      run_rdopt("solve --problem " + (dir / "t.yaml").string() + " --structures 1 --workers 2 --out " + run.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = slurp(run / "report.html");
  EXPECT_LT(html.size(), std::size_t{6} << 20);
  const std::size_t a = html.find("id=\"rdopt-data\">") + 16, b = html.find("</script>", a);
  const nlohmann::json data = nlohmann::json::parse(html.substr(a, b - a));
  EXPECT_EQ(data["problem"]["target_count"], 6000);
  const auto& carried = data["problem"]["targets"];
  ASSERT_EQ(carried.size(), 5000u);
  for (std::size_t k = 0; k < 50; ++k) EXPECT_EQ(carried[k]["i"], k);
  EXPECT_LT(carried.back()["i"].get<int>(), 6000);
  // front.json holds no per-target value: they are in front.targets.f64, and the front reads back whole.
  const std::string json = slurp(run / "front.json");
  EXPECT_LT(json.size(), std::size_t{1} << 20);
  EXPECT_EQ(json.find("\"q\""), std::string::npos);
  const model::CatalogPtr catalog = problems::paper_catalog();
  const solver::RunResult front =
      solver::run_result_from_json(json, catalog, [&](const std::string& name) { return slurp(run / name); });
  EXPECT_EQ(fs::file_size(run / "front.targets.f64"), [&] {
    std::size_t values = 0;
    for (const auto& d : front.designs)
      values += 6000 * (1 + static_cast<std::size_t>(catalog->joint_count(d.design.types)));
    return 8 * values;
  }());
  // The view draws 64 of the carried targets at once (every 79th): past the
  // poses' budget a representative has its poses there and at the 50 listed.
  ASSERT_EQ(data["problem"]["drawn"].size(), 64u);
  EXPECT_EQ(data["problem"]["drawn"][1], 79);
  for (const auto& d : data["designs"]) {
    if (d["err"].is_null()) continue;  // not a representative's
    ASSERT_EQ(d["x"].size(), 5000u);
    EXPECT_FALSE(data["listed_poses"].get<bool>());
    for (std::size_t k : {0u, 49u, 79u, 4977u}) EXPECT_FALSE(d["x"][k].is_null()) << k;
    for (std::size_t k : {50u, 51u, 80u, 4999u}) EXPECT_TRUE(d["x"][k].is_null()) << k;
    ASSERT_EQ(d["err"].size(), 5000u);
    const auto& full = front.designs[d["i"].get<std::size_t>()].targets;
    for (std::size_t k : {0u, 50u, 4999u}) {
      EXPECT_NEAR(d["err"][k].get<double>(), full[carried[k]["i"].get<std::size_t>()].error, 1e-5);
    }
  }
  EXPECT_EQ(run_rdopt("verify " + run.string()).code, 0);
  EXPECT_NE(html.find("median "), std::string::npos);  // the table's errors column: a summary, not 6,000 numbers
  for (const auto& f : fs::directory_iterator(run / "designs"))
    EXPECT_LT(fs::file_size(f.path()), 1u << 20) << f.path();
}

// mujoco-compile's verdict: it exits 0 even when it rejects a model, so its output is read.
std::string mujoco_compile(const fs::path& in) {
  const fs::path out = scratch("compiled.xml");
  fs::remove(out);  // it asks before overwriting
  return run_rdopt("mujoco-compile " + in.string() + " " + out.string() + " </dev/null", RDOPT_SOURCE_DIR, false).out;
}

// Every representative of the paper's three reference fronts (O modules
// included) as URDF, MJCF and SRDF: MuJoCo's compiler takes the URDF and the
// MJCF; MuJoCo's forward kinematics at the MJCF's keyframes (and at the same
// joint vectors through the URDF) is rdopt's at the front's joint vectors; the
// SRDF has a group state per target with the front's joint values.
TEST(CliExport, MujocoLoadsEveryRepresentativeOfThePapersFrontsWithRdoptsFk) {
  int designs = 0, with_o = 0;
  for (const std::string task : {"arm", "leg", "wide"}) {
    const problems::Problem problem =
        problems::load_problem(fs::path(RDOPT_SOURCE_DIR) / ("problems/" + task + ".yaml"));
    const std::string file = "bench/reference/" + task + ".json.gz";
    const solver::RunResult front = solver::run_result_from_json(
        problems::read_result_file(fs::path(RDOPT_SOURCE_DIR) / file, problems::kMaxResultBytes), problem.catalog);
    const std::vector<std::size_t> reps = solver::representatives(front);
    ASSERT_GE(reps.size(), 4u) << task;
    for (std::size_t k = 0; k < reps.size(); ++k) {
      const solver::DesignResult& d = front.designs[reps[k]];
      const std::string label = solver::representative_label(k), what = task + " (" + label + ")";
      const model::Chain chain = problem.make_chain(d.design);
      with_o += problem.format(d.design.types).find('O') != std::string::npos;
      ++designs;
      for (const char* ext : {"urdf", "xml", "srdf"}) {
        const CommandRun r =
            run_rdopt("export " + file + " --label " + label + " -o " + scratch(std::string("d.") + ext).string());
        ASSERT_EQ(r.code, 0) << what << ": " << r.err;
        if (std::string(ext) == "urdf") continue;
        const std::string count = chain.num_joints() == 0 ? "no " : std::to_string(d.targets.size()) + " ";
        EXPECT_NE(r.out.find(", " + count + (std::string(ext) == "xml" ? "keyframes" : "group states")),
                  std::string::npos)
            << what << ": " << r.out;
      }
      for (const char* ext : {"urdf", "xml"}) {
        const std::string verdict = mujoco_compile(scratch(std::string("d.") + ext));
        EXPECT_NE(verdict.find("Done"), std::string::npos) << what << " ." << ext << ": " << verdict;
        EXPECT_EQ(verdict.find("rror"), std::string::npos) << what << " ." << ext << ": " << verdict;
      }
      MujocoModel mjcf(slurp(scratch("d.xml")));
      ASSERT_TRUE(mjcf.ok()) << what << ": " << mjcf.error();
      MujocoModel urdf(slurp(scratch("d.urdf")), ".urdf");  // as exported: ee_link kept
      ASSERT_TRUE(urdf.ok()) << what << ": " << urdf.error();
      ASSERT_EQ(mjcf.model().nkey, chain.num_joints() > 0 ? static_cast<int>(d.targets.size()) : 0) << what;
      for (std::size_t t = 0; t < d.targets.size(); ++t) {
        const Eigen::VectorXd& q = d.targets[t].q;
        if (mjcf.model().nkey > 0) {
          EXPECT_EQ(mjcf.key_qpos(static_cast<int>(t)), q) << what;
        }
        const Eigen::Isometry3d expected = model::end_effector_pose(chain, q);
        for (MujocoModel* mj : {&mjcf, &urdf}) {
          const Eigen::Isometry3d X = mj->body_pose("ee_link", q);
          EXPECT_LT((X.translation() - expected.translation()).norm(), 1e-9) << what << " target " << t + 1;
          EXPECT_LT((X.linear() - expected.linear()).norm(), 1e-9) << what << " target " << t + 1;
        }
      }
      TiXmlDocument srdf;
      srdf.Parse(slurp(scratch("d.srdf")).c_str());
      ASSERT_FALSE(srdf.Error()) << what << ": " << srdf.ErrorDesc();
      std::size_t t = 0;
      for (const TiXmlElement* s = srdf.FirstChildElement("robot")->FirstChildElement("group_state"); s;
           s = s->NextSiblingElement("group_state"), ++t) {
        ASSERT_LT(t, d.targets.size()) << what;
        EXPECT_EQ(std::string(s->Attribute("name")), "target_" + problem.targets[t].name) << what;
        int j = 0;
        for (const TiXmlElement* e = s->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"), ++j) {
          ASSERT_LT(j, d.targets[t].q.size()) << what;
          EXPECT_EQ(std::stod(e->Attribute("value")), d.targets[t].q[j]) << what;
        }
        EXPECT_EQ(j, d.targets[t].q.size()) << what;
      }
      // A design without joints has one pose: no group states (and no keyframes).
      EXPECT_EQ(t, chain.num_joints() > 0 ? d.targets.size() : 0u) << what;
    }
  }
  EXPECT_GT(with_o, 0) << "no O module among " << designs << " representatives";
}

// A format neither given nor implied by the file name, or not one of the three: one line, exit 2.
TEST(CliExport, AnUnknownFormatIsOneLine) {
  const CommandRun none = run_rdopt("export bench/reference/arm.json.gz --label A -o " + scratch("robot.txt").string());
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(lines(none.err), 1) << none.err;
  EXPECT_NE(none.err.find("give --format urdf|mjcf|srdf"), std::string::npos) << none.err;
  const CommandRun bad =
      run_rdopt("export bench/reference/arm.json.gz --label A --format sdf -o " + scratch("r.sdf").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_FALSE(fs::exists(scratch("robot.txt")));
  const CommandRun forced =
      run_rdopt("export bench/reference/arm.json.gz --label A --format mjcf -o " + scratch("robot.txt").string());
  EXPECT_EQ(forced.code, 0) << forced.err;
  EXPECT_NE(forced.out.find("(mjcf)"), std::string::npos) << forced.out;
  EXPECT_NE(slurp(scratch("robot.txt")).find("<mujoco model=\"rdopt_arm_A\">"), std::string::npos);
}

}  // namespace
}  // namespace rdopt::testing::cli
