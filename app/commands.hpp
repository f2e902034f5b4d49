#pragma once
// Registration of the cvm subcommands; each sets the process exit code through set_exit_code.
#include <CLI/CLI.hpp>

namespace cvm::app {

void add_check_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_reduce_command(CLI::App& app);
void add_expand_command(CLI::App& app);
void add_vehicle_command(CLI::App& app);
void add_road_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_study_command(CLI::App& app);

void set_exit_code(int code);
int exit_code();

}  // namespace cvm::app
