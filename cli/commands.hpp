// The subcommands of rdopt; each registers itself on the app and runs from
// its callback.
#pragma once

#include <CLI/CLI.hpp>

namespace rdopt::cli {

void add_eval_command(CLI::App& app);
void add_urdf_command(CLI::App& app);
void add_solve_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_design_command(CLI::App& app);
void add_enumerate_command(CLI::App& app);
/// draw, show, export
void add_show_commands(CLI::App& app);

}  // namespace rdopt::cli
