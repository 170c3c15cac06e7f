#include "rdopt/problems/problem.hpp"

#include "rdopt/problems/catalog_file.hpp"
#include "rdopt/problems/targets_csv.hpp"
#include "rdopt/problems/text_file.hpp"
#include "rdopt/problems/workcell_file.hpp"
#include "rdopt/problems/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <locale>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "rdopt/model/hash.hpp"
#include "rdopt/model/rotation.hpp"

namespace rdopt::problems {

namespace {

// The default InputReader: the file from disk.
std::string read_from_disk(const InputFile& f) { return read_regular_file(f.path, kMaxProblemBytes); }

class Parser {
 public:
  Parser(std::string source, InputReader read)
      : r_(source), source_(std::move(source)), read_(read ? std::move(read) : InputReader(read_from_disk)) {}

  Problem parse(std::string_view text) {
    const YAML::Node root = r_.load(text, "problem file");
    hash_.update(text);
    r_.check_keys(root, "the problem",
                  {"name", "description", "root", "chain_axis", "modules", "catalog", "types", "angle_weight",
                   "reference_point", "reference_front", "targets", "targets_csv", "payload", "gravity", "obstacles",
                   "clearance", "self_collision", "tool_contact"});
    Problem p;
    p.source = source_;
    p.files.push_back(
        {"problem", std::filesystem::path(source_).filename().string(), source_, model::fnv1a(text), text.size()});
    if (auto n = r_.optional(root, "name"); n.IsDefined()) {
      if (!n.IsScalar()) r_.fail(n, "name must be a string");
      p.name = n.Scalar();
      if (std::any_of(p.name.begin(), p.name.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; })) {
        r_.fail(n, "name must not hold control characters");
      }
    } else {
      p.name = std::filesystem::path(source_).stem().string();
    }
    if (auto d = r_.optional(root, "description"); d.IsDefined()) {
      if (!d.IsScalar()) r_.fail(d, "description must be a string");
      p.description = d.Scalar();
    }
    if (auto r = r_.optional(root, "root"); r.IsDefined()) p.X_WB = r_.pose(r, "root", false);

    const YAML::Node axis = r_.require(root, "chain_axis", "the problem");
    if (!axis.IsScalar() || (axis.Scalar() != "+z" && axis.Scalar() != "-z")) {
      r_.fail(axis, "chain_axis must be +z or -z, got '" + (axis.IsScalar() ? axis.Scalar() : "?") + "'");
    }
    p.axis = model::parse_chain_axis(axis.Scalar());

    const YAML::Node modules = r_.require(root, "modules", "the problem");
    const double m = r_.number(modules, "modules");
    if (m != std::floor(m) || m < 1 || m > 64) {
      r_.fail(modules, "modules must be a whole number from 1 to 64, got " + modules.Scalar());
    }
    p.num_modules = static_cast<int>(m);
    catalog(root, p);
    loads(root, p);
    p.workcell = parse_workcell(r_, root, [&](const YAML::Node& file) {
      std::string bytes = input(file, "mesh", "mesh", p);
      return std::pair(std::move(bytes), p.files.back().path);
    });

    if (auto ref = r_.optional(root, "reference_point"); ref.IsDefined()) {
      const Eigen::VectorXd r = r_.vector(ref, 2, "reference_point");
      if (r[0] <= 0 || r[1] <= 0) r_.fail(ref, "reference_point must be positive");
      p.reference_point = {r[0], r[1]};
    }

    if (auto f = r_.optional(root, "reference_front"); f.IsDefined()) {
      if (!f.IsScalar() || f.Scalar().empty()) r_.fail(f, "reference_front must be a file name");
      std::filesystem::path path(f.Scalar());
      if (path.is_relative()) path = std::filesystem::path(source_).parent_path() / path;
      p.reference_front = path.lexically_normal().string();
    }

    if (auto w = r_.optional(root, "angle_weight"); w.IsDefined()) {
      p.angle_weight = r_.number(w, "angle_weight");
      if (!(p.angle_weight > 0)) r_.fail(w, "angle_weight must be positive (radians against metres)");
    }
    const YAML::Node targets = r_.optional(root, "targets");
    const YAML::Node csv = r_.optional(root, "targets_csv");
    if (targets.IsDefined() == csv.IsDefined()) {
      r_.fail(root, "give the targets either as 'targets' (a list) or as 'targets_csv' (a file), one of them");
    }
    if (csv.IsDefined()) {
      const std::string text = input(csv, "targets_csv", "targets", p);
      p.targets = parse_targets_csv(text, p.files.back().path);
    } else {
      if (!targets.IsSequence()) r_.fail(targets, "targets must be a list");
      if (targets.size() == 0) r_.fail(targets, "targets is empty: give at least one target pose");
      for (std::size_t i = 0; i < targets.size(); ++i) p.targets.push_back(target(targets[i], i));
      unique_names(p.targets, [&](std::size_t i, const std::string& what) { r_.fail(targets[i], what); });
    }
    for (Target& t : p.targets) t.angle_weight = p.angle_weight;
    p.content_hash = hash_.hex();
    return p;
  }

