#pragma once
// The result table of a study: one row per variant (index, parameter values, responses, status
// ok/failed, error message), written as CSV and as HDF5 (docs/studies.md "Output").
#include <filesystem>
#include <string>
#include <vector>

namespace cvm::studies {

struct StudyRow {
  std::size_t index = 0;
  std::vector<double> parameters;
  std::vector<double> responses;  ///< NaN where not evaluated (failed variant)
  bool ok = false;
  std::string error;              ///< empty when ok
  double seconds = 0.0;           ///< wall time of the variant
};

struct StudyTable {
  std::vector<std::string> parameter_names;
  std::vector<std::string> response_names;
  std::vector<StudyRow> rows;  ///< in index order
};

/// CSV text: header `index,<parameters>,<responses>,status,error`; numbers with 17 significant
/// digits (round-trip), NaN as "nan", the error quoted (RFC 4180).
std::string study_csv(const StudyTable& table);

/// Writes `path` as HDF5: group /STUDY with one 1-D dataset per column (INDEX int64, each
/// parameter and response float64 under its name, STATUS and ERROR variable-length strings,
/// SECONDS float64). Throws std::runtime_error naming the file when HDF5 fails.
void write_study_hdf5(const StudyTable& table, const std::filesystem::path& path);

}  // namespace cvm::studies
