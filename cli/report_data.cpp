#include "cli/report_data.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "rdopt/model/robot_model.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/front/representatives.hpp"

namespace rdopt::cli {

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
constexpr std::size_t kCarried = 5000, kListed = 50;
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
          {"sign", model::axis_sign(problem.axis)},
          {"p_WB", vec(problem.X_WB.translation())},
          {"R_WB", rows(problem.X_WB.linear())},
          {"target_count", problem.targets.size()},
          {"targets", targets}};
}

// Each module type's steps, as model/module.hpp walks them.
json catalog_json(const model::Catalog& catalog) {
  json out = json::array();
  for (model::ModuleType t : catalog.types()) {
    const model::ModuleSpec& m = catalog[t];
    json steps = json::array();
    for (const model::Step& st : m.steps) {
      switch (st.kind) {
        case model::Step::Kind::kTranslate:
          steps.push_back({{"k", "t"}, {"f", st.fraction}});
          break;
        case model::Step::Kind::kOffset:
          steps.push_back({{"k", "o"}, {"v", vec(st.vector)}});
          break;
        case model::Step::Kind::kRotate:
          steps.push_back({{"k", "r"}, {"R", rows(st.rotation)}});
          break;
        case model::Step::Kind::kRevolute:
          steps.push_back({{"k", "R"}, {"a", vec(st.vector)}});
          break;
        case model::Step::Kind::kPrismatic:
          steps.push_back({{"k", "P"}, {"a", vec(st.vector)}});
          break;
      }
    }
    out.push_back({{"name", m.name}, {"colour", model::module_colour(catalog, t)}, {"dof", m.dof()}, {"steps", steps}});
  }
  return out;
}

}  // namespace

std::string urdf_name(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "d%04zu.urdf", i);
  return buf;
}

std::string report_data_json(const problems::Problem& problem, const solver::RunResult& front,
                             const std::vector<std::size_t>& reps, const std::set<std::string>& urdfs,
                             const ReportDataOptions& options) {
  std::vector<std::string> label(front.designs.size());
  for (std::size_t k = 0; k < reps.size(); ++k) label[reps[k]] = solver::representative_label(k);
  const std::vector<std::size_t> carried = carried_targets(problem.targets.size());
  std::size_t joint_values = 0, error_values = 0;
  for (const auto& d : front.designs) {
    // A target's entry costs about one value more than its joints ("[]," of a 0-DOF design).
    for (std::size_t t : carried)
      joint_values += t < d.targets.size() ? static_cast<std::size_t>(d.targets[t].q.size()) + 1 : 0;
    error_values += carried.size();
  }
  const bool all_q = joint_values <= options.max_joint_values;
  const bool all_errors = error_values <= options.max_error_values;
  json designs = json::array();
  for (std::size_t i = 0; i < front.designs.size(); ++i) {
    const solver::DesignResult& d = front.designs[i];
    json types = json::array(), lengths = json::array(), errors = json::array(), q = json::array();
    bool prismatic = false;
    for (std::size_t m = 0; m < d.design.types.size(); ++m) {
      const model::ModuleSpec& spec = (*front.catalog)[d.design.types[m]];
      types.push_back(model::index(d.design.types[m]));
      lengths.push_back(rounded(d.design.lengths[m]));
      for (int k = 0; k < spec.dof(); ++k) prismatic = prismatic || !spec.is_revolute(k);
    }
    for (std::size_t c : carried) {
      if (c >= d.targets.size()) break;
      const solver::TargetResult& t = d.targets[c];
      errors.push_back(rounded(t.error));
      json qt = json::array();
      for (Eigen::Index j = 0; j < t.q.size(); ++j) qt.push_back(rounded(t.q[j]));
      q.push_back(qt);
    }
    json entry = {{"i", i},
                  {"t", types},
                  {"L", lengths},
                  {"et", d.e_task},
                  {"ed", d.e_design},
                  {"dof", front.catalog->joint_count(d.design.types)},
                  {"prismatic", prismatic},
                  {"err", all_errors || !label[i].empty() ? errors : json(nullptr)},
                  {"q", all_q || !label[i].empty() ? q : json(nullptr)}};
    if (!label[i].empty()) entry["rep"] = label[i];
    if (urdfs.count(urdf_name(i))) entry["urdf"] = "urdf/" + urdf_name(i);
    designs.push_back(std::move(entry));
  }
  const json data = {{"problem", problem_json(problem, carried)},
                     {"catalog", catalog_json(*front.catalog)},
                     {"reference_point", {front.reference_point[0], front.reference_point[1]}},
                     {"all_joint_vectors", all_q},
                     {"designs", designs}};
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

}  // namespace rdopt::cli
