#include "problems/problem.hpp"

#include "problems/text_file.hpp"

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
  explicit Parser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 1;
    fail_line(line, what);
  }
  [[noreturn]] void fail_line(int line, const std::string& what) const {
    throw ProblemError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  // A mapping's key as text ("" for a key that is not a scalar).
  static std::string key_of(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : std::string(); }

  // Checks that `map` is a mapping whose keys are all in `allowed` and appear once.
  void check_keys(const YAML::Node& map, const std::string& where,
                  const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, where + " must be a mapping");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, "a key in " + where + " is not a name (a list or a mapping)");
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + key + "' in " + where + " (expected one of: " + list + ")");
      }
      if (!seen.insert(key).second) fail(kv.first, "duplicate key '" + key + "' in " + where);
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key,
                     const std::string& where) const {
    // Iterate instead of operator[] so a missing key does not mutate or throw.
    for (const auto& kv : map) {
      if (key_of(kv.first) == key) return kv.second;
    }
    fail(map, "missing field '" + key + "' in " + where);
  }
  static YAML::Node optional(const YAML::Node& map, const std::string& key) {
    for (const auto& kv : map) {
      if (key_of(kv.first) == key) return kv.second;
    }
    return YAML::Node(YAML::NodeType::Undefined);
  }

  // A number: a YAML float or integer, or an expression k*pi/m such as -pi/2,
  // 3*pi/4, 0.5*pi.
  double number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number");
    std::string text = node.Scalar();
    const std::string lower = [&] {
      std::string s;
      for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return s;
    }();
    static const std::set<std::string> kNonFinite = {".nan", ".inf", "+.inf", "-.inf", "nan",
                                                     "inf",  "-inf", "+inf",  "infinity",
                                                     "-infinity"};
    if (kNonFinite.count(lower) != 0) fail(node, what + " is not finite: " + text);
    double value = 0;
    if (!parse_expression(lower, value)) {
      fail(node, what + " is not a number: '" + text + "'");
    }
    if (!std::isfinite(value)) fail(node, what + " is not finite: " + text);
    return value;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() != N) {
      fail(node, what + " must be a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(node[i], what + "[" + std::to_string(i) + "]");
    return v;
  }

  // position + (rpy | quaternion); orientation_required decides whether a
  // missing orientation is an error or the identity.
  Eigen::Isometry3d pose(const YAML::Node& map, const std::string& where,
                         bool orientation_required) const {
    check_keys(map, where,
               orientation_required ? std::vector<std::string>{"name", "position", "rpy",
                                                               "quaternion"}
                                    : std::vector<std::string>{"position", "rpy", "quaternion"});
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const YAML::Node position = require(map, "position", where);
    X.translation() = vector<3>(position, where + " position");
    // Far beyond any chain of modules, and where the pose errors would overflow.
    constexpr double kMaxCoordinate = 1e6;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(X.translation()[i]) > kMaxCoordinate) {
        std::ostringstream msg;
        msg << where << " position[" << i << "] is " << X.translation()[i]
            << " m: coordinates must be within 1e6 m of the origin";
        fail(position[i], msg.str());
      }
    }
    const YAML::Node rpy = optional(map, "rpy");
    const YAML::Node quat = optional(map, "quaternion");
    if (rpy.IsDefined() && quat.IsDefined()) {
      fail(quat, where + " gives both rpy and quaternion; give one");
    }
    if (rpy.IsDefined()) {
      X.linear() = model::rotation_from_rpy(vector<3>(rpy, where + " rpy"));
    } else if (quat.IsDefined()) {
      const Eigen::Vector4d wxyz = vector<4>(quat, where + " quaternion [w, x, y, z]");
      const double norm = wxyz.norm();
      if (std::abs(norm - 1.0) > 1e-3) {
        std::ostringstream os;
        os << where << " quaternion has norm " << norm << ", expected 1 (+-1e-3)";
        fail(quat, os.str());
      }
      X.linear() = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized()
                       .toRotationMatrix();
    } else if (orientation_required) {
      fail(map, "missing field 'rpy' or 'quaternion' in " + where);
    }
    return X;
  }

  Problem parse(std::string_view text) {
    YAML::Node root;
    try {
      root = YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      fail_line(e.mark.line >= 0 ? e.mark.line + 1 : 1, "YAML syntax error: " + e.msg);
    }
    if (!root.IsDefined() || root.IsNull()) fail_line(1, "empty problem file");
    check_keys(root, "the problem",
               {"name", "description", "root", "chain_axis", "modules", "reference_point",
                "reference_front", "targets"});
    Problem p;
    p.source = source_;
    if (auto n = optional(root, "name"); n.IsDefined()) {
      if (!n.IsScalar()) fail(n, "name must be a string");
      p.name = n.Scalar();
      if (std::any_of(p.name.begin(), p.name.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; })) {
        fail(n, "name must not hold control characters");
      }
    } else {
      p.name = std::filesystem::path(source_).stem().string();
    }
    if (auto d = optional(root, "description"); d.IsDefined()) {
      if (!d.IsScalar()) fail(d, "description must be a string");
      p.description = d.Scalar();
    }
    if (auto r = optional(root, "root"); r.IsDefined()) p.X_WB = pose(r, "root", false);

    const YAML::Node axis = require(root, "chain_axis", "the problem");
    if (!axis.IsScalar() || (axis.Scalar() != "+z" && axis.Scalar() != "-z")) {
      fail(axis, "chain_axis must be +z or -z, got '" + (axis.IsScalar() ? axis.Scalar() : "?") +
                     "'");
    }
    p.axis = model::parse_chain_axis(axis.Scalar());

    const YAML::Node modules = require(root, "modules", "the problem");
    const double m = number(modules, "modules");
    if (m != std::floor(m) || m < 1 || m > 64) {
      fail(modules, "modules must be a whole number from 1 to 64, got " + modules.Scalar());
    }
    p.num_modules = static_cast<int>(m);

    if (auto ref = optional(root, "reference_point"); ref.IsDefined()) {
      const Eigen::Vector2d r = vector<2>(ref, "reference_point");
      if (r[0] <= 0 || r[1] <= 0) fail(ref, "reference_point must be positive");
      p.reference_point = {r[0], r[1]};
    }

    if (auto f = optional(root, "reference_front"); f.IsDefined()) {
      if (!f.IsScalar() || f.Scalar().empty()) fail(f, "reference_front must be a file name");
      std::filesystem::path path(f.Scalar());
      if (path.is_relative()) path = std::filesystem::path(source_).parent_path() / path;
      p.reference_front = path.lexically_normal().string();
    }

    const YAML::Node targets = require(root, "targets", "the problem");
    if (!targets.IsSequence()) fail(targets, "targets must be a list");
    if (targets.size() == 0) fail(targets, "targets is empty: give at least one target pose");
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const std::string where = "target " + std::to_string(i + 1);
      Target t;
      t.X_WT = pose(targets[i], where, true);
      if (auto n = optional(targets[i], "name"); n.IsDefined()) {
        if (!n.IsScalar()) fail(n, where + " name must be a string");
        t.name = n.Scalar();
      } else {
        t.name = std::to_string(i + 1);
      }
      p.targets.push_back(std::move(t));
    }
    return p;
  }

 private:
  // number | [sign][number*]pi[/number]
  static bool parse_expression(const std::string& s, double& out) {
    auto full_double = [](const std::string& t, double& v) {
      if (t.empty()) return false;
      std::istringstream is(t);
      is.imbue(std::locale::classic());
      is >> v;
      return !is.fail() && is.eof();
    };
    if (full_double(s, out)) return true;
    const auto pi_at = s.find("pi");
    if (pi_at == std::string::npos || s.find("pi", pi_at + 1) != std::string::npos) return false;
    std::string before = s.substr(0, pi_at), after = s.substr(pi_at + 2);
    double factor = 1.0, divisor = 1.0;
    if (before == "" || before == "+") {
      factor = 1.0;
    } else if (before == "-") {
      factor = -1.0;
    } else if (before.back() == '*') {
      if (!full_double(before.substr(0, before.size() - 1), factor)) return false;
    } else {
      return false;
    }
    if (!after.empty()) {
      if (after[0] != '/' || !full_double(after.substr(1), divisor) || divisor == 0) return false;
    }
    out = factor * std::numbers::pi / divisor;
    return true;
  }

  std::string source_;
};

}  // namespace

model::Chain Problem::make_chain(const model::Design& design) const {
  model::validate(design, num_modules);
  return model::Chain(design, X_WB, axis);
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
