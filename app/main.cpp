// cvm: the command-line entry point. Each subcommand lives in its own file (check_command.cpp, ...).
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cvm: Complete Vehicle Model (Nastran-style vehicle dynamics)"};
  app.set_version_flag("--version", std::string("cvm ") + CVM_VERSION);
  app.require_subcommand(1);
  cvm::app::add_check_command(app);
  cvm::app::add_run_command(app);
  cvm::app::add_reduce_command(app);
  cvm::app::add_expand_command(app);
  cvm::app::add_vehicle_command(app);
  cvm::app::add_road_command(app);
  cvm::app::add_fit_command(app);
  cvm::app::add_study_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors exit 2, as documented for `cvm check`
  }
  return cvm::app::exit_code();
}
