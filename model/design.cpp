#include "rdopt/model/design.hpp"

#include "rdopt/model/format.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rdopt::model {

void validate(const Catalog& catalog, const Design& design, std::optional<int> expected_modules) {
  const auto n = design.types.size();
  if (n == 0) throw std::invalid_argument("a design needs at least one module");
  for (ModuleType t : design.types) {
    if (index(t) >= catalog.size()) {
      throw std::invalid_argument("module type " + std::to_string(index(t)) + " is not in the catalog " +
                                  catalog.source() + " (" + std::to_string(catalog.size()) + " types)");
    }
  }
  const std::string structure = catalog.format(design.types);
  if (expected_modules && static_cast<int>(n) != *expected_modules) {
    throw std::invalid_argument("design \"" + structure + "\" has " + std::to_string(n) +
                                " modules, the problem asks for " + std::to_string(*expected_modules));
  }
  if (design.lengths.size() != n) {
    throw std::invalid_argument("design \"" + structure + "\" has " + std::to_string(n) + " modules but " +
                                std::to_string(design.lengths.size()) + " lengths");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double l = design.lengths[i];
    const ModuleSpec& spec = catalog[design.types[i]];
    const std::string which = "length " + std::to_string(i + 1) + " (" + spec.name + ")";
    if (!std::isfinite(l)) {
      throw std::invalid_argument(which + " is not finite: " + format_number(l));
    }
    const Interval b = spec.length;
    if (l < b.lower - kLengthBoundTolerance || l > b.upper + kLengthBoundTolerance) {
      throw std::invalid_argument(which + " = " + format_number(l) + " is outside [" + format_number(b.lower) + ", " +
                                  format_number(b.upper) + "]");
    }
  }
}

Design make_design(const Catalog& catalog, std::string_view modules, std::vector<double> lengths,
                   std::optional<int> expected_modules) {
  Design d{catalog.parse(modules), std::move(lengths)};
  validate(catalog, d, expected_modules);
  return d;
}

double total_length(const Design& design) { return std::accumulate(design.lengths.begin(), design.lengths.end(), 0.0); }

double length_cost(const Catalog& catalog, const Design& design) {
  double cost = 0.0;
  for (std::size_t i = 0; i < design.types.size(); ++i)
    cost += catalog[design.types[i]].length_cost * design.lengths[i];
  return cost;
}

double e_design(const Catalog& catalog, const Design& design) {
  return catalog.joint_cost(design.types) + length_cost(catalog, design);
}

}  // namespace rdopt::model
