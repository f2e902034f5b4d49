// `cvm study run`: the CLI of study_run.hpp (docs/studies.md). Exit codes: 0 every variant
// solved, 1 the study did not run (study file, base deck or output folder problem), 2 usage
// errors, 3 the table is written but some variants failed.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "study_run.hpp"

namespace cvm::app {

namespace {
struct StudyCliOptions {
  std::string study, out, cache;
  bool no_cache = false;
};
}  // namespace

void add_study_command(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "Parameter studies over variants of a deck (docs/studies.md)");
  study->require_subcommand(1);
  auto o = std::make_shared<StudyCliOptions>();
  CLI::App* run = study->add_subcommand("run", "Run every variant of a study file; write <name>_study.csv and .h5");
  run->add_option("study", o->study, "Study file (TOML)")->required();
  run->add_option("--out", o->out, "Directory for the table (default: [output] dir of the study, else .)");
  run->add_option("--cache", o->cache, "Reduction cache folder for part superelements (default as cvm run)");
  run->add_flag("--no-cache", o->no_cache, "Use no disk cache (components are still reduced once per process)");
  run->callback([o] {
    StudyRunOptions options;
    options.study = o->study;
    if (!o->out.empty()) options.out = o->out;
    if (!o->cache.empty()) options.cache = o->cache;
    options.no_cache = o->no_cache;
    options.progress_tty = isatty(STDERR_FILENO) != 0;
    set_exit_code(run_study(options, std::cout, std::cerr).exit_code);
  });
}

}  // namespace cvm::app
