// Names from a user's catalog and problem are data, never markup or shell
// syntax: module and target names written as an attacker would
// (tests/fixtures/hostile/) reach report.html, the SVGs and every export as
// text, the exports parse back (TinyXML, MuJoCo), and a printed resume
// command for a hostile folder name runs as the command it shows.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <tinyxml.h>

#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "fixtures/mujoco.hpp"

namespace rdopt::testing::cli {
namespace {

const std::string kProblem = std::string(RDOPT_SOURCE_DIR) + "/tests/fixtures/hostile/problem.yaml";
const std::vector<std::string> kModules = {"<img/src=x/onerror=alert(1)>", "--><x/><!--", "L&amp;'\"-"};
const std::vector<std::string> kTargets = {"<svg/onload=alert(2)>", "a</script><script>alert(3)</script>",
                                           "<!--<script>", "t&3 \"q\" 'r'"};
const std::string kObstacle = "<img src=x onerror=alert(4)>&amp;";

// The shell's own reading of `word`, quoted as POSIX sh does it ('...', a
// quote as '"'"'), unlike rdopt's '\'' - two spellings, one meaning.
std::string sh_quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\"'\"'") : std::string(1, c);
  return out + "'";
}

// Every element of an XML text, depth first, with the number of comments.
struct XmlCount {
  std::vector<std::string> elements;
  int comments = 0;
};
void walk(const TiXmlNode* n, XmlCount& c) {
  for (const TiXmlNode* k = n->FirstChild(); k; k = k->NextSibling()) {
    if (k->Type() == TiXmlNode::TINYXML_ELEMENT) c.elements.push_back(k->Value());
    if (k->Type() == TiXmlNode::TINYXML_COMMENT) ++c.comments;
    walk(k, c);
  }
}
XmlCount parse_xml(const std::string& text, const std::string& what) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  EXPECT_FALSE(doc.Error()) << what << ": " << doc.ErrorDesc();
  XmlCount c;
  walk(&doc, c);
  return c;
}

class HostileNames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(run());
    const CommandRun r =
        run_rdopt("solve --problem " + kProblem + " --structures 12 --workers 1 --seed 1 --out " + run().string());
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static fs::path run() { return scratch("hostile-run"); }
};

// report.html holds each name only escaped: no name's markup is in the page,
// and its JSON data has no "</script" or "<!--" to end or confuse its element.
TEST_F(HostileNames, ReachTheReportAsTextOnly) {
  const std::string html = slurp(run() / "report.html");
  for (const std::string& raw : {std::string("<img/src=x"), std::string("<img src=x"), std::string("<svg/onload"),
                                 std::string("<x/>"), std::string("<script>alert"), std::string("<!--<script")}) {
    EXPECT_EQ(html.find(raw), std::string::npos) << raw;
  }
  EXPECT_NE(html.find("&lt;img/src=x/onerror=alert(1)&gt;"), std::string::npos);           // the design table
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(4)&gt;&amp;amp;"), std::string::npos);  // the workcell's row
  const std::size_t data = html.find("id=\"rdopt-data\">"), end = html.find("</script>", data);
  ASSERT_NE(data, std::string::npos);
  const std::string json = html.substr(data, end - data);
  EXPECT_EQ(json.find('<', 1), std::string::npos);
  EXPECT_NE(json.find("\\u003cimg/src=x/onerror=alert(1)\\u003e"), std::string::npos);
  // The pictures are XML with the names as text.
  parse_xml(slurp(run() / "front.svg"), "front.svg");
  for (const auto& f : fs::directory_iterator(run() / "designs")) parse_xml(slurp(f.path()), f.path().string());
}

