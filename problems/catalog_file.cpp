#include "rdopt/problems/catalog_file.hpp"

#include <algorithm>
#include <cmath>

#include "rdopt/problems/text_file.hpp"
#include "rdopt/problems/yaml_reader.hpp"

namespace rdopt::problems {

// problems/modules/paper.yaml, embedded at build time (problems/CMakeLists.txt).
extern const char* const kPaperCatalogYaml;

namespace {

class CatalogParser {
 public:
  explicit CatalogParser(const std::string& source) : r_(source) {}

  model::CatalogPtr parse(std::string_view text) {
    const YAML::Node root = r_.load(text, "catalog file");
    r_.check_keys(root, "the catalog", {"name", "description", "modules"});
    const YAML::Node modules = r_.require(root, "modules", "the catalog");
    if (!modules.IsSequence() || modules.size() == 0) r_.fail(modules, "modules must be a non-empty list");
    if (modules.size() > model::Catalog::kMaxModules) r_.fail(modules, "a catalog holds at most 256 modules");
    std::vector<model::ModuleSpec> specs;
    for (std::size_t i = 0; i < modules.size(); ++i) {
      specs.push_back(module(modules[i], "module " + std::to_string(i + 1)));
      for (std::size_t k = 0; k + 1 < specs.size(); ++k) {
        if (specs[k].name == specs.back().name) {
          r_.fail(modules[i],
                  "module '" + specs.back().name + "' is defined twice (also module " + std::to_string(k + 1) + ")");
        }
      }
    }
    try {
      return std::make_shared<const model::Catalog>(std::move(specs), r_.source());
    } catch (const std::invalid_argument& e) {
      r_.fail(modules, e.what());
    }
  }

 private:
  model::ModuleSpec module(const YAML::Node& node, std::string where) {
    if (auto e = r_.optional(node, "effort"); e.IsDefined()) {
      r_.fail(e, where +
                     ": effort belongs to a joint step (revolute: {..., effort: N m}, prismatic: {..., effort: "
                     "N}), not to the module");
    }
    r_.check_keys(node, where,
                  {"name", "description", "length", "steps", "joint_cost", "length_cost", "mass", "mass_per_metre",
                   "link_com", "colour", "radius"});
    model::ModuleSpec m;
    m.name = r_.text(r_.require(node, "name", where), where + " name");
    where = "module '" + m.name + "'";
    if (m.name.empty()) r_.fail(node, where + ": the name is empty");
    for (char c : m.name) {
      if (c == ' ' || c == ',') r_.fail(node, where + ": a name must not hold blanks or commas");
    }
    if (auto d = r_.optional(node, "description"); d.IsDefined()) m.description = r_.text(d, where + " description");
    const YAML::Node length = r_.require(node, "length", where);
    if (length.IsScalar()) {
      const double l = r_.number(length, where + " length");
      m.length = {l, l};
    } else {
      const Eigen::VectorXd b = r_.vector(length, 2, where + " length");
      m.length = {b[0], b[1]};
    }
    if (m.length.lower <= 0) r_.fail(length, where + ": a length bound must be positive");
    if (m.length.lower > m.length.upper) r_.fail(length, where + ": the length's lower bound is above its upper bound");
    m.joint_cost = non_negative(node, "joint_cost", where, 1.0);
    m.length_cost = non_negative(node, "length_cost", where, 1.0);
    m.mass = non_negative(node, "mass", where, 0.0, "kg");
    m.mass_per_metre = non_negative(node, "mass_per_metre", where, 0.0, "kg per metre");
    if (auto r = r_.optional(node, "radius"); r.IsDefined()) {
      m.radius = r_.number(r, where + " radius");
      if (!(*m.radius > 0 && *m.radius <= 1)) r_.fail(r, where + ": radius must be positive, at most 1 m");
    }
    if (auto c = r_.optional(node, "colour"); c.IsDefined()) {
      m.colour = r_.text(c, where + " colour");
      const bool hex = m.colour.size() == 7 && m.colour[0] == '#' &&
                       m.colour.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
      if (!hex) r_.fail(c, where + ": colour must be \"#rrggbb\", got '" + m.colour + "'");
    }
    const YAML::Node steps = r_.require(node, "steps", where);
    if (!steps.IsSequence() || steps.size() == 0) r_.fail(steps, where + ": steps must be a non-empty list");
    for (std::size_t i = 0; i < steps.size(); ++i)
      m.steps.push_back(step(steps[i], where + " step " + std::to_string(i + 1)));
    if (auto c = r_.optional(node, "link_com"); c.IsDefined()) {
      const auto links = 1 + std::count_if(m.steps.begin(), m.steps.end(), [](const auto& s) { return s.is_joint(); });
      const Eigen::VectorXd f = r_.vector(c, static_cast<int>(links), where + " link_com (one fraction per link)");
      for (int k = 0; k < f.size(); ++k) {
        if (!(f[k] >= 0 && f[k] <= 1)) r_.fail(c[k], where + ": a link_com fraction must lie in [0, 1]");
      }
      m.link_com.assign(f.data(), f.data() + f.size());
    }
    try {
      m.validate();
    } catch (const std::invalid_argument& e) {
      r_.fail(node, e.what());
    }
    return m;
  }