 private:
  // payload: {mass: kg, offset: [x, y, z] in the tool frame}; gravity: [x, y, z], m/s^2.
  void loads(const YAML::Node& root, Problem& p) {
    if (auto load = r_.optional(root, "payload"); load.IsDefined()) {
      r_.check_keys(load, "payload", {"mass", "offset"});
      model::Payload pl;
      const YAML::Node mass = r_.require(load, "mass", "payload");
      pl.mass = r_.number(mass, "payload mass");
      if (!(std::isfinite(pl.mass) && pl.mass >= 0 && pl.mass <= 1e6))
        r_.fail(mass, "payload mass must be from 0 to 1e6 kg");
      if (auto offset = r_.optional(load, "offset"); offset.IsDefined()) {
        pl.offset = r_.vector(offset, 3, "payload offset");
        if (!pl.offset.allFinite()) r_.fail(offset, "payload offset must be finite (metres in the tool frame)");
      }
      p.payload = pl;
    }
    if (auto g = r_.optional(root, "gravity"); g.IsDefined()) {
      p.gravity = r_.vector(g, 3, "gravity");
      if (!p.gravity.allFinite() || p.gravity.norm() > 1e3)
        r_.fail(g, "gravity must be a finite vector of at most 1e3 m/s^2 (world frame)");
    }
  }

  // The catalog the file names (relative to the file), the paper's if none,
  // and the types the searches may use.
  // The content of the file `node` names (key `role`), read through the
  // InputReader and recorded in p.files and the content hash; a file that
  // cannot be read fails at `node`, naming it.
  std::string input(const YAML::Node& node, const std::string& role, const std::string& what, Problem& p) {
    if (!node.IsScalar() || node.Scalar().empty()) r_.fail(node, role + " must be a file name");
    std::filesystem::path path(node.Scalar());
    if (path.is_relative()) path = std::filesystem::path(source_).parent_path() / path;
    InputFile f{role, node.Scalar(), path.lexically_normal().string()};
    std::string text;
    try {
      text = read_(f);
    } catch (const FileError& e) {
      r_.fail(node, role + " " + f.path + ": " + input_file_problem(f.path, e, what));
    }
    f.hash = model::fnv1a(text);
    f.bytes = text.size();
    p.files.push_back(f);
    hash_.update("\n-- " + f.named + "\n").update(text);
    return text;
  }

  void catalog(const YAML::Node& root, Problem& p) {
    p.catalog = paper_catalog();
    if (auto c = r_.optional(root, "catalog"); c.IsDefined()) {
      const std::string text = input(c, "catalog", "catalog", p);
      p.catalog = parse_catalog(text, p.files.back().path);
    }
    p.types.clear();
    const YAML::Node types = r_.optional(root, "types");
    if (!types.IsDefined()) {
      p.types = p.catalog->types();
      return;
    }
    if (!types.IsSequence() || types.size() == 0) r_.fail(types, "types must be a non-empty list of module names");
    std::vector<bool> chosen(static_cast<std::size_t>(p.catalog->size()), false);
    for (const auto& t : types) {
      const std::string name = t.IsScalar() ? t.Scalar() : "";
      const auto type = p.catalog->find(name);
      if (!type) {
        r_.fail(t, "unknown module type '" + name + "' in types (the catalog " + p.catalog->source() + " has " +
                       p.catalog->names() + ")");
      }
      if (chosen[static_cast<std::size_t>(model::index(*type))])
        r_.fail(t, "module type '" + name + "' is listed twice in types");
      chosen[static_cast<std::size_t>(model::index(*type))] = true;
    }
    for (model::ModuleType t : p.catalog->types()) {
      if (chosen[static_cast<std::size_t>(model::index(t))]) p.types.push_back(t);
    }
  }

