#include "rdopt/solver/front/front_file.hpp"

#include <cstring>

#include "rdopt/model/hash.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "rdopt/model/kinematics.hpp"
#include "rdopt/problems/text_file.hpp"
#include "rdopt/solver/pareto/pareto.hpp"

namespace rdopt::solver {

using nlohmann::json;

namespace {

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

const json& field(const json& obj, const std::string& key, const std::string& where) {
  if (!obj.is_object()) bad(where, "expected an object");
  const auto it = obj.find(key);
  if (it == obj.end()) bad(where, "missing field '" + key + "'");
  return *it;
}

double number(const json& v, const std::string& where) {
  if (!v.is_number()) bad(where, "expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) bad(where, "not finite");
  return x;
}

std::vector<double> numbers(const json& v, const std::string& where) {
  if (!v.is_array()) bad(where, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(number(v[i], where + "[" + std::to_string(i) + "]"));
  }
  return out;
}

}  // namespace

namespace {

void put_f64(std::string& out, double x) {
  char b[8];
  std::memcpy(b, &x, 8);  // x86-64 and every platform rdopt builds on are little-endian
  out.append(b, 8);
}

double get_f64(const std::string& in, std::size_t at) {
  double x = 0;
  std::memcpy(&x, in.data() + 8 * at, 8);
  return x;
}

}  // namespace

namespace {

// A design's loads (docs/spec.md, "Loads"): per joint (q's order) its largest
// torque, the target (0-based) where it occurs, its effort and load (null
// where unlimited), and the design's largest load over its limited joints.
void put_loads(const std::vector<JointLoad>& loads, json& jd) {
  json out = json::array();
  std::optional<double> largest;
  for (std::size_t j = 0; j < loads.size(); ++j) {
    const JointLoad& l = loads[j];
    json e = {{"q_index", j}, {"torque", l.torque}, {"target", l.target}};
    e["effort"] = l.effort ? json(*l.effort) : json(nullptr);
    e["load"] = l.effort ? json(l.load) : json(nullptr);
    if (l.effort) largest = std::max(largest.value_or(0.0), l.load);
    out.push_back(std::move(e));
  }
  jd["loads"] = std::move(out);
  jd["max_load"] = largest ? json(*largest) : json(nullptr);
}

// A design's clearance (docs/spec.md, "Obstacles"): per target (0-based) its
// closest pair, and the least distance over them.
void put_clearance(const DesignResult& d, json& jd) {
  json out = json::array();
  for (std::size_t t = 0; t < d.targets.size(); ++t) {
    const ClosestPair& c = *d.targets[t].closest;
    out.push_back({{"target", t}, {"distance", c.distance}, {"link", c.link}, {"other", c.other}});
  }
  jd["closest"] = std::move(out);
  jd["clearance"] = *d.clearance();
}

}  // namespace

std::string to_json(const RunResult& run, TargetsFile* targets) {
  json j;
  if (!run.catalog) throw std::invalid_argument("to_json: the run has no catalog");
  j["problem"] = run.problem;
  if (!run.problem_file.empty()) j["problem_file"] = run.problem_file;
  if (!run.problem_hash.empty()) j["problem_hash"] = run.problem_hash;
  if (run.catalog != problems::paper_catalog()) j["catalog"] = run.catalog->source();
  j["method"] = run.method;
  if (!run.made_by.empty()) j["made_by"] = run.made_by;
  j["seed"] = run.seed;
  j["wall_time_s"] = run.wall_time_s;
  j["evaluations"] = run.evaluations;
  j["hypervolume"] = run.hypervolume;
  j["reference_point"] = {run.reference_point[0], run.reference_point[1]};
  // The designs are written one at a time into the header's text (the text
  // json::dump(1) gives the whole): a DOM of a large front's every joint value
  // took several times the memory of its text.
  const std::string placeholder =
      "\x01"
      "designs"
      "\x01";
  j["designs"] = placeholder;
  const std::string head = j.dump(1);
  std::string designs = run.designs.empty() ? "[]" : "[\n";
  for (std::size_t i = 0; i < run.designs.size(); ++i) {
    const DesignResult& d = run.designs[i];
    json jd;
    jd["modules"] = run.catalog->format(d.design.types);
    jd["lengths"] = d.design.lengths;
    jd["e_task"] = d.e_task;
    jd["e_design"] = d.e_design;
    jd["dof"] = run.catalog->joint_count(d.design.types);
    jd["e_length"] = model::length_cost(*run.catalog, d.design);  // E_design's length term (docs/spec.md)
    jd["pareto"] = d.pareto;
    if (!d.loads.empty()) put_loads(d.loads, jd);
    if (d.clearance()) put_clearance(d, jd);
    if (targets != nullptr) {
      jd["targets_at"] = targets->bytes.size() / 8;
      for (const TargetResult& t : d.targets) {
        put_f64(targets->bytes, t.error);
        for (Eigen::Index k = 0; k < t.q.size(); ++k) put_f64(targets->bytes, t.q[k]);
      }
    } else {
      jd["targets"] = json::array();
      for (const TargetResult& t : d.targets) {
        jd["targets"].push_back({{"q", vec(t.q)},
                                 {"error", t.error},
                                 {"position_error", t.position_error},
                                 {"angle_error", t.angle_error}});
      }
    }
    // Two levels deeper than its own dump: every line indented by two.
    const std::string text = jd.dump(1);
    designs += "  ";
    for (char c : text) {
      designs += c;
      if (c == '\n') designs += "  ";
    }
    designs += i + 1 < run.designs.size() ? ",\n" : "\n ]";
  }
  std::string text = head;
  if (targets != nullptr) {  // its size and hash are known only now
    j["targets_file"] = {{"name", targets->name},
                         {"bytes", targets->bytes.size()},
                         {"fnv1a", model::Fnv1a::to_hex(model::fnv1a(targets->bytes))},
                         {"target_count", run.designs.empty() ? 0 : run.designs.front().targets.size()}};
    text = j.dump(1);
  }
  const std::string quoted = json(placeholder).dump();
  const std::size_t at = text.find(quoted);
  return text.substr(0, at) + designs + text.substr(at + quoted.size()) + "\n";
}

namespace {

json parse_json(std::string_view text) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range (1e999)
    throw std::invalid_argument(std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace

ProblemReference result_problem(std::string_view text) {
  const json j = parse_json(text);
  const auto text_of = [&](const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
  };
  return {text_of("problem"), text_of("problem_file"), text_of("problem_hash")};
}

namespace {

// A large front's per-target values: the file the result names, its size and hash checked.
struct TargetValues {
  std::string bytes;
  std::size_t target_count = 0;
};
TargetValues read_target_values(const json& f, const TargetsReader& read_targets) {
  if (!f.is_object() || !f.contains("name") || !f["name"].is_string()) bad("targets_file", "expected its name");
  if (!read_targets) bad("targets_file", "the front's per-target values are in another file, not given");
  TargetValues out{read_targets(f["name"].get<std::string>()), 0};
  if (!f.contains("bytes") || !f["bytes"].is_number_unsigned() || f["bytes"].get<std::size_t>() != out.bytes.size()) {
    bad("targets_file", "its size is not the one the front names");
  }
  if (!f.contains("fnv1a") || f["fnv1a"] != model::Fnv1a::to_hex(model::fnv1a(out.bytes))) {
    bad("targets_file", "its content is not the one the front names (its hash differs)");
  }
  if (!f.contains("target_count") || !f["target_count"].is_number_unsigned())
    bad("targets_file", "expected target_count");
  out.target_count = f["target_count"].get<std::size_t>();
  return out;
}

// One design's targets from the values, from its "targets_at": [error, q...] per target.
std::vector<TargetResult> targets_of(const TargetValues& v, const json& at, int joints, const std::string& where) {
  if (!at.is_number_unsigned()) bad(where + ".targets_at", "expected an index");
  const std::size_t first = at.get<std::size_t>(), width = 1 + static_cast<std::size_t>(joints),
                    size = v.bytes.size() / 8;
  if (first > size || v.target_count * width > size - first)
    bad(where + ".targets_at", "past the end of the targets file");
  std::vector<TargetResult> out;
  for (std::size_t t = 0; t < v.target_count; ++t) {
    TargetResult tr;  // its position and angle errors are not stored: NaN until recomputed by FK
    tr.position_error = tr.angle_error = std::numeric_limits<double>::quiet_NaN();
    tr.error = get_f64(v.bytes, first + t * width);
    tr.q.resize(joints);
    for (int k = 0; k < joints; ++k) tr.q[k] = get_f64(v.bytes, first + t * width + 1 + static_cast<std::size_t>(k));
    if (!std::isfinite(tr.error) || !tr.q.allFinite()) bad(where + ".targets_at", "a value is not finite");
    out.push_back(std::move(tr));
  }
  return out;
}

}  // namespace

RunResult run_result_from_json(std::string_view text, const model::CatalogPtr& catalog,
                               const TargetsReader& read_targets) {
  if (!catalog) throw std::invalid_argument("run_result_from_json: no catalog");
  const json j = parse_json(text);
  const bool binary = j.is_object() && j.contains("targets_file");
  const TargetValues values = binary ? read_target_values(j["targets_file"], read_targets) : TargetValues{};
  RunResult r;
  r.catalog = catalog;
  const auto str = [&](const char* key) {
    const json& v = field(j, key, "top level");
    if (!v.is_string()) bad(key, "expected a string");
    return v.get<std::string>();
  };
  r.problem = str("problem");
  if (j.contains("problem_file") && j["problem_file"].is_string())
    r.problem_file = j["problem_file"].get<std::string>();
  if (j.contains("problem_hash") && j["problem_hash"].is_string())
    r.problem_hash = j["problem_hash"].get<std::string>();
  r.method = str("method");
  if (j.contains("made_by") && j["made_by"].is_string()) r.made_by = j["made_by"].get<std::string>();
  if (j.contains("seed") && j["seed"].is_number_unsigned()) r.seed = j["seed"].get<std::uint64_t>();
  if (j.contains("wall_time_s")) r.wall_time_s = number(j["wall_time_s"], "wall_time_s");
  if (j.contains("evaluations")) r.evaluations = static_cast<long long>(number(j["evaluations"], "evaluations"));
  if (j.contains("hypervolume")) r.hypervolume = number(j["hypervolume"], "hypervolume");
  const std::vector<double> ref = numbers(field(j, "reference_point", "top level"), "reference_point");
  if (ref.size() != 2) bad("reference_point", "expected two numbers");
  r.reference_point = {ref[0], ref[1]};
  const json& designs = field(j, "designs", "top level");
  if (!designs.is_array()) bad("designs", "expected a list");
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const std::string where = "designs[" + std::to_string(i) + "]";
    const json& jd = designs[i];
    DesignResult d;
    const json& modules = field(jd, "modules", where);
    if (!modules.is_string()) bad(where + ".modules", "expected a string");
    try {
      d.design.types = catalog->parse(modules.get<std::string>());
    } catch (const std::invalid_argument& e) {
      bad(where + ".modules", e.what());
    }
    d.design.lengths = numbers(field(jd, "lengths", where), where + ".lengths");
    d.e_task = number(field(jd, "e_task", where), where + ".e_task");
    d.e_design = number(field(jd, "e_design", where), where + ".e_design");
    if (jd.contains("pareto")) {
      if (!jd["pareto"].is_boolean()) bad(where + ".pareto", "expected true or false");
      d.pareto = jd["pareto"].get<bool>();
    }
    if (binary) {
      d.targets = targets_of(values, field(jd, "targets_at", where), catalog->joint_count(d.design.types), where);
      r.designs.push_back(std::move(d));
      continue;
    }
    const json& targets = field(jd, "targets", where);
    if (!targets.is_array()) bad(where + ".targets", "expected a list");
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const std::string tw = where + ".targets[" + std::to_string(t) + "]";
      TargetResult tr;
      const std::vector<double> q = numbers(field(targets[t], "q", tw), tw + ".q");
      tr.q = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
      tr.error = number(field(targets[t], "error", tw), tw + ".error");
      // Optional (eval --json writes them, a hand-made file may not): NaN until recomputed by FK.
      tr.position_error = tr.angle_error = std::numeric_limits<double>::quiet_NaN();
      if (targets[t].contains("position_error"))
        tr.position_error = number(targets[t]["position_error"], tw + ".position_error");
      if (targets[t].contains("angle_error")) tr.angle_error = number(targets[t]["angle_error"], tw + ".angle_error");
      d.targets.push_back(std::move(tr));
    }
    r.designs.push_back(std::move(d));
  }
  return r;
}

std::optional<std::vector<Point2>> csv_front_points(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  const auto split = [](const std::string& row) {
    std::vector<std::string> cells;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  if (!std::getline(in, line)) return std::nullopt;
  const std::vector<std::string> header = split(line);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t task = column("e_task"), design = column("e_design");
  if (task >= header.size() || design >= header.size()) return std::nullopt;
  std::vector<Point2> points;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) return std::nullopt;
    try {
      std::size_t used_task = 0, used_design = 0;
      const double t = std::stod(cells[task], &used_task), d = std::stod(cells[design], &used_design);
      if (used_task != cells[task].size() || used_design != cells[design].size()) return std::nullopt;
      if (!std::isfinite(t) || !std::isfinite(d)) return std::nullopt;
      points.push_back({t, d});
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return points;
}

namespace {

// The hypervolume of a front given as CSV, from its points.
std::optional<double> csv_front_hypervolume(const std::string& text, const Point2& reference) {
  const std::optional<std::vector<Point2>> points = csv_front_points(text);
  if (!points) return std::nullopt;
  const double hv = hypervolume(*points, reference);
  return hv > 0 ? std::optional<double>(hv) : std::nullopt;
}

}  // namespace

std::optional<double> reference_hypervolume(const problems::Problem& problem) {
  if (problem.reference_front.empty()) return std::nullopt;
  std::string text;
  try {
    text = problems::read_result_file(problem.reference_front, problems::kMaxResultBytes);
  } catch (const problems::FileError&) {
    return std::nullopt;  // a run is then quoted without a percentage
  }
  // A front of points only (a large task's, whose joint vectors would not fit
  // a repository): its hypervolume from the problem's reference point.
  const std::string& name = problem.reference_front;
  if (name.ends_with(".csv") || name.ends_with(".csv.gz")) {
    return csv_front_hypervolume(text, {problem.reference_point[0], problem.reference_point[1]});
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    const auto r = j.at("reference_point").get<std::vector<double>>();
    if (r.size() != 2 || r[0] != problem.reference_point[0] || r[1] != problem.reference_point[1]) return std::nullopt;
    const double hv = j.at("hypervolume").get<double>();
    if (!(hv > 0) || !std::isfinite(hv)) return std::nullopt;
    return hv;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace rdopt::solver
