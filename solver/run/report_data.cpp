#include "rdopt/solver/run/report_data.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/obstacle.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/front/representatives.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {

namespace {

using nlohmann::json;

// Six significant digits: what the page shows and draws with (the E values
// keep every digit, so the page's numbers are front.json's).
double rounded(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return std::strtod(buf, nullptr);
}

json vec(const Eigen::Vector3d& v) { return json::array({rounded(v.x()), rounded(v.y()), rounded(v.z())}); }

json rows(const Eigen::Matrix3d& R) {
  json out = json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.push_back(rounded(R(r, c)));
  }
  return out;
}

// The targets the page carries (indices into the problem's): all of them,
// or of a large set the first ones (the detail panel lists them) and evenly
// spaced ones up to kCarried (the 3-D view draws some of them at once).
constexpr std::size_t kCarried = 5000, kListed = 50, kDrawn = 64;
std::vector<std::size_t> carried_targets(std::size_t T) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < T && t < kListed; ++t) out.push_back(t);
  if (T <= kCarried) {
    for (std::size_t t = kListed; t < T; ++t) out.push_back(t);
    return out;
  }
  for (std::size_t k = 0; k < kCarried - kListed; ++k) {
    const std::size_t t = kListed + k * (T - kListed) / (kCarried - kListed);
    if (t > out.back()) out.push_back(t);
  }
  return out;
}

// The carried targets (positions in carried_targets) whose poses the 3-D
// view draws at once: every one, or kDrawn evenly spaced ones.
std::vector<std::size_t> drawn_targets(std::size_t carried) {
  const std::size_t every = std::max<std::size_t>(1, (carried + kDrawn - 1) / kDrawn);
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < carried; k += every) out.push_back(k);
  return out;
}

json problem_json(const problems::Problem& problem, const std::vector<std::size_t>& carried) {
  json targets = json::array();
  for (std::size_t i : carried) {
    const problems::Target& t = problem.targets[i];
    json entry = {{"i", i}, {"name", t.name}, {"kind", model::to_string(t.kind)}, {"p", vec(t.X_WT.translation())}};
    if (t.kind == model::TargetKind::kPose) entry["R"] = rows(t.X_WT.linear());
    if (t.kind == model::TargetKind::kAxis) entry["axis"] = vec(t.axis);
    targets.push_back(std::move(entry));
  }
  return {{"name", problem.name},
          {"p_WB", vec(problem.X_WB.translation())},
          {"target_count", problem.targets.size()},
          {"drawn", drawn_targets(carried.size())},
          {"targets", targets}};
}

// The workcell as the 3-D view draws it: each obstacle's surface
// (model::surface_mesh; a plane as the square of it under the targets and
// the root), its vertices 3 values each and its triangles 3 indices each;
// the clearance and whether links keep it from each other.
json workcell_json(const problems::Problem& problem) {
  Eigen::AlignedBox3d box(problem.X_WB.translation());
  for (const problems::Target& t : problem.targets) box.extend(t.X_WT.translation());
  const double half = std::max(0.3, 0.75 * box.diagonal().norm());
  json obstacles = json::array();
  for (const model::Obstacle& o : problem.workcell.obstacles) {
    const model::SurfaceMesh m = model::surface_mesh(o, box.center(), half);
    json v = json::array(), f = json::array();
    for (const Eigen::Vector3d& p : m.vertices) {
      for (int k = 0; k < 3; ++k) v.push_back(rounded(p[k]));
    }
    for (const auto& t : m.triangles) {
      for (int k : t) f.push_back(k);
    }
    obstacles.push_back({{"name", o.name}, {"shape", model::shape_name(o.shape)}, {"v", v}, {"f", f}});
  }
  return {{"obstacles", obstacles},
          {"clearance", problem.workcell.clearance},
          {"self_collision", problem.workcell.self_collision}};
}

// Each module type's name, colour and how the 3-D view marks its joint: "R"
// (a ball at the joint), "P" (its last joint slides: a block, the sliding
// part thinner) or "" (no joint).
json catalog_json(const model::Catalog& catalog) {
  json out = json::array();
  for (model::ModuleType t : catalog.types()) {
    const model::ModuleSpec& m = catalog[t];
    const std::string joint = m.dof() == 0 ? "" : m.is_revolute(m.dof() - 1) ? "R" : "P";
    out.push_back({{"name", m.name}, {"colour", model::module_colour(catalog, t)}, {"dof", m.dof()}, {"joint", joint}});
  }
  return out;
}

// The design drawn at q, as the pictures draw it (model::module_frames): the
// root, then each module's joint centre and distal end, 3 values a point.
json pose_points(const model::Chain& chain, const Eigen::VectorXd& q) {
  json out = json::array();
  auto push = [&](const Eigen::Vector3d& p) {
    for (int k = 0; k < 3; ++k) out.push_back(rounded(p[k]));
  };
  push(chain.X_WB().translation());
  for (const model::ModuleFrames& f : model::module_frames(chain, q)) {
    push(f.joint.translation());
    push(f.distal.translation());
  }
  return out;
}

}  // namespace

std::string urdf_name(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "d%04zu.urdf", i);
  return buf;
}

