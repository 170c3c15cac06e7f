// Internal to rdopt::problems (yaml-cpp is a private dependency). Reading
// YAML files with "file:line: what is wrong" errors: the problem and catalog
// loaders share these checks.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rdopt/problems/problem_error.hpp"

namespace rdopt::problems {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }

  /// The document of `text`; a syntax error or an empty document fails.
  YAML::Node load(std::string_view text, const std::string& what) const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;
  [[noreturn]] void fail_line(int line, const std::string& what) const;
  /// 1-based line of a node (1 if it has none).
  static int line_of(const YAML::Node& at);

  /// A mapping's key as text ("" for a key that is not a scalar).
  static std::string key_of(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : std::string(); }
  /// Fails unless `map` is a mapping whose keys are all in `allowed` and appear once.
  void check_keys(const YAML::Node& map, const std::string& where, const std::vector<std::string>& allowed) const;
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// The value of `key`, or an undefined node.
  static YAML::Node optional(const YAML::Node& map, const std::string& key);

  /// A number: a YAML float or integer, or an expression k*pi/m such as -pi/2,
  /// 3*pi/4, 0.5*pi. Not finite fails.
  double number(const YAML::Node& node, const std::string& what) const;
  /// A list of n numbers.
  Eigen::VectorXd vector(const YAML::Node& node, int n, const std::string& what) const;
  /// A string without control characters.
  std::string text(const YAML::Node& node, const std::string& what) const;
  /// A boolean (true/false).
  bool boolean(const YAML::Node& node, const std::string& what) const;
  /// position + (rpy | quaternion); orientation_required decides whether a
  /// missing orientation is an error or the identity. `extra_keys` are allowed
  /// besides position, rpy and quaternion (the caller reads them).
  Eigen::Isometry3d pose(const YAML::Node& map, const std::string& where, bool orientation_required,
                         const std::vector<std::string>& extra_keys = {}) const;
  /// A rotation from rpy or a quaternion [w, x, y, z] (node: the list).
  Eigen::Matrix3d rotation_rpy(const YAML::Node& rpy, const std::string& where) const;
  Eigen::Matrix3d rotation_quaternion(const YAML::Node& quat, const std::string& where) const;

  /// number | [sign][number*]pi[/number], lower case.
  static bool parse_expression(const std::string& s, double& out);

 private:
  std::string source_;
};

}  // namespace rdopt::problems
