// The subcommands of rdopt; each registers itself on the app and runs from
// its callback.
#pragma once

#include <CLI/CLI.hpp>

namespace rdopt::cli {

/// --seed: a whole number from 0 (CLI11 would wrap -1 round to 2^64 - 1).
inline const CLI::Validator kSeed(
    [](std::string& text) {
      return text.find_first_not_of("0123456789") == std::string::npos && !text.empty()
                 ? std::string()
                 : "must be a whole number from 0, got '" + text + "'";
    },
    "SEED");

void add_eval_command(CLI::App& app);
void add_urdf_command(CLI::App& app);
void add_solve_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_design_command(CLI::App& app);
void add_enumerate_command(CLI::App& app);
/// draw, show, export
void add_show_commands(CLI::App& app);

}  // namespace rdopt::cli
