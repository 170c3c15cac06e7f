#include "rdopt/solver/run/report.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "rdopt/solver/run/run_folder.hpp"
#include "rdopt/solver/run/pictures.hpp"
#include "rdopt/solver/run/report/assets.hpp"
#include "rdopt/solver/run/report_data.hpp"
#include "rdopt/solver/run/svg.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/solver/front/representatives.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {

namespace fs = std::filesystem;

namespace {

std::string strip_prolog(const std::string& svg) {
  const auto at = svg.find("<svg");
  return at == std::string::npos ? svg : svg.substr(at);
}

const char* kStyle = R"(body{font-family:DejaVu Sans,Arial,sans-serif;margin:24px;color:#222;max-width:1500px}
h1{font-size:22px;margin:0 0 6px}h2{font-size:17px;margin:26px 0 8px;border-bottom:1px solid #ddd;padding-bottom:4px}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ddd;padding:3px 7px;text-align:right}
th{background:#f3f3f3;cursor:pointer;user-select:none}th.sorted-asc:after{content:" \25B2"}th.sorted-desc:after{content:" \25BC"}
td.l,th.l{text-align:left}table.summary td:first-child{text-align:left;color:#555}tr.rep td{background:#fff4f4}
.note{color:#555;font-size:13px}.pics div{margin:6px 0 14px}svg{max-width:100%;height:auto}
code{background:#f5f5f5;padding:1px 4px})";

const char* kScript = R"(<script>
(function(){
  var t=document.getElementById('designs');
  var ths=t.tHead.rows[0].cells;
  for(var i=0;i<ths.length;i++)(function(c){ths[c].addEventListener('click',function(){
    var rows=Array.prototype.slice.call(t.tBodies[0].rows);
    var asc=!ths[c].classList.contains('sorted-asc');
    for(var k=0;k<ths.length;k++)ths[k].classList.remove('sorted-asc','sorted-desc');
    ths[c].classList.add(asc?'sorted-asc':'sorted-desc');
    rows.sort(function(a,b){var x=a.cells[c].getAttribute('data-v')||a.cells[c].textContent,
      y=b.cells[c].getAttribute('data-v')||b.cells[c].textContent,nx=parseFloat(x),ny=parseFloat(y);
      var r=(!isNaN(nx)&&!isNaN(ny))?nx-ny:x.localeCompare(y);return asc?r:-r;});
    rows.forEach(function(r){t.tBodies[0].appendChild(r);});
  });})(i);
  document.body.setAttribute('data-ready','1');
})();
</script>)";

// The table's errors per target: each of a few targets; of many, the
// largest and the median (front.json has every one).
std::string target_errors(const DesignResult& d) {
  constexpr std::size_t kListed = 12;
  std::string out;
  if (d.targets.size() <= kListed) {
    for (const auto& t : d.targets) out += model::fixed(t.error, 3) + " ";
    return out;
  }
  std::vector<double> e;
  for (const auto& t : d.targets) e.push_back(t.error);
  std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2), e.end());
  const double median = e[e.size() / 2], largest = *std::max_element(e.begin(), e.end());
  return "median " + model::fixed(median, 3) + ", largest " + model::fixed(largest, 3) + " of " +
         std::to_string(e.size());
}

}  // namespace

const std::map<std::string, UrdfFiles>& urdf_files_names() {
  static const std::map<std::string, UrdfFiles> names = {
      {"all", UrdfFiles::kAll}, {"representatives", UrdfFiles::kRepresentatives}, {"none", UrdfFiles::kNone}};
  return names;
}

std::vector<std::size_t> table_rows(const std::vector<std::size_t>& inside, const std::vector<int>& rep_of) {
  if (inside.size() <= kTableRows) return inside;
  std::set<std::size_t> pick;
  std::vector<std::size_t> others;
  for (std::size_t i : inside) {
    if (rep_of[i] >= 0) {
      pick.insert(i);
    } else {
      others.push_back(i);
    }
  }
  const std::size_t room = kTableRows > pick.size() ? kTableRows - pick.size() : 0;
  for (std::size_t k = 0; k < room; ++k) pick.insert(others[k * others.size() / room]);
  return {pick.begin(), pick.end()};
}

namespace {

// front.svg, and front.png if `rasterise` makes one; the plot's SVG.
std::string write_front_plot(const fs::path& dir, const problems::Problem& problem, const RunResult& front,
                             const std::vector<TrialRecord>& trials, const std::vector<std::size_t>& reps,
                             const std::string& title, const ReportInfo& info) {
  const std::string plot =
      front_plot_svg(problem, trials, front, reps, "Front of " + title, {.twin = info.twin ? &*info.twin : nullptr});
  write_file_atomic(dir / "front.svg", plot);
  const fs::path png = dir / "front.png", png_tmp = dir / "front.png.tmp";
  std::error_code ec;
  if (info.rasterise && info.rasterise(dir / "front.svg", png_tmp)) {
    fs::rename(png_tmp, png, ec);
  } else {
    fs::remove(png_tmp, ec);
  }
  return plot;
}

// designs/(A).svg ...: each representative in every target pose.
std::vector<std::string> write_design_pictures(const fs::path& dir, const problems::Problem& problem,
                                               const RunResult& front, const std::vector<std::size_t>& reps) {
  fs::create_directories(dir / "designs");
  std::vector<std::string> pictures;
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const std::string label = representative_label(k);
    pictures.push_back(robot_svg(problem, front.designs[reps[k]], "(" + label + ")"));
    write_file_atomic(dir / "designs" / (label + ".svg"), pictures.back(), Durability::kUnsynced);
  }
  return pictures;
}

// urdf/: the URDF of every design inside the reference box that `info.urdf`
// asks for (an earlier report's others removed); the names written.
std::set<std::string> write_urdfs(const fs::path& dir, const problems::Problem& problem, const RunResult& front,
                                  const std::vector<std::size_t>& inside_box, const std::vector<int>& rep_of,
                                  UrdfFiles which) {
  fs::create_directories(dir / "urdf");
  std::set<std::string> urdfs;
  for (std::size_t i : inside_box) {
    if (which == UrdfFiles::kAll || (which == UrdfFiles::kRepresentatives && rep_of[i] >= 0)) {
      const model::ExportOptions uo = problem.export_options("rdopt_" + problem.name + "_" + std::to_string(i));
      write_file_atomic(dir / "urdf" / urdf_name(i), model::to_urdf(problem.make_chain(front.designs[i].design), uo),
                        Durability::kUnsynced);
      urdfs.insert(urdf_name(i));
    }
  }
  for (const auto& entry : fs::directory_iterator(dir / "urdf")) {
    if (entry.path().extension() == ".urdf" && !urdfs.count(entry.path().filename().string())) fs::remove(entry.path());
  }
  // The obstacles for ROS tools, beside the robots (docs/spec.md, "Obstacles").
  if (!problem.workcell.obstacles.empty()) {
    write_workcell_urdf(dir / "urdf" / "workcell.urdf", problem.workcell, "rdopt_" + problem.name + "_workcell");
  }
  return urdfs;
}

// The designs table's rows.
// A design's largest load as a table cell after its E_design, where the
// problem has torque limits (docs/spec.md, "Loads"); else nothing.
std::string load_cell(const problems::Problem& problem, const DesignResult& d) {
  if (!problem.has_torque_limits()) return "";
  const std::optional<double> load = max_load(problem, d);
  return "</td><td data-v=\"" + (load ? model::format_number(*load) : std::string("0")) + "\">" +
         (load ? model::fixed(*load, 3) : std::string("-"));
}

// A design's least clearance (its closest pairs' least distance) in mm as a
// cell after the load, where the problem has a workcell; else nothing.
std::string clearance_cell(const problems::Problem& problem, const DesignResult& d) {
  if (problem.workcell.empty()) return "";
  const std::optional<double> c = d.clearance();
  return "</td><td data-v=\"" + (c ? model::format_number(*c) : std::string("0")) + "\">" +
         (c ? model::fixed(1000 * *c, 1) : std::string("-"));
}

std::string design_rows(const problems::Problem& problem, const RunResult& front,
                        const std::vector<std::size_t>& listed, const std::vector<int>& rep_of,
                        const std::set<std::string>& urdfs) {
  std::string rows;
  for (std::size_t i : listed) {
    const auto& d = front.designs[i];
    const bool urdf = urdfs.count(urdf_name(i)) > 0;
    std::string lengths;
    for (double l : d.design.lengths) lengths += model::fixed(l, 3) + " ";
    const std::string errors = target_errors(d);
    const std::string label = rep_of[i] >= 0 ? "(" + representative_label(rep_of[i]) + ")" : "";
    rows += std::string("<tr") + (rep_of[i] >= 0 ? " class=\"rep\"" : "") + "><td>" + std::to_string(i) +
            "</td><td class=\"l\">" + label + "</td><td class=\"l\">" + Svg::escape(problem.format(d.design.types)) +
            "</td><td>" + std::to_string(problem.catalog->joint_count(d.design.types)) + "</td><td class=\"l\">" +
            lengths + "</td><td data-v=\"" + model::format_number(d.e_task) + "\">" + model::fixed(d.e_task, 4) +
            "</td><td data-v=\"" + model::format_number(d.e_design) + "\">" + model::fixed(d.e_design, 4) +
            load_cell(problem, d) + clearance_cell(problem, d) + "</td><td class=\"l\">" + errors +
            "</td><td class=\"l\">" +
            (urdf ? "<a href=\"urdf/" + urdf_name(i) + "\">" + urdf_name(i) + "</a>"
                  : "<code>rdopt export . --index " + std::to_string(i) + " -o " + urdf_name(i) + "</code>") +
            "</td></tr>\n";
  }
  return rows;
}

// "3 obstacles (shelf, back, floor), clearance 0.01 m, self-collision on".
std::string workcell_summary(const model::Workcell& w) {
  std::string names;
  for (const model::Obstacle& o : w.obstacles) names += (names.empty() ? "" : ", ") + o.name;
  const std::size_t n = w.obstacles.size();
  return std::to_string(n) + (n == 1 ? " obstacle" : " obstacles") + (n ? " (" + names + ")" : "") + ", clearance " +
         model::format_number(w.clearance) + " m, self-collision " + (w.self_collision ? "on" : "off");
}

// The run's summary table.
std::string summary_rows(const problems::Problem& problem, const RunResult& front, const ReportInfo& info,
                         std::size_t inside) {
  std::string summary;
  auto row = [&](const std::string& k, const std::string& v) {
    summary += "<tr><td>" + k + "</td><td class=\"l\">" + v + "</td></tr>\n";
  };
  row("task", Svg::escape(problem.name + (problem.description.empty() ? "" : " - " + problem.description)));
  row("problem file", "<code>" + Svg::escape(problem.source) + "</code>");
  row("method", Svg::escape(info.method));
  row("budget", Svg::escape(info.budget));
  row("seed", std::to_string(info.seed));
  row("wall time", model::fixed(front.wall_time_s, 1) + " s");
  row("evaluations", std::to_string(front.evaluations) +
                         (info.method == "hybrid" || info.method == "enumerate" ? " structures" : " designs"));
  row("front",
      std::to_string(front.designs.size()) + " designs, " + std::to_string(inside) + " inside the reference box");
  row("hypervolume", model::fixed(front.hypervolume, 4) + " (reference point " +
                         model::fixed(front.reference_point[0], 1) + ", " + model::fixed(front.reference_point[1], 1) +
                         ")" +
                         (info.reference_hypervolume
                              ? ", " + model::fixed(100.0 * front.hypervolume / *info.reference_hypervolume, 2) +
                                    " % of the reference front's " + model::fixed(*info.reference_hypervolume, 4)
                              : ""));
  if (!problem.workcell.empty()) row("workcell", Svg::escape(workcell_summary(problem.workcell)));
  if (info.twin) row("against", Svg::escape(twin_summary(*info.twin)));
  return summary;
}

// The representatives' pictures with their links.
std::string pictures_html(const std::vector<std::string>& pictures, const std::vector<std::size_t>& reps,
                          const std::set<std::string>& urdfs) {
  std::string pics;
  for (std::size_t k = 0; k < pictures.size(); ++k) {
    pics += "<div id=\"rep-" + representative_label(k) + "\">" + strip_prolog(pictures[k]) + "<br>" +
            (urdfs.count(urdf_name(reps[k]))
                 ? "<a href=\"urdf/" + urdf_name(reps[k]) + "\">URDF of (" + representative_label(k) + ")</a> &middot; "
                 : "") +
            "<a href=\"designs/" + representative_label(k) + ".svg\">picture</a></div>\n";
  }
  return pics;
}

// The explorer's frame; app.js fills it from the page's data.
constexpr const char* kExplorer =
    "<h2>Explore the front</h2>\n<p class=\"note\">Hover a point for its numbers; click it for the design, its "
    "errors and a 3-D view in every target pose; wheel to zoom, drag to pan; the boxes filter by DOF and family. "
    "Every design of the front is here (black rings: the representatives); a table row selects its design too.</p>\n"
    "<div id=\"explorer\"><div class=\"left\"><div id=\"front-filters\"></div><svg id=\"front-plot\" "
    "xmlns=\"http://www.w3.org/2000/svg\"></svg><div class=\"small\"><span id=\"front-count\"></span> &middot; "
    "double-click the plot or <button id=\"front-reset\">reset the zoom</button></div></div>\n"
    "<div id=\"detail\"><h3 id=\"detail-title\"></h3><table class=\"summary\">"
    "<tr><td>E_task</td><td class=\"l\" id=\"detail-etask\"></td></tr>"
    "<tr><td>E_design</td><td class=\"l\" id=\"detail-edesign\"></td></tr>"
    "<tr><td>DOF</td><td class=\"l\" id=\"detail-dof\"></td></tr>"
    "<tr><td>lengths [m]</td><td class=\"l\" id=\"detail-lengths\"></td></tr>"
    "<tr id=\"detail-load-row\" style=\"display:none\"><td>largest load</td><td class=\"l\" "
    "id=\"detail-load\"></td></tr>"
    "<tr id=\"detail-clear-row\" style=\"display:none\"><td>least clearance</td><td class=\"l\" "
    "id=\"detail-clear\"></td></tr>"
    "<tr><td>error per target</td><td class=\"l\" id=\"detail-errors\"></td></tr>"
    "<tr><td>URDF</td><td class=\"l\" id=\"detail-urdf\"></td></tr></table>\n"
    "<div id=\"detail-targets\"></div><div id=\"detail-3d\"></div><p class=\"small\" id=\"detail-3d-note\"></p>"
    "</div></div>\n<div id=\"front-tip\"></div>\n";

}  // namespace

void write_report(const fs::path& dir, const problems::Problem& problem, const RunResult& front,
                  const std::vector<TrialRecord>& trials, const ReportInfo& info) {
  const std::vector<std::size_t> reps = representatives(front);
  const std::string title =
      problem.name + " - " + info.method + " (" + info.budget + ", seed " + std::to_string(info.seed) + ")";
  const std::string plot = write_front_plot(dir, problem, front, trials, reps, title, info);
  const std::vector<std::string> pictures = write_design_pictures(dir, problem, front, reps);
  std::vector<int> rep_of(front.designs.size(), -1);
  for (std::size_t k = 0; k < reps.size(); ++k) rep_of[reps[k]] = static_cast<int>(k);
  std::vector<std::size_t> inside_box;
  for (std::size_t i = 0; i < front.designs.size(); ++i) {
    const auto& d = front.designs[i];
    if (d.e_task < front.reference_point[0] && d.e_design < front.reference_point[1]) inside_box.push_back(i);
  }
  const std::set<std::string> urdfs = write_urdfs(dir, problem, front, inside_box, rep_of, info.urdf);
  const std::size_t inside = inside_box.size();
  const std::vector<std::size_t> listed = table_rows(inside_box, rep_of);
  const std::string banner =
      info.complete
          ? ""
          : "<div class=\"banner\" id=\"interrupted\"><b>This run was interrupted</b>: what follows is its last "
            "snapshot, not a finished front. <code>" +
                Svg::escape(info.resume_command) + "</code> continues it.</div>\n";
  const std::string scripts = "<script type=\"application/json\" id=\"rdopt-data\">" +
                              report_data_json(problem, front, reps, listed, urdfs) + "</script>\n<script>" +
                              assets::three_js() + "</script>\n<script>" + assets::orbit_controls_js() +
                              "</script>\n<script>" + assets::app_js() + "</script>\n";
  const std::string html =
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rdopt: " + Svg::escape(title) +
      "</title><style>" + kStyle + assets::app_css() + "</style></head>\n<body>\n" + banner +
      "<h1>rdopt run: " + Svg::escape(title) + "</h1>\n" +
      "<p class=\"note\">Designs trade the task error E_task (sum over the targets of the pose error |e| = "
      "sqrt(|dp|^2 + angle^2), metres and radians) against the design cost E_design (degrees of freedom + total "
      "length in metres). Both are minimised; the front holds the designs no other design beats in both.</p>\n"
      "<table class=\"summary\">" +
      summary_rows(problem, front, info, inside) + "</table>\n" + kExplorer +
      "<h2>Front and every evaluated design</h2>\n" + strip_prolog(plot) +
      "<p class=\"note\">Faint points: every evaluated design, light (early) to dark (late). Red: the front. "
      "(A), (B), ...: the representatives, the best E_task of each family (DOF, with or without a prismatic "
      "joint) on the front." +
      (info.twin ? " Grey: the Pareto designs of " + Svg::escape(info.twin->label) +
                       ", dark crosses where this problem's actuators could not hold them at their joint vectors."
                 : std::string()) +
      "</p>\n<h2>Representative designs in every target pose</h2>\n<div class=\"pics\">" +
      pictures_html(pictures, reps, urdfs) +
      "</div>\n<h2>Pareto designs inside the reference box</h2>\n<p class=\"note\">" +
      (listed.size() < inside ? "The " + std::to_string(listed.size()) + " of these " + std::to_string(inside) +
                                    " designs listed here are the representatives and evenly spaced others (all "
                                    "are in the plot above and in front.json). "
                              : std::string()) +
      "Click a column to sort, a row to "
      "explore its design. Lengths in metres, root to tip; errors per target in order.</p>\n<table "
      "id=\"designs\"><thead><tr><th>#</th><th "
      "class=\"l\">label</th><th class=\"l\">modules</th><th>DOF</th><th class=\"l\">lengths [m]</th><th>E_task</th>"
      "<th>E_design</th>" +
      (problem.has_torque_limits() ? "<th>load</th>" : "") + (problem.workcell.empty() ? "" : "<th>clear. [mm]</th>") +
      "<th class=\"l\">errors per target</th><th class=\"l\">URDF</th></tr></thead><tbody>\n" +
      design_rows(problem, front, listed, rep_of, urdfs) + "</tbody></table>\n" + kScript + "\n" + scripts +
      "</body></html>\n";
  write_file_atomic(dir / "report.html", html);
}

}  // namespace rdopt::solver
