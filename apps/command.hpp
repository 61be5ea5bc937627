#pragma once
// How subcommands plug into the fprm executable: each stage's file defines one add_*_command
// that declares its flags on a CLI11 subcommand and returns the action to run once parsed.

#include <CLI/CLI.hpp>
#include <functional>

namespace fprm::cli {

/// Runs the command after parsing; returns its exit code (exit_codes.hpp). Throws InputError
/// for bad input; main() turns that into one line on stderr and exit code 2.
using Action = std::function<int()>;

/// Registers a subcommand on `app`; `action` receives what to run when it is chosen.
using CommandRegistrar = void (*)(CLI::App& app, Action& action);

void add_solve_command(CLI::App& app, Action& action);
void add_mesh_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_plan_command(CLI::App& app, Action& action);
void add_validate_command(CLI::App& app, Action& action);
void add_sweep_command(CLI::App& app, Action& action);
void add_render_command(CLI::App& app, Action& action);
void add_bench_command(CLI::App& app, Action& action);
void add_study_command(CLI::App& app, Action& action);

}  // namespace fprm::cli
