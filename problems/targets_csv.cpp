#include "rdopt/problems/targets_csv.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "rdopt/model/rotation.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/problems/text_file.hpp"
#include "rdopt/problems/yaml_reader.hpp"

namespace rdopt::problems {

namespace {

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

const std::vector<std::string> kColumns = {"x",  "y",  "z",  "roll", "pitch", "yaw",    "qw",        "qx",  "qy",
                                           "qz", "ax", "ay", "az",   "kind",  "weight", "tolerance", "name"};

class CsvParser {
 public:
  explicit CsvParser(std::string source) : source_(std::move(source)) {}

  std::vector<Target> parse(std::string_view text) {
    // A spreadsheet's UTF-8 export may start with a byte-order mark: it is not part of the first column's name.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::istringstream in{std::string(text)};
    std::string line;
    std::vector<Target> out;
    std::vector<int> lines;  // of each target's row
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::string t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      if (column_.empty()) {
        header(split(t), n);
        continue;
      }
      out.push_back(row(split(t), n, out.size()));
      lines.push_back(n);
    }
    if (column_.empty()) fail(std::max(n, 1), "no header row (x, y, z, ...)");
    if (out.empty()) fail(std::max(n, 1), "no targets: give at least one row after the header");
    unique_names(out, [&](std::size_t i, const std::string& what) { fail(lines[i], what); });
    return out;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw ProblemError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  void header(const std::vector<std::string>& cells, int line) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (std::find(kColumns.begin(), kColumns.end(), cells[i]) == kColumns.end()) {
        fail(line, "unknown column '" + cells[i] +
                       "' (expected x, y, z, roll, pitch, yaw or qw, qx, qy, qz, kind, "
                       "ax, ay, az, weight, tolerance, name)");
      }
      if (!column_.emplace(cells[i], i).second) fail(line, "column '" + cells[i] + "' is given twice");
    }
    for (const char* c : {"x", "y", "z"}) {
      if (!column_.count(c)) fail(line, std::string("missing column '") + c + "'");
    }
    const auto has_all = [&](std::initializer_list<const char*> cs) {
      return std::all_of(cs.begin(), cs.end(), [&](const char* c) { return column_.count(c) != 0; });
    };
    const auto has_any = [&](std::initializer_list<const char*> cs) {
      return std::any_of(cs.begin(), cs.end(), [&](const char* c) { return column_.count(c) != 0; });
    };
    if (has_any({"roll", "pitch", "yaw"}) && !has_all({"roll", "pitch", "yaw"}))
      fail(line, "give all of roll, pitch, yaw");
    if (has_any({"qw", "qx", "qy", "qz"}) && !has_all({"qw", "qx", "qy", "qz"}))
      fail(line, "give all of qw, qx, qy, qz");
    if (has_any({"ax", "ay", "az"}) && !has_all({"ax", "ay", "az"})) fail(line, "give all of ax, ay, az");
    if (has_all({"roll", "pitch", "yaw"}) && has_all({"qw", "qx", "qy", "qz"})) {
      fail(line, "give the orientation as roll, pitch, yaw or as qw, qx, qy, qz, not both");
    }
    width_ = cells.size();
  }

  const std::string* cell(const std::vector<std::string>& cells, const char* name) const {
    const auto it = column_.find(name);
    return it == column_.end() || cells[it->second].empty() ? nullptr : &cells[it->second];
  }

  // Columns read in the order given (so an error names the first bad one).
  Eigen::Vector3d vector3(const std::vector<std::string>& cells, const char* a, const char* b, const char* c,
                          int line) const {
    Eigen::Vector3d v;
    v.x() = number(cells, a, line);
    v.y() = number(cells, b, line);
    v.z() = number(cells, c, line);
    return v;
  }

