// Internal to rdopt::problems. A problem file's workcell (docs/spec.md,
// "Obstacles"): its `obstacles` list, `clearance`, `self_collision` and
// `tool_contact`, with "file:line: what is wrong" errors.
#pragma once

#include <functional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "rdopt/model/obstacle.hpp"
#include "rdopt/problems/yaml_reader.hpp"

namespace rdopt::problems {

/// The bytes of the mesh file a `file:` node names (relative to the problem
/// file), and the path it was read from; fails at the node if it cannot be read.
using MeshReader = std::function<std::pair<std::string, std::string>(const YAML::Node& file)>;

/// The workcell of a problem file's root (an empty one if it gives none of its keys).
model::Workcell parse_workcell(const YamlReader& r, const YAML::Node& root, const MeshReader& read_mesh);

}  // namespace rdopt::problems