  // A cost or a mass: from 0 to 1e6 (beyond it E_design, or an exported
  // inertia, would overflow to inf).
  double non_negative(const YAML::Node& node, const std::string& key, const std::string& where, double fallback,
                      const std::string& unit = "") {
    const YAML::Node v = r_.optional(node, key);
    if (!v.IsDefined()) return fallback;
    const double x = r_.number(v, where + " " + key);
    if (x < 0) r_.fail(v, where + ": " + key + " must not be negative");
    if (x > 1e6) r_.fail(v, where + ": " + key + " must be at most 1e6" + (unit.empty() ? "" : " " + unit));
    return x;
  }

  model::Step step(const YAML::Node& node, const std::string& where) {
    using Kind = model::Step::Kind;
    if (!node.IsMap() || node.size() != 1) {
      r_.fail(node, where +
                        " must be one of: translate: f, offset: [x, y, z], rotate: {...}, revolute: {...}, "
                        "prismatic: {...}");
    }
    const std::string kind = YamlReader::key_of(node.begin()->first);
    const YAML::Node v = node.begin()->second;
    model::Step s;
    if (kind == "translate") {
      s.kind = Kind::kTranslate;
      s.fraction = r_.number(v, where + " translate (a fraction of L)");
    } else if (kind == "offset") {
      s.kind = Kind::kOffset;
      s.vector = r_.vector(v, 3, where + " offset");
    } else if (kind == "rotate") {
      s.kind = Kind::kRotate;
      s.rotation = rotation(v, where);
    } else if (kind == "revolute" || kind == "prismatic") {
      s.kind = kind == "revolute" ? Kind::kRevolute : Kind::kPrismatic;
      r_.check_keys(v, where + " " + kind,
                    kind == "revolute" ? std::vector<std::string>{"axis", "range", "effort"}
                                       : std::vector<std::string>{"axis", "range", "proportional", "effort"});
      const YAML::Node axis = r_.require(v, "axis", where + " " + kind);
      s.vector = r_.vector(axis, 3, where + " axis");
      if (s.vector.stableNorm() < 1e-9) r_.fail(axis, where + ": the joint axis is zero");
      s.vector.stableNormalize();  // no overflow for entries near the largest double
      const YAML::Node range = r_.require(v, "range", where + " " + kind);
      const Eigen::VectorXd b = r_.vector(range, 2, where + " range");
      s.range = {b[0], b[1]};
      if (s.range.lower > s.range.upper) r_.fail(range, where + ": the range's lower end is above its upper end");
      if (s.range.lower == s.range.upper)
        r_.fail(range, where + ": the range is a single value: the joint makes no motion");
      if (auto p = r_.optional(v, "proportional"); p.IsDefined())
        s.proportional = r_.boolean(p, where + " proportional");
      if (auto e = r_.optional(v, "effort"); e.IsDefined()) {
        s.effort = r_.number(e, where + " effort");
        if (!(std::isfinite(*s.effort) && *s.effort > 0)) {
          r_.fail(e, where + ": effort must be a positive number (" + (kind == "revolute" ? "N m" : "N") +
                         "; leave it out for an unlimited joint)");
        }
      }
    } else {
      r_.fail(node.begin()->first,
              where + ": unknown step '" + kind + "' (expected translate, offset, rotate, revolute or prismatic)");
    }
    return s;
  }

  Eigen::Matrix3d rotation(const YAML::Node& v, const std::string& where) {
    r_.check_keys(v, where + " rotate", {"rpy", "quaternion", "axis", "angle"});
    const YAML::Node rpy = r_.optional(v, "rpy"), quat = r_.optional(v, "quaternion");
    const YAML::Node axis = r_.optional(v, "axis"), angle = r_.optional(v, "angle");
    const int given = int(rpy.IsDefined()) + int(quat.IsDefined()) + int(axis.IsDefined() || angle.IsDefined());
    if (given != 1) r_.fail(v, where + ": rotate takes one of rpy, quaternion, or axis with angle");
    if (rpy.IsDefined()) return r_.rotation_rpy(rpy, where);
    if (quat.IsDefined()) return r_.rotation_quaternion(quat, where);
    if (!axis.IsDefined() || !angle.IsDefined()) r_.fail(v, where + ": rotate by an axis needs both axis and angle");
    Eigen::Vector3d a = r_.vector(axis, 3, where + " axis");
    if (a.stableNorm() < 1e-9) r_.fail(axis, where + ": the rotation axis is zero");
    return Eigen::AngleAxisd(r_.number(angle, where + " angle"), a.stableNormalized()).toRotationMatrix();
  }

  YamlReader r_;
};

}  // namespace

model::CatalogPtr parse_catalog(std::string_view yaml, const std::string& source) {
  return CatalogParser(source).parse(yaml);
}

model::CatalogPtr load_catalog(const std::filesystem::path& file) {
  const std::string text = read_input_file(file, "catalog");
  return parse_catalog(text, file.string());
}

const model::CatalogPtr& paper_catalog() {
  static const model::CatalogPtr catalog = parse_catalog(kPaperCatalogYaml, "problems/modules/paper.yaml");
  return catalog;
}

}  // namespace rdopt::problems
