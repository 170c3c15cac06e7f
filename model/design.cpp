#include "model/design.hpp"

#include "model/format.hpp"

#include <cctype>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace rdopt::model {

namespace {

std::string quote(char c) {
  std::ostringstream os;
  if (std::isprint(static_cast<unsigned char>(c)) != 0) {
    os << "'" << c << "'";
  } else {
    os << "byte 0x" << std::hex << static_cast<int>(static_cast<unsigned char>(c));
  }
  return os.str();
}

}  // namespace

Structure parse_structure(std::string_view text) {
  Structure types;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == ',' || c == '\t') continue;
    const auto type = module_type_from_letter(c);
    if (!type) {
      throw std::invalid_argument("unknown module type " + quote(c) + " at position " +
                                  std::to_string(i + 1) + " of \"" + std::string(text) +
                                  "\" (expected one of R P Y O S F)");
    }
    types.push_back(*type);
  }
  if (types.empty()) {
    throw std::invalid_argument("empty module list \"" + std::string(text) + "\"");
  }
  return types;
}

std::string format_structure(const Structure& types) {
  std::string out;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i > 0) out += ' ';
    out += letter(types[i]);
  }
  return out;
}

void validate(const Design& design, std::optional<int> expected_modules) {
  const auto n = design.types.size();
  if (n == 0) throw std::invalid_argument("a design needs at least one module");
  if (expected_modules && static_cast<int>(n) != *expected_modules) {
    throw std::invalid_argument("design \"" + format_structure(design.types) + "\" has " +
                                std::to_string(n) + " modules, the problem asks for " +
                                std::to_string(*expected_modules));
  }
  if (design.lengths.size() != n) {
    throw std::invalid_argument("design \"" + format_structure(design.types) + "\" has " +
                                std::to_string(n) + " modules but " +
                                std::to_string(design.lengths.size()) + " lengths");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double l = design.lengths[i];
    const ModuleType t = design.types[i];
    const std::string which = "length " + std::to_string(i + 1) + " (" + letter(t) + ")";
    if (!std::isfinite(l)) {
      throw std::invalid_argument(which + " is not finite: " + format_number(l));
    }
    const Interval b = length_bounds(t);
    if (l < b.lower - kLengthBoundTolerance || l > b.upper + kLengthBoundTolerance) {
      throw std::invalid_argument(which + " = " + format_number(l) + " is outside [" +
                                  format_number(b.lower) + ", " + format_number(b.upper) + "]");
    }
  }
}

Design make_design(std::string_view modules, std::vector<double> lengths,
                   std::optional<int> expected_modules) {
  Design d{parse_structure(modules), std::move(lengths)};
  validate(d, expected_modules);
  return d;
}

int joint_count(const Structure& types) {
  int n = 0;
  for (ModuleType t : types) n += dof(t);
  return n;
}

double total_length(const Design& design) {
  return std::accumulate(design.lengths.begin(), design.lengths.end(), 0.0);
}

double e_design(const Design& design) {
  return joint_count(design.types) + total_length(design);
}

}  // namespace rdopt::model
