// `cvm fit TABLE.csv --model kv|kv+maxwell:N [-o DIR] [--weights COLUMN]`: identifies a bushing
// model to a dynamic-stiffness table with Ipopt and writes DIR/<stem>_fit.json, _fit.csv and
// _fit.bdf (docs/fit.md). Exit 0 when every amplitude's fit converged, 1 for table errors or a
// fit that did not converge (its files are still written, with the Ipopt status).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "cvm/studies/bushing_fit.hpp"
#include "cvm/studies/bushing_output.hpp"

namespace cvm::app {

namespace {

struct FitOptions {
  std::string table;
  std::string model;
  std::string out = ".";
  std::string weights;
  studies::FitCardOptions cards;
};

int fail(const std::string& message) {
  std::cerr << "cvm fit: error: " << message << "\n";
  return 1;
}

template <class Write>
bool write_file(const std::filesystem::path& path, Write&& write) {
  std::ofstream file(path);
  write(file);
  return static_cast<bool>(file);
}

int fit(const FitOptions& o) {
  studies::FitReport report;
  report.table = o.table;
  try {
    report.model = studies::parse_bushing_model(o.model);
    report.groups =
        studies::split_by_amplitude(studies::read_stiffness_table_file(o.table, o.weights));
    for (const auto& group : report.groups)
      report.fits.push_back(studies::fit_bushing(report.model, group));
  } catch (const std::exception& e) {  // TableError names file:line; the rest name the model
    return fail(e.what());
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) return fail(fmt::format("cannot create {}: {}", o.out, ec.message()));
  const std::string stem = fs::path(o.table).stem().string();
  const fs::path base = fs::path(o.out) / (stem + "_fit");
  try {
    if (!write_file(base.string() + ".json",
                    [&](std::ostream& s) { studies::write_fit_json(s, report, o.cards); }) ||
        !write_file(base.string() + ".csv",
                    [&](std::ostream& s) { studies::write_fit_csv(s, report); }) ||
        !write_file(base.string() + ".bdf",
                    [&](std::ostream& s) { studies::write_fit_bdf(s, report, o.cards); }))
      return fail(fmt::format("cannot write {}.json/.csv/.bdf", base.string()));
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  bool converged = true;
  for (const studies::BushingFit& f : report.fits) {
    std::cout << fmt::format(
        "amplitude {:.6g}: {} rows, rms error {:.4e} (relative), Ipopt {} in {} iterations\n",
        f.amplitude, report.groups[&f - report.fits.data()].size(), f.rms_error, f.status,
        f.iterations);
    converged = converged && f.converged;
  }
  if (report.groups.size() > 1)
    std::cout << fmt::format("{} amplitudes: one parameter set each\n", report.groups.size());
  std::cout << fmt::format("wrote {}.json, .csv, .bdf\n", base.string());
  return converged
             ? 0
             : fail("Ipopt did not converge for every amplitude (see the status in the JSON)");
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fit", "Fit a Kelvin-Voigt + Maxwell bushing model to a dynamic-stiffness table");
  cmd->add_option("table", o->table,
                  "CSV: frequency_hz, amplitude, stiffness (|K*|), loss_angle_deg")
      ->required();
  cmd->add_option("--model", o->model, "kv or kv+maxwell:N (N = 1..8)")->required();
  cmd->add_option("-o,--out", o->out, "Directory for the results (default: current directory)");
  cmd->add_option("--weights", o->weights,
                  "Column of the table with least-squares weights (default: all 1)");
  cmd->add_option("--pid", o->cards.property_id,
                  "PBUSH/PBUSHT id of the first amplitude (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--component", o->cards.component, "PBUSH direction 1..6 (default 1)")
      ->check(CLI::Range(1, 6));
  cmd->add_option("--table-id", o->cards.table_id, "First TABLED1 id (default 1001)")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
         "--ref-hz", o->cards.reference_hz,
         "PBUSH reference frequency (default: geometric mean of the table's frequency range)")
      ->check(CLI::PositiveNumber);
  cmd->callback([o] { set_exit_code(fit(*o)); });
}

}  // namespace cvm::app
