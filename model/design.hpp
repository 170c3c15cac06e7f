// A design: the module types J_1..J_N (root to tip) of a catalog and their
// lengths L_1..L_N.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rdopt/model/catalog.hpp"

namespace rdopt::model {

struct Design {
  Structure types;
  std::vector<double> lengths;  ///< metres, one per module
};

/// Tolerance on the length bounds of a module: a length may exceed its bounds
/// by this much (numerical solvers end on the bound up to rounding).
inline constexpr double kLengthBoundTolerance = 1e-9;

/// Throws std::invalid_argument (with the values) unless the design is
/// well-formed: as many lengths as types, every type in the catalog, every
/// length finite and within its type's bounds, and, if expected_modules is
/// given, exactly that many modules.
void validate(const Catalog& catalog, const Design& design, std::optional<int> expected_modules = std::nullopt);

/// Parses and validates in one step.
Design make_design(const Catalog& catalog, std::string_view modules, std::vector<double> lengths,
                   std::optional<int> expected_modules = std::nullopt);

/// E_length = sum of all lengths, jointless modules included.
double total_length(const Design& design);
/// The length part of E_design: sum of each module's length cost per metre
/// times its length (the paper's catalog: the total length).
double length_cost(const Catalog& catalog, const Design& design);
/// E_design = the joint costs plus the length costs (the paper's catalog:
/// E_joint + E_length, the joint count plus the total length).
double e_design(const Catalog& catalog, const Design& design);

}  // namespace rdopt::model
