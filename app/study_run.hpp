#pragma once
// `cvm study run STUDY [--out DIR] [--cache DIR | --no-cache]` (docs/studies.md): the base deck
// is read once; each variant is a copy with the study's overrides, solved in process with the
// part superelements kept in memory (component_memory.hpp), so only the first variant reduces
// (or reads from the disk cache) each component. Rows depend on their index alone.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "cvm/studies/study_table.hpp"

namespace cvm::app {

/// Exit codes of `cvm study run`.
inline constexpr int kStudyOk = 0;             ///< every variant solved
inline constexpr int kStudyNotRun = 1;         ///< study file, base deck or output problem: no table
inline constexpr int kStudyVariantsFailed = 3; ///< the table is written; some variants failed

struct StudyRunOptions {
  std::filesystem::path study;
  std::optional<std::filesystem::path> out;  ///< --out; else [output] dir, else "."
  std::optional<std::filesystem::path> cache;  ///< --cache; else the default cache folder
  bool no_cache = false;
  bool progress_tty = false;  ///< redraw one progress line with \r (stderr is a terminal)
};

struct StudyRunOutcome {
  int exit_code = kStudyNotRun;
  studies::StudyTable table;
  std::filesystem::path csv, h5;
};

/// Runs the study; the log (component reuse, summary) goes to `log`, progress and errors to
/// `progress`.
StudyRunOutcome run_study(const StudyRunOptions& options, std::ostream& log, std::ostream& progress);

}  // namespace cvm::app
