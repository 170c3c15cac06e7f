// The subcommands of rdopt; each registers itself on the app and runs from
// its callback.
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace rdopt::cli {

/// --seed: a whole number from 0 to 2^64 - 1 (CLI11 would wrap -1 round to 2^64 - 1 and saturate 2^64 to it).
inline const CLI::Validator kSeed(
    [](std::string& text) {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
        return "must be a whole number from 0, got '" + text + "'";
      }
      errno = 0;
      std::strtoull(text.c_str(), nullptr, 10);  // CLI11 would saturate an overflow to 2^64 - 1
      return errno == ERANGE ? "must be at most 18446744073709551615, got " + text : std::string();
    },
    "SEED");

/// --trials, --structures: a whole number from 1 to 10^12 (CLI11 would clamp a
/// larger one to the type's maximum; 10^12 trials would take years).
inline const CLI::Validator kCount(
    [](std::string& text) {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
        return "must be a whole number from 1, got '" + text + "'";
      }
      errno = 0;
      const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
      if (errno == ERANGE || v > 1000000000000ULL) return "must be at most 1000000000000, got " + text;
      return v == 0 ? "must be positive, got 0" : std::string();
    },
    "COUNT");

/// A finite number > 0 (kPositive) or >= 0 (kNonNegative).
inline CLI::Validator finite_at_least(double lowest, bool strict, const char* name) {
  return CLI::Validator(
      [=](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = end != text.c_str() && *end == '\0' && std::isfinite(v) && (strict ? v > lowest : v >= lowest);
        return ok ? std::string()
                  : "must be a finite number " + std::string(strict ? "> " : ">= ") + CLI::detail::to_string(lowest) +
                        ", got '" + text + "'";
      },
      name);
}
inline const CLI::Validator kPositive = finite_at_least(0.0, true, "POSITIVE");
inline const CLI::Validator kNonNegative = finite_at_least(0.0, false, "NONNEGATIVE");

void add_eval_command(CLI::App& app);
void add_urdf_command(CLI::App& app);
void add_solve_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_design_command(CLI::App& app);
void add_enumerate_command(CLI::App& app);
void add_compact_command(CLI::App& app);
/// draw, show, export
void add_show_commands(CLI::App& app);

}  // namespace rdopt::cli
