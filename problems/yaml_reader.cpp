#include "rdopt/problems/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <locale>
#include <numbers>
#include <set>
#include <sstream>

#include "rdopt/model/rotation.hpp"

namespace rdopt::problems {

YAML::Node YamlReader::load(std::string_view text, const std::string& what) const {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    fail_line(e.mark.line >= 0 ? e.mark.line + 1 : 1, "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) fail_line(1, "empty " + what);
  return root;
}

int YamlReader::line_of(const YAML::Node& at) { return at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 1; }

void YamlReader::fail(const YAML::Node& at, const std::string& what) const { fail_line(line_of(at), what); }

void YamlReader::fail_line(int line, const std::string& what) const {
  throw ProblemError(source_ + ":" + std::to_string(line) + ": " + what);
}

void YamlReader::check_keys(const YAML::Node& map, const std::string& where,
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

YAML::Node YamlReader::require(const YAML::Node& map, const std::string& key, const std::string& where) const {
  // Iterate instead of operator[] so a missing key does not mutate or throw.
  for (const auto& kv : map) {
    if (key_of(kv.first) == key) return kv.second;
  }
  fail(map, "missing field '" + key + "' in " + where);
}

YAML::Node YamlReader::optional(const YAML::Node& map, const std::string& key) {
  for (const auto& kv : map) {
    if (key_of(kv.first) == key) return kv.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

double YamlReader::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a number");
  const std::string text = node.Scalar();
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::set<std::string> kNonFinite = {".nan", ".inf", "+.inf", "-.inf",    "nan",
                                                   "inf",  "-inf", "+inf",  "infinity", "-infinity"};
  if (kNonFinite.count(lower) != 0) fail(node, what + " is not finite: " + text);
  double value = 0;
  if (!parse_expression(lower, value)) fail(node, what + " is not a number: '" + text + "'");
  if (!std::isfinite(value)) fail(node, what + " is not finite: " + text);
  return value;
}

Eigen::VectorXd YamlReader::vector(const YAML::Node& node, int n, const std::string& what) const {
  if (!node.IsSequence() || static_cast<int>(node.size()) != n) {
    fail(node, what + " must be a list of " + std::to_string(n) + " numbers");
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = number(node[i], what + "[" + std::to_string(i) + "]");
  return v;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a string");
  const std::string s = node.Scalar();
  if (std::any_of(s.begin(), s.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; })) {
    fail(node, what + " must not hold control characters");
  }
  return s;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false")) return node.Scalar() == "true";
  fail(node, what + " must be true or false");
}

Eigen::Matrix3d YamlReader::rotation_rpy(const YAML::Node& rpy, const std::string& where) const {
  return model::rotation_from_rpy(vector(rpy, 3, where + " rpy"));
}

Eigen::Matrix3d YamlReader::rotation_quaternion(const YAML::Node& quat, const std::string& where) const {
  const Eigen::Vector4d wxyz = vector(quat, 4, where + " quaternion [w, x, y, z]");
  const double norm = wxyz.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    std::ostringstream os;
    os << where << " quaternion has norm " << norm << ", expected 1 (+-1e-3)";
    fail(quat, os.str());
  }
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
}

Eigen::Isometry3d YamlReader::pose(const YAML::Node& map, const std::string& where, bool orientation_required,
                                   const std::vector<std::string>& extra_keys) const {
  std::vector<std::string> keys = {"position", "rpy", "quaternion"};
  keys.insert(keys.begin(), extra_keys.begin(), extra_keys.end());
  check_keys(map, where, keys);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const YAML::Node position = require(map, "position", where);
  X.translation() = vector(position, 3, where + " position");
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
  if (rpy.IsDefined() && quat.IsDefined()) fail(quat, where + " gives both rpy and quaternion; give one");
  if (rpy.IsDefined()) {
    X.linear() = rotation_rpy(rpy, where);
  } else if (quat.IsDefined()) {
    X.linear() = rotation_quaternion(quat, where);
  } else if (orientation_required) {
    fail(map, "missing field 'rpy' or 'quaternion' in " + where);
  }
  return X;
}

bool YamlReader::parse_expression(const std::string& s, double& out) {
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

}  // namespace rdopt::problems