// The design with every hostile module, in every format: each file parses
// back with one comment and none of the names' elements; MuJoCo loads the
// MJCF and the URDF, and names the keyframes as the targets are named.
TEST_F(HostileNames, ReachEveryExportAsText) {
  // The front's first design with all three module types.
  const nlohmann::json front = nlohmann::json::parse(slurp(run() / "front.json"));
  int index = -1;
  for (std::size_t i = 0; i < front.at("designs").size() && index < 0; ++i) {
    const std::string modules = front["designs"][i].at("modules");
    bool all = true;
    for (const std::string& m : kModules) all = all && modules.find(m) != std::string::npos;
    if (all) index = static_cast<int>(i);
  }
  ASSERT_GE(index, 0) << "no front design has every module type";
  const fs::path urdf = scratch("hostile.urdf"), mjcf = scratch("hostile.xml"), srdf = scratch("hostile.srdf");
  for (const fs::path& out : {urdf, mjcf, srdf}) {
    const CommandRun r =
        run_rdopt("export " + run().string() + " --index " + std::to_string(index) + " -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const XmlCount c = parse_xml(slurp(out), out.string());
    EXPECT_EQ(c.comments, 1) << out;
    for (const std::string& e : c.elements) EXPECT_NE(e, "x") << out << ": the comment's name made an element";
    EXPECT_NE(slurp(out).find("&#45;"), std::string::npos) << out << ": '--' written into the comment";
  }
  MujocoModel m(slurp(mjcf));
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(m.model().nkey, static_cast<int>(kTargets.size()));
  for (int k = 0; k < m.model().nkey; ++k) {
    const std::string& name = kTargets[static_cast<std::size_t>(k)];  // prefixed where it starts with no letter
    EXPECT_EQ(std::string(mj_id2name(&m.model(), mjOBJ_KEY, k)), std::isalpha(name[0]) ? name : "target_" + name);
  }
  EXPECT_GE(mj_name2id(&m.model(), mjOBJ_GEOM, kObstacle.c_str()), 0) << "the obstacle keeps its name";
  MujocoModel u(slurp(urdf), ".urdf");
  EXPECT_TRUE(u.ok()) << u.error();
  const std::string states = slurp(srdf);
  EXPECT_NE(states.find("name=\"t&amp;3 &quot;q&quot; 'r'\""), std::string::npos) << states;
  // rdopt urdf takes the names on the command line alike.
  const std::string modules = kModules[1] + " " + kModules[2] + " " + kModules[0];
  const CommandRun direct = run_rdopt("urdf --problem " + kProblem + " --modules=" + sh_quote(modules) +
                                      " --lengths 0.2,0.1,0.3 -o " + urdf.string());
  ASSERT_EQ(direct.code, 0) << direct.err;
  parse_xml(slurp(urdf), "rdopt urdf");
}

// A run in a folder whose name holds a quote, blanks and a command
// substitution: the resume command show prints, pasted into sh, names that
// folder as one word and runs nothing else.
TEST(HostileFolder, TheResumeCommandShowPrintsRunsAsShown) {
  const fs::path base = scratch("quoted");
  fs::remove_all(base);
  fs::create_directories(base);
  const fs::path dir = base / "it's $(touch pwned) `touch pwned2`";
  const pid_t pid = spawn_rdopt("solve --problem problems/arm.yaml --time 60 --seed 3 --out " + sh_quote(dir.string()),
                                scratch("quoted.log"));
  const int status = kill_once_stored(pid, dir, 40000);
  ASSERT_TRUE(WIFSIGNALED(status)) << slurp(scratch("quoted.log"));
  const CommandRun shown = run_rdopt("show " + sh_quote(dir.string()));
  const std::string marker = "continue it with: ";
  const std::size_t at = (shown.out + shown.err).find(marker);
  ASSERT_NE(at, std::string::npos) << shown.out << shown.err;
  std::string command = (shown.out + shown.err).substr(at + marker.size());
  command = command.substr(0, command.find('\n'));
  // The words sh reads from it, one per line, in the base folder (where a
  // substitution would leave its file).
  const CommandRun words = run_rdopt("set -- " + command + "; printf '%s\\n' \"$@\"", base.string(), false);
  EXPECT_EQ(words.out, "rdopt\nsolve\n--resume\n" + dir.string() + "\n") << command;
  EXPECT_FALSE(fs::exists(base / "pwned"));
  EXPECT_FALSE(fs::exists(base / "pwned2"));
  fs::remove_all(base);
}

}  // namespace
}  // namespace rdopt::testing::cli
