// A design: the module types J_1..J_N (root to tip) and their lengths L_1..L_N.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/module.hpp"

namespace rdopt::model {

using Structure = std::vector<ModuleType>;

struct Design {
  Structure types;
  std::vector<double> lengths;  ///< metres, one per module
};

/// Tolerance on the length bounds of a module: a length may exceed its bounds
/// by this much (numerical solvers end on the bound up to rounding).
inline constexpr double kLengthBoundTolerance = 1e-9;

/// Parses "P F O F O F" (letters separated by blanks or commas, or run together
/// as "PFOFOF"). Throws std::invalid_argument naming the offending character.
Structure parse_structure(std::string_view text);
/// "P F O F O F".
std::string format_structure(const Structure& types);

/// Throws std::invalid_argument (with the values) unless the design is
/// well-formed: as many lengths as types, every length finite and within its
/// type's bounds, and, if expected_modules is given, exactly that many modules.
void validate(const Design& design, std::optional<int> expected_modules = std::nullopt);

/// Parses and validates in one step.
Design make_design(std::string_view modules, std::vector<double> lengths,
                   std::optional<int> expected_modules = std::nullopt);

/// E_joint = N_R + N_P + N_Y + 2 N_O + N_S: the number of joint variables.
int joint_count(const Structure& types);
/// E_length = sum of all lengths, F modules included.
double total_length(const Design& design);
/// E_design = E_joint + E_length.
double e_design(const Design& design);

}  // namespace rdopt::model
