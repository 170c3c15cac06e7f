// Targets from a CSV file (`targets_csv:` in a problem file): a header row
// naming the columns, then one target per row (docs/spec.md, "Targets").
//   x, y, z                       position, metres (required)
//   roll, pitch, yaw              orientation as rpy, or
//   qw, qx, qy, qz                as a quaternion (pose targets need one of them)
//   kind                          pose (default), position or axis
//   ax, ay, az                    the tool axis of an axis target
//   weight, tolerance, name       as in a problem file's target entry
// Blank lines and lines starting with # are skipped; numbers may be written as
// in problem files (pi/2).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rdopt/problems/problem.hpp"

namespace rdopt::problems {

/// Throws ProblemError ("file:line: what is wrong").
std::vector<Target> load_targets_csv(const std::filesystem::path& file);
std::vector<Target> parse_targets_csv(std::string_view text, const std::string& source);

}  // namespace rdopt::problems
