#include "problems/problem.hpp"

#include "problems/catalog_file.hpp"
#include "problems/text_file.hpp"
#include "problems/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <locale>
#include <numbers>
#include <set>
#include <sstream>

#include "model/rotation.hpp"

namespace rdopt::problems {

namespace {

class Parser {
 public:
  explicit Parser(std::string source) : r_(source), source_(std::move(source)) {}

  Problem parse(std::string_view text) {
    const YAML::Node root = r_.load(text, "problem file");
    r_.check_keys(root, "the problem",
                  {"name", "description", "root", "chain_axis", "modules", "catalog", "types", "reference_point",
                   "reference_front", "targets"});
    Problem p;
    p.source = source_;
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
      r_.fail(axis, "chain_axis must be +z or -z, got '" + (axis.IsScalar() ? axis.Scalar() : "?") +
                     "'");
    }
    p.axis = model::parse_chain_axis(axis.Scalar());

    const YAML::Node modules = r_.require(root, "modules", "the problem");
    const double m = r_.number(modules, "modules");
    if (m != std::floor(m) || m < 1 || m > 64) {
      r_.fail(modules, "modules must be a whole number from 1 to 64, got " + modules.Scalar());
    }
    p.num_modules = static_cast<int>(m);
    catalog(root, p);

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

    const YAML::Node targets = r_.require(root, "targets", "the problem");
    if (!targets.IsSequence()) r_.fail(targets, "targets must be a list");
    if (targets.size() == 0) r_.fail(targets, "targets is empty: give at least one target pose");
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const std::string where = "target " + std::to_string(i + 1);
      Target t;
      t.X_WT = r_.pose(targets[i], where, true);
      if (auto n = r_.optional(targets[i], "name"); n.IsDefined()) {
        if (!n.IsScalar()) r_.fail(n, where + " name must be a string");
        t.name = n.Scalar();
      } else {
        t.name = std::to_string(i + 1);
      }
      p.targets.push_back(std::move(t));
    }
    return p;
  }

 private:
  // The catalog the file names (relative to the file), the paper's if none,
  // and the types the searches may use.
  void catalog(const YAML::Node& root, Problem& p) const {
    p.catalog = paper_catalog();
    if (auto c = r_.optional(root, "catalog"); c.IsDefined()) {
      if (!c.IsScalar() || c.Scalar().empty()) r_.fail(c, "catalog must be a file name");
      std::filesystem::path path(c.Scalar());
      if (path.is_relative()) path = std::filesystem::path(source_).parent_path() / path;
      p.catalog = load_catalog(path.lexically_normal());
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
      if (chosen[static_cast<std::size_t>(model::index(*type))]) r_.fail(t, "module type '" + name + "' is listed twice in types");
      chosen[static_cast<std::size_t>(model::index(*type))] = true;
    }
    for (model::ModuleType t : p.catalog->types()) {
      if (chosen[static_cast<std::size_t>(model::index(t))]) p.types.push_back(t);
    }
  }

  YamlReader r_;
  std::string source_;
};

}  // namespace

model::Chain Problem::make_chain(const model::Design& design) const {
  model::validate(*catalog, design, num_modules);
  return model::Chain(catalog, design, X_WB, axis);
}

double Problem::reach() const {
  double r = 0;
  for (const Target& t : targets) r = std::max(r, (t.X_WT.translation() - X_WB.translation()).norm());
  return r;
}

std::vector<Eigen::Isometry3d> Problem::target_poses() const {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(targets.size());
  for (const auto& t : targets) out.push_back(t.X_WT);
  return out;
}

Problem parse_problem(std::string_view yaml, const std::string& source) {
  return Parser(source).parse(yaml);
}

Problem load_problem(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ProblemError(file.string() + ":1: is a directory, not a problem file");
  std::string text;
  try {
    text = read_regular_file(file, kMaxProblemBytes);
  } catch (const FileError& e) {
    const std::string what = e.what();
    const std::string reason = what.substr(std::min(what.size(), file.string().size() + 2));
    throw ProblemError(file.string() + ":1: " + (reason.rfind("cannot open", 0) == 0 ? "cannot open the problem file" : reason));
  }
  return parse_problem(text, file.string());
}

}  // namespace rdopt::problems