  double number(const std::vector<std::string>& cells, const char* name, int line) const {
    const std::string* c = cell(cells, name);
    if (!c) fail(line, std::string("column '") + name + "' is empty");
    std::string lower;
    for (char ch : *c) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    double v = 0;
    if (lower.find("inf") != std::string::npos || lower.find("nan") != std::string::npos) {
      fail(line, std::string("column '") + name + "' is not finite: " + *c);
    }
    if (!YamlReader::parse_expression(lower, v))
      fail(line, std::string("column '") + name + "' is not a number: '" + *c + "'");
    if (!std::isfinite(v)) fail(line, std::string("column '") + name + "' is not finite: " + *c);
    return v;
  }

  Target row(const std::vector<std::string>& cells, int line, std::size_t index) const {
    if (cells.size() != width_) {
      fail(line, std::to_string(cells.size()) + " values, the header has " + std::to_string(width_) + " columns");
    }
    Target t;
    t.name = cell(cells, "name") ? *cell(cells, "name") : std::to_string(index + 1);
    if (std::any_of(t.name.begin(), t.name.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; })) {
      fail(line, "the name must not hold control characters");
    }
    if (const std::string* k = cell(cells, "kind")) {
      if (*k == "position") {
        t.kind = model::TargetKind::kPosition;
      } else if (*k == "axis") {
        t.kind = model::TargetKind::kAxis;
      } else if (*k != "pose") {
        fail(line, "kind must be pose, position or axis, got '" + *k + "'");
      }
    }
    t.X_WT = Eigen::Isometry3d::Identity();
    t.X_WT.translation() = vector3(cells, "x", "y", "z", line);
    if (t.X_WT.translation().cwiseAbs().maxCoeff() > 1e6) fail(line, "coordinates must be within 1e6 m of the origin");
    const bool rpy = cell(cells, "roll") || cell(cells, "pitch") || cell(cells, "yaw");
    const bool quat = cell(cells, "qw") || cell(cells, "qx") || cell(cells, "qy") || cell(cells, "qz");
    if (t.kind == model::TargetKind::kPose) {
      if (rpy) {
        t.X_WT.linear() = model::rotation_from_rpy(vector3(cells, "roll", "pitch", "yaw", line));
      } else if (quat) {
        Eigen::Vector4d q;
        q[0] = number(cells, "qw", line);
        q.tail<3>() = vector3(cells, "qx", "qy", "qz", line);
        if (std::abs(q.norm() - 1.0) > 1e-3) fail(line, "the quaternion's norm is not 1 (+-1e-3)");
        t.X_WT.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      } else {
        fail(line, "a pose target needs roll, pitch, yaw or qw, qx, qy, qz");
      }
    } else if (rpy || quat) {
      fail(line,
           std::string(t.kind == model::TargetKind::kAxis ? "an axis" : "a position") + " target takes no orientation");
    }
    if (t.kind == model::TargetKind::kAxis) {
      t.axis = vector3(cells, "ax", "ay", "az", line);
      if (t.axis.stableNorm() < 1e-9) fail(line, "the axis is zero");
      t.axis.stableNormalize();
    } else if (cell(cells, "ax") || cell(cells, "ay") || cell(cells, "az")) {
      fail(line, "ax, ay, az are for targets of kind axis");
    }
    if (cell(cells, "weight")) {
      t.weight = number(cells, "weight", line);
      if (t.weight < 0) fail(line, "weight must not be negative");
    }
    if (cell(cells, "tolerance")) {
      t.tolerance = number(cells, "tolerance", line);
      if (t.tolerance < 0) fail(line, "tolerance must not be negative");
    }
    return t;
  }

  std::string source_;
  std::map<std::string, std::size_t> column_;
  std::size_t width_ = 0;
};

}  // namespace

std::vector<Target> parse_targets_csv(std::string_view text, const std::string& source) {
  return CsvParser(source).parse(text);
}

std::vector<Target> load_targets_csv(const std::filesystem::path& file) {
  const std::string text = read_input_file(file, "targets");
  return parse_targets_csv(text, file.string());
}

}  // namespace rdopt::problems
