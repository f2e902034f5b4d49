#pragma once
// The files of `cvm fit` (docs/fit.md): a JSON summary, a CSV of table against model, and Nastran
// cards (PBUSH at a reference frequency, PBUSHT with TABLED1 K(f) and B(f)) for each amplitude.
#include <iosfwd>
#include <string>
#include <vector>

#include "cvm/studies/bushing_fit.hpp"

namespace cvm::studies {

struct FitCardOptions {
  int property_id = 1;  // PBUSH/PBUSHT PID of the first amplitude; the next ones count up
  int component = 1;    // PBUSH direction 1..6 the fit is written to
  int table_id = 1001;  // TABLED1 ids: K of amplitude a is table_id + 2a, B is table_id + 2a + 1
  double reference_hz =
      0;  // PBUSH frequency; 0: geometric mean of the lowest and highest table frequency
  int table_points = 41;  // log-spaced TABLED1 points over the table's frequency range
};

// One fit per amplitude group (split_by_amplitude), fits[i] for groups[i].
struct FitReport {
  std::string table;  // the input path, as given
  BushingModel model;
  std::vector<std::vector<StiffnessPoint>> groups;
  std::vector<BushingFit> fits;
};

double reference_frequency(const std::vector<StiffnessPoint>& rows, const FitCardOptions& options);
void write_fit_json(std::ostream& out, const FitReport& report, const FitCardOptions& options);
void write_fit_csv(std::ostream& out, const FitReport& report);
void write_fit_bdf(std::ostream& out, const FitReport& report, const FitCardOptions& options);

}  // namespace cvm::studies
