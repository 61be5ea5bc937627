// The fprm command: one subcommand per stage. Flags are parsed by CLI11; every error becomes
// one line on stderr and a documented exit code (apps/exit_codes.hpp).

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "fprm/geometry/input_error.hpp"

int main(int argc, char** argv) {
  using namespace fprm;
  CLI::App app{"fprm: quasi-static path planning for elastic plates held by two opposite edges"};
  app.require_subcommand(1);
  cli::Action action;
  for (cli::CommandRegistrar add :
       {&cli::add_solve_command, &cli::add_mesh_command, &cli::add_check_command,
        &cli::add_plan_command, &cli::add_validate_command, &cli::add_sweep_command,
        &cli::add_render_command, &cli::add_bench_command, &cli::add_study_command})
    add(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    std::cerr << "fprm: " << error.what() << " (see --help)\n";
    return exit_code::bad_input;
  }
  try {
    return action();
  } catch (const InputError& error) {
    std::cerr << "fprm: " << error.what() << "\n";
    return exit_code::bad_input;
  } catch (const std::exception& error) {
    std::cerr << "fprm: internal error: " << error.what() << "\n";
    return exit_code::internal_error;
  }
}
