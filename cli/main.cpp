// rdopt: designs serial robots from joint modules for a set of target poses.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "cli/build_commit.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/mpi.hpp"

namespace {

// One line, exit code 2, for every mistake of the user's; control characters
// (from a file or an argument) are shown escaped, not sent to the terminal.
int fail(const std::string& message) {
  std::string line;
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      line += ' ';
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", u);
      line += esc;
    } else {
      line += c;
    }
  }
  std::fprintf(stderr, "rdopt: error: %s\n", line.c_str());
  return 2;
}

// "; see 'rdopt solve --help'": the subcommand's help, where one was named.
std::string help_hint(int argc, char** argv) {
  const bool sub = argc > 1 && argv[1][0] != '-';
  return "; see 'rdopt " + (sub ? std::string(argv[1]) + " " : std::string()) + "--help'";
}

}  // namespace

int main(int argc, char** argv) {
  // Declared first, so MPI ends after the error line is printed.
  std::unique_ptr<rdopt::solver::mpi::Session> mpi;
  if (rdopt::cli::wants_mpi(argc, argv)) {
    try {
      if (rdopt::cli::start_mpi(argc, argv, mpi)) return 0;  // a worker rank, done serving
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  CLI::App app{
      "rdopt - robot design optimisation with rotational and prismatic joint modules.\n"
      "Finds serial robots built from R P Y O S F modules that trade task error (E_task)\n"
      "against design cost (E_design = DOF + total length)."};
  app.name("rdopt");
  app.require_subcommand(1);
  app.set_version_flag("--version", rdopt::cli::build_description());
  app.footer(
      "Examples:\n"
      "  rdopt eval --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045\n"
      "  rdopt urdf --problem problems/arm.yaml --modules \"P F O F O F\" --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o "
      "robot.urdf\n"
      "Run 'rdopt SUBCOMMAND --help' for a subcommand's options.\n");
  rdopt::cli::add_eval_command(app);
  rdopt::cli::add_urdf_command(app);
  rdopt::cli::add_solve_command(app);
  rdopt::cli::add_verify_command(app);
  rdopt::cli::add_design_command(app);
  rdopt::cli::add_enumerate_command(app);
  rdopt::cli::add_show_commands(app);
  rdopt::cli::add_compact_command(app);
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->get_name() == argv[1];
    }
    if (!found) return fail("unknown subcommand '" + std::string(argv[1]) + "' (expected one of: " + known + ")");
  }
  try {
    app.parse(argc, argv);
    return rdopt::cli::StopOnSignal::exit_code();
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ConversionError& e) {
    // CLI11 says "Could not convert: --time = abc": the option, then what it could not read.
    const std::string what = e.what(), head = "Could not convert: ";
    const std::size_t eq = what.find(" = ");
    if (what.rfind(head, 0) != 0 || eq == std::string::npos) return fail(what + help_hint(argc, argv));
    return fail(what.substr(head.size(), eq - head.size()) + ": '" + what.substr(eq + 3) + "' is not a number" +
                help_hint(argc, argv));
  } catch (const CLI::ParseError& e) {
    return fail(e.what() + help_hint(argc, argv));
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