  // One entry of `targets`: a pose (default), a position or an axis, with its
  // weight and tolerance.
  Target target(const YAML::Node& node, std::size_t i) const {
    const std::string where = "target " + std::to_string(i + 1);
    Target t;
    const YAML::Node kind = node.IsMap() ? r_.optional(node, "kind") : YAML::Node();
    if (kind.IsDefined()) {
      const std::string k = kind.IsScalar() ? kind.Scalar() : "";
      if (k == "position") {
        t.kind = model::TargetKind::kPosition;
      } else if (k == "axis") {
        t.kind = model::TargetKind::kAxis;
      } else if (k != "pose") {
        r_.fail(kind, where + " kind must be pose, position or axis, got '" + k + "'");
      }
    }
    const bool pose = t.kind == model::TargetKind::kPose;
    t.X_WT = r_.pose(node, where, pose,
                     pose ? std::vector<std::string>{"name", "kind", "weight", "tolerance"}
                          : std::vector<std::string>{"name", "kind", "weight", "tolerance", "axis"});
    if (!pose && (r_.optional(node, "rpy").IsDefined() || r_.optional(node, "quaternion").IsDefined())) {
      r_.fail(node, where + " is " + (t.kind == model::TargetKind::kAxis ? "an axis" : "a position") +
                        " target: it takes no rpy or quaternion");
    }
    if (t.kind == model::TargetKind::kAxis) {
      const YAML::Node axis = r_.require(node, "axis", where);
      t.axis = r_.vector(axis, 3, where + " axis");
      if (t.axis.stableNorm() < 1e-9) r_.fail(axis, where + " axis is zero");
      t.axis.stableNormalize();  // no overflow for entries near the largest double
    } else if (r_.optional(node, "axis").IsDefined()) {
      r_.fail(r_.optional(node, "axis"), where + " axis is for targets of kind axis");
    }
    if (auto w = r_.optional(node, "weight"); w.IsDefined()) {
      t.weight = r_.number(w, where + " weight");
      if (t.weight < 0) r_.fail(w, where + " weight must not be negative");
    }
    if (auto tol = r_.optional(node, "tolerance"); tol.IsDefined()) {
      t.tolerance = r_.number(tol, where + " tolerance");
      if (t.tolerance < 0) r_.fail(tol, where + " tolerance must not be negative");
    }
    if (auto n = r_.optional(node, "name"); n.IsDefined()) {
      t.name = r_.text(n, where + " name");
      if (t.name.empty()) r_.fail(n, where + " name is empty");
    } else {
      t.name = std::to_string(i + 1);
    }
    return t;
  }

  YamlReader r_;
  std::string source_;
  InputReader read_;
  model::Fnv1a hash_;
};

}  // namespace

void unique_names(const std::vector<Target>& targets,
                  const std::function<void(std::size_t, const std::string&)>& fail) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto [at, fresh] = seen.emplace(targets[i].name, i);
    if (!fresh) {
      fail(i, "target " + std::to_string(i + 1) + " is named '" + targets[i].name + "' as target " +
                  std::to_string(at->second + 1) +
                  " is: target names must be unique (they name the exports' "
                  "keyframes and group states)");
    }
  }
}

model::ExportOptions Problem::export_options(std::string robot_name) const {
  model::ExportOptions o;
  o.workcell = workcell;
  o.robot_name = std::move(robot_name);
  o.robot = robot_options();
  o.gravity = gravity;
  return o;
}

bool Problem::has_torque_limits() const {
  for (model::ModuleType t : types)
    for (const model::Step& s : (*catalog)[t].steps)
      if (s.is_joint() && s.effort) return true;
  return false;
}

model::RobotOptions Problem::robot_options() const {
  model::RobotOptions o;
  o.payload = payload;
  return o;
}

model::Chain Problem::make_chain(const model::Design& design) const {
  model::validate(*catalog, design, num_modules);
  return model::Chain(catalog, design, X_WB, axis);
}

double Problem::reach() const {
  double r = 0;
  for (const Target& t : targets) r = std::max(r, (t.X_WT.translation() - X_WB.translation()).norm());
  return r;
}

std::vector<model::Target> Problem::target_poses() const { return {targets.begin(), targets.end()}; }

Problem parse_problem(std::string_view yaml, const std::string& source, const InputReader& read) {
  return Parser(source, read).parse(yaml);
}

Problem load_problem(const std::filesystem::path& file, const InputReader& read) {
  const std::string source = file.string();
  std::string text;
  try {
    text = (read ? read : InputReader(read_from_disk))({"problem", file.filename().string(), source});
  } catch (const FileError& e) {
    throw ProblemError(source + ": " + input_file_problem(file, e, "problem"));
  }
  return parse_problem(text, source, read);
}

}  // namespace rdopt::problems
