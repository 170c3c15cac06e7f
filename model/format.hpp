// Shortest text that reads back as the same double (std::to_chars).
#pragma once

#include <charconv>
#include <string>

namespace rdopt::model {

inline std::string format_number(double x) {
  if (x == 0.0) return "0";  // also -0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace rdopt::model