namespace {

// A design's entry: its per-target errors if `full_errors`; its poses at
// the carried targets `posed` marks if `poses` (null elsewhere).
json design_json(const problems::Problem& problem, const DesignResult& d, const std::vector<std::size_t>& carried,
                 bool full_errors, bool full_poses, const std::vector<bool>& posed) {
  const model::Catalog& catalog = *problem.catalog;
  json types = json::array(), lengths = json::array(), errors = json::array(), poses = json::array();
  json closest = json::array();  // at the posed targets: [distance, link, other], or null
  bool prismatic = false;
  for (std::size_t m = 0; m < d.design.types.size(); ++m) {
    const model::ModuleSpec& spec = catalog[d.design.types[m]];
    types.push_back(model::index(d.design.types[m]));
    lengths.push_back(rounded(d.design.lengths[m]));
    for (int k = 0; k < spec.dof(); ++k) prismatic = prismatic || !spec.is_revolute(k);
  }
  const model::Chain chain = problem.make_chain(d.design);
  for (std::size_t k = 0; k < carried.size() && carried[k] < d.targets.size(); ++k) {
    if (full_errors) errors.push_back(rounded(d.targets[carried[k]].error));
    if (full_poses) poses.push_back(posed[k] ? pose_points(chain, d.targets[carried[k]].q) : json(nullptr));
    const std::optional<ClosestPair>& c = d.targets[carried[k]].closest;
    if (full_poses) closest.push_back(posed[k] && c ? json::array({rounded(c->distance), c->link, c->other}) : json());
  }
  return {{"t", types},
          {"L", lengths},
          {"et", d.e_task},
          {"ed", d.e_design},
          {"dof", catalog.joint_count(d.design.types)},
          {"prismatic", prismatic},
          {"err", full_errors ? errors : json(nullptr)},
          {"x", full_poses ? poses : json(nullptr)},
          {"cp", full_poses && !problem.workcell.empty() ? closest : json(nullptr)}};
}

}  // namespace

std::string report_data_json(const problems::Problem& problem, const RunResult& front,
                             const std::vector<std::size_t>& reps, const std::vector<std::size_t>& listed,
                             const std::set<std::string>& urdfs, const ReportDataOptions& options) {
  std::vector<std::string> label(front.designs.size());
  for (std::size_t k = 0; k < reps.size(); ++k) label[reps[k]] = representative_label(k);
  const std::vector<std::size_t> carried = carried_targets(problem.targets.size());
  std::size_t pose_values = 0, error_values = 0;
  for (std::size_t i : listed) {
    const DesignResult& d = front.designs[i];
    // A pose: the root and two points a module, 3 values each.
    for (std::size_t t : carried) pose_values += t < d.targets.size() ? 3 * (1 + 2 * d.design.types.size()) : 0;
  }
  for (const auto& d : front.designs) error_values += std::min(carried.size(), d.targets.size());
  const bool listed_poses = pose_values <= options.max_pose_values;
  const bool all_errors = error_values <= options.max_error_values;
  std::vector<bool> posed(front.designs.size(), false);
  if (listed_poses)
    for (std::size_t i : listed) posed[i] = true;
  // Past the budget the representatives' poses at the targets the panel
  // lists and the view draws at once, a few hundred in all.
  std::vector<bool> every_target(carried.size(), true), shown_targets(carried.size(), false);
  for (std::size_t k = 0; k < carried.size() && k < kListed; ++k) shown_targets[k] = true;
  for (std::size_t k : drawn_targets(carried.size())) shown_targets[k] = true;
  json designs = json::array();
  for (std::size_t i = 0; i < front.designs.size(); ++i) {
    const bool rep = !label[i].empty();
    json entry = design_json(problem, front.designs[i], carried, all_errors || rep, posed[i] || rep,
                             posed[i] ? every_target : shown_targets);
    entry["i"] = i;
    if (rep) entry["rep"] = label[i];
    if (urdfs.count(urdf_name(i))) entry["urdf"] = "urdf/" + urdf_name(i);
    if (problem.has_torque_limits()) {  // its largest load (docs/spec.md, "Loads"); null: no joint limited
      const std::optional<double> load = max_load(problem, front.designs[i]);
      entry["load"] = load ? json(rounded(*load)) : json(nullptr);
    }
    if (!problem.workcell.empty()) {  // its least distance of a closest pair (null: no pair was measured)
      const std::optional<double> clearance = front.designs[i].clearance();
      entry["cl"] = clearance ? json(rounded(*clearance)) : json(nullptr);
    }
    designs.push_back(std::move(entry));
  }
  json data = {{"problem", problem_json(problem, carried)},
               {"catalog", catalog_json(*front.catalog)},
               {"reference_point", {front.reference_point[0], front.reference_point[1]}},
               {"listed_poses", listed_poses},
               {"designs", designs}};
  if (problem.has_torque_limits()) data["loads"] = true;  // the points' colours by load (app.js)
  if (!problem.workcell.empty()) data["workcell"] = workcell_json(problem);
  // In a <script> element no "</script" or "<!--" may appear: '<', '>' and
  // '&' (in JSON only inside strings) are written as \u escapes.
  const std::string raw = data.dump();
  std::string text;
  text.reserve(raw.size());
  for (char c : raw) {
    if (c == '<')
      text += "\\u003c";
    else if (c == '>')
      text += "\\u003e";
    else if (c == '&')
      text += "\\u0026";
    else
      text += c;
  }
  return text;
}

}  // namespace rdopt::solver
