// `cvm run DECK [--out DIR]`: run the deck's solution sequence (SOL 101, 103, 107 or 110) and write
// DIR/<stem>.f06 and its CSV files (SOL 103: <stem>_modes.csv, <stem>.json and, with DISPLACEMENT
// output, <stem>_modes.vtu for ParaView; SOL 101: see sol101_output.hpp; SOL 107/110:
// complex_modes_output.hpp). Exit 0 on success, 1 for deck or
// solution errors (nothing is written then), 2 for usage errors (CLI11). SOL 145/146 run their
// real-modes stage, write its results and exit 1 (the aeroelastic stage is not supported yet).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "aeroelastic_stage.hpp"
#include "commands.hpp"
#include "cvm/bulk_parser/cross_reference.hpp"
#include "cvm/postproc/csv_writer.hpp"
#include "cvm/postproc/json_writer.hpp"
#include "cvm/postproc/nastran_hdf5.hpp"
#include "cvm/superelements/component_cache.hpp"
#include "output_files.hpp"
#include "random_response.hpp"
#include "sol103.hpp"
#include "sol108_output.hpp"
#include "sol111.hpp"
#include "sol101.hpp"
#include "sol101_output.hpp"
#include "sol101_summary.hpp"
#include "sol103_f06.hpp"
#include "complex_modes_output.hpp"
#include "sol107.hpp"
#include "sol110.hpp"
#include "rotor_terms.hpp"
#include "speed_sweep_output.hpp"
#include "tyre_sweep.hpp"

namespace cvm::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RunOptions {
  std::string deck;
  std::string out = ".";
  std::string cache;      ///< --cache DIR; empty: the default cache folder
  bool no_cache = false;  ///< --no-cache
  int vtu_modes = Sol103Options{}.vtu_modes;  ///< --vtu-modes N (0: all)
};

/// The reduction cache folder: --cache, else the default (component_cache.hpp), none with
/// --no-cache.
fs::path cache_dir(const RunOptions& o) {
  if (o.no_cache) return {};
  if (!o.cache.empty()) return o.cache;
  return se::default_component_cache_dir();
}

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void print_diagnostics(const bulk::DiagnosticSink& sink) {
  for (const bulk::Diagnostic& d : sink.diagnostics())
    if (d.severity != bulk::Severity::Note) std::cerr << bulk::format_diagnostic(d) << "\n";
  if (sink.dropped() > 0) std::cerr << fmt::format("... and {} more errors not shown\n", sink.dropped());
}

int fail(const std::string& message) {
  std::cerr << "cvm run: error: " << message << "\n";
  return 1;
}

std::string frequency_range(const postproc::RealModesTable& t) {
  if (t.rows.empty()) return "no modes";
  return fmt::format("{} modes, {:.6g} .. {:.6g} Hz", t.rows.size(), t.rows.front().cycles,
                     t.rows.back().cycles);
}

/// <stem>_modes.csv for the first system (residual) table, <stem>_modes_subcase<n>.csv for the
/// others; fixed-interface tables get _se<n>_fixed_interface (parts) or _fixed_interface.
std::string modes_csv_name(const std::string& stem, const SubcaseModes& r, bool& first_system) {
  const bool fixed_interface = !r.table.note.empty();
  if (fixed_interface && r.table.superelement.value_or(0) > 0)
    return fmt::format("{}_modes_se{}_fixed_interface.csv", stem, *r.table.superelement);
  if (fixed_interface) return fmt::format("{}_modes_subcase{}_fixed_interface.csv", stem, r.subcase);
  if (first_system) {
    first_system = false;
    return stem + "_modes.csv";
  }
  return fmt::format("{}_modes_subcase{}.csv", stem, r.subcase);
}

/// Every output file's text, then all written at once (temp names, then renames).
OutputFiles results_files(const bulk::Deck& deck, const Sol103Outcome& outcome, const std::string& stem) {
  OutputFiles files;
  std::ostringstream f06;
  write_sol103_f06(f06, deck, outcome);
  files.add(stem + ".f06", f06.str());
  if (outcome.extseout) files.add(stem + ".pch", outcome.extseout->punch);
  postproc::ResultsDocument doc;
  doc.deck = stem;
  doc.grid_point_weight = outcome.weight;
  bool first_system = true;
  for (const SubcaseModes& r : outcome.subcases) {
    std::ostringstream csv;
    postproc::write_modes_csv(csv, r.table);
    files.add(modes_csv_name(stem, r, first_system), csv.str());
    doc.real_modes.push_back(r.table);
    if (r.vectors) doc.real_eigenvectors.push_back(*r.vectors);
    for (const postproc::RealEigenvectors& v : r.interior_vectors) doc.real_eigenvectors.push_back(v);
    // run_sol103 fills modes_vtu for the first residual subcase with DISPLACEMENT output only.
    if (!r.modes_vtu.empty()) files.add(stem + "_modes.vtu", r.modes_vtu);
  }
  std::ostringstream json;
  postproc::write_json(json, doc);
  files.add(stem + ".json", json.str());
  // The same modes in the MSC Nastran HDF5 schema (docs/hdf5_output.md).
  postproc::NastranHdf5Results h5{doc.real_modes, doc.real_eigenvectors, {}};
  files.add(stem + ".h5", postproc::nastran_hdf5_image(h5));
  return files;
}

Sol103Options solution_options(const RunOptions& o) {
  Sol103Options options;
  options.cache_dir = cache_dir(o);
  options.vtu_modes = o.vtu_modes;
  options.deck_dir = fs::path(o.deck).parent_path();
  if (options.deck_dir.empty()) options.deck_dir = ".";
  return options;
}

/// SOL 101: solve, write every file at once, print a short summary.
int run_statics(const RunOptions& o, const bulk::Deck& deck, StageTimes& times, Clock::time_point start) {
  Sol101Outcome outcome;
  try {
    outcome = run_sol101(deck, times, solution_options(o));
  } catch (const std::exception& e) {
    return fail(fmt::format("internal error in the SOL 101 solution ({}); no results were written", e.what()));
  }
  for (const std::string& w : outcome.warnings) std::cerr << w << "\n";
  if (!outcome.ok()) {
    // Deck errors carry their "file:line: error:" already; fatal messages get Nastran's "***".
    for (const std::string& e : outcome.errors)
      std::cerr << (e.find(": error: ") != std::string::npos ? "" : "*** ") << e << "\n";
    return fail("the SOL 101 solution stopped; no results were written");
  }
  auto t0 = Clock::now();
  const std::string stem = fs::path(o.deck).stem().string();
  std::vector<fs::path> written;
  try {
    written = sol101_files(deck, outcome, stem).write_all(o.out);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  times.output = since(t0);
  std::cout << fmt::format("cvm run {}: SOL 101, {} subcase(s)\n", o.deck, outcome.subcases.size());
  print_component_reports(outcome.components);
  const std::vector<StaticSummaryRow> summary = static_summary(outcome);
  for (const StaticSubcase& r : outcome.subcases) {
    const postproc::ResultantRows& ol = r.residual_results.oload_resultant;
    const std::array<double, 6> load = postproc::resultant_totals(ol);
    std::cout << fmt::format("  SUBCASE {}: LOAD = {}, g-set {} DOFs, f-set {} DOFs, AUTOSPC constrained {} DOF(s); "
                             "applied load F = ({:.6g}, {:.6g}, {:.6g}), EPSILON {:.2e}\n",
                             r.subcase, r.load_set, r.g_size, r.f_size, r.autospc.size(), load[0], load[1], load[2],
                             r.epsilon);
    for (const StaticSummaryRow& row : summary)
      if (row.subcase == r.subcase)
        std::cout << fmt::format("    {}: {}\n",
                                 row.superelement.value_or(0) > 0 ? fmt::format("SUPERELEMENT {}", *row.superelement)
                                                                  : std::string("residual"),
                                 summary_text(row));
  }
  std::cout << fmt::format("  times: read {:.3f} s, assemble {:.3f} s, reduce {:.3f} s, solve {:.3f} s, output "
                           "{:.3f} s, total {:.3f} s\n",
                           times.read, times.assemble, times.reduce, times.eigen, times.output, since(start));
  for (const fs::path& p : written) std::cout << "  wrote " << p.string() << "\n";
  return 0;
}

/// SOL 107 (direct) and SOL 110 (modal) complex eigenvalues: solve, write every file at once,
/// print a short summary.
int run_complex_modes(const RunOptions& o, const bulk::Deck& deck, int sol, StageTimes& times,
                      Clock::time_point start) {
  ComplexOutcome outcome;
  try {
    outcome = sol == 107 ? run_sol107(deck, times, solution_options(o)) : run_sol110(deck, times, solution_options(o));
  } catch (const std::exception& e) {
    return fail(fmt::format("internal error in the SOL {} solution ({}); no results were written", sol, e.what()));
  }
  for (const std::string& w : outcome.warnings) std::cerr << w << "\n";
  if (!outcome.ok()) {
    for (const std::string& e : outcome.errors)
      std::cerr << (e.find(": error: ") != std::string::npos ? "" : "*** ") << e << "\n";
    return fail(fmt::format("the SOL {} solution stopped; no results were written", sol));
  }
  auto t0 = Clock::now();
  const std::string stem = fs::path(o.deck).stem().string();
  std::vector<fs::path> written;
  try {
    written = complex_modes_files(deck, outcome, stem).write_all(o.out);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  times.output = since(t0);
  std::cout << fmt::format("cvm run {}: SOL {} ({} complex eigenvalues), {} subcase(s)\n", o.deck, sol,
                           sol == 107 ? "direct" : "modal", outcome.subcases.size());
  print_component_reports(outcome.components);
  for (const SubcaseComplexModes& r : outcome.subcases) {
    std::cout << fmt::format("  SUBCASE {}: p-set {} DOFs, d-set {} DOFs{}, {}{}: {} root(s)\n", r.subcase, r.g_size,
                             r.d_size, r.h_size > 0 ? fmt::format(", h-set {} DOFs", r.h_size) : "", r.method,
                             r.real_method.empty() ? "" : " on the modes of " + r.real_method, r.table.roots.size());
    std::cout << "    " << r.summary.brief_report() << "\n";
  }
  std::cout << fmt::format("  times: read {:.3f} s, assemble {:.3f} s, eigen {:.3f} s, output {:.3f} s, total {:.3f} s\n",
                           times.read, times.assemble, times.eigen, times.output, since(start));
  for (const fs::path& p : written) std::cout << "  wrote " << p.string() << "\n";
  return 0;
}

int run(const RunOptions& o) {
  StageTimes times;
  const auto start = Clock::now();
  auto t0 = start;
  bulk::ReadResult read = bulk::read_deck(o.deck);
  if (!read.diagnostics.has_errors()) bulk::cross_reference_deck(read.deck, read.diagnostics);
  times.read = since(t0);
  print_diagnostics(read.diagnostics);
  if (read.diagnostics.has_errors())
    return fail(fmt::format("{} has {} error(s); nothing was run", o.deck, read.diagnostics.error_count()));
  const bulk::Deck& deck = read.deck;
  if (!deck.executive.sol) return fail("the deck has no SOL statement (cvm supports SOL 101, 103, 107, 108, 110 and 111)");
  const int sol = *deck.executive.sol;
  if (sol == 101) return run_statics(o, deck, times, start);
  // RMETHOD = n (NX ROTORD) or SPEED(LIST) = n (TYRE/CENTRIF): one complex eigen solution per
  // speed (speed_sweep.hpp).
  if ((sol == 107 || sol == 110) && (has_rotor_sweep(deck) || has_tyre_sweep(deck))) return run_speed_sweep_command(o.deck, o.out, deck, sol, solution_options(o));
  if (sol == 107 || sol == 110) return run_complex_modes(o, deck, sol, times, start);
  if (sol == 108 || sol == 111) return run_frequency_response_command(o.deck, o.out, deck, sol, solution_options(o));
  const std::optional<std::string> aero_stage = aeroelastic_stage_name(sol);
  if (sol != 103 && !aero_stage)
    return fail(fmt::format("SOL {} is not supported yet (cvm supports SOL 101, 103, 107, 108, 110 and 111); SOL 145 and 146 run their "
                            "real-modes stage only", deck.executive.sol_name));

  Sol103Outcome outcome;
  try {
    outcome = run_sol103(deck, times, solution_options(o));
  } catch (const std::exception& e) {
    // A library failure the model checks did not foresee: report it, write nothing.
    return fail(fmt::format("internal error in the SOL 103 solution ({}); no results were written",
                            e.what()));
  }
  for (const std::string& w : outcome.warnings) std::cerr << w << "\n";
  if (!outcome.ok()) {
    for (const std::string& e : outcome.errors) std::cerr << "*** " << e << "\n";
    return fail("the SOL 103 solution stopped; no results were written");
  }

  outcome.user_warnings = aeroelastic_stage_warnings(deck, sol);

  t0 = Clock::now();
  const std::string stem = fs::path(o.deck).stem().string();
  std::vector<fs::path> written;
  try {
    written = results_files(deck, outcome, stem).write_all(o.out);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  times.output += since(t0);  // run_sol103 already counted the .vtu text

  std::cout << fmt::format("cvm run {}: SOL {}{}, {} subcase(s)\n", o.deck, sol,
                           aero_stage ? " (real-modes stage only)" : "", outcome.subcases.size());
  print_component_reports(outcome.components);
  if (outcome.extseout) {
    std::cout << fmt::format("  EXTSEOUT: external superelement {} with {} a-set DOFs punched as DMIG to {}.pch (no eigen solution)\n",
                             outcome.extseout->request.extid, outcome.extseout->a_size, stem);
  }
  for (const SubcaseModes& r : outcome.subcases) {
    const std::string label =
        r.table.superelement ? fmt::format("SUPERELEMENT {} SUBCASE {}{}", *r.table.superelement, r.subcase,
                                           r.table.note.empty() ? "" : " fixed-interface modes")
                             : fmt::format("SUBCASE {}{}", r.subcase, r.table.note.empty() ? "" : " fixed-interface modes");
    std::cout << fmt::format("  {}: g-set {} DOFs, {}-set {} DOFs, AUTOSPC constrained {} "
                             "DOF(s), {}: {}\n",
                             label, r.g_size, r.table.note.empty() ? "a" : "o", r.a_size, r.autospc.size(), r.method,
                             frequency_range(r.table));
    if (r.checks.modes == 0 && !r.table.rows.empty())
      std::cout << "    fixed-interface modes of a reused component (checked when it was reduced)\n";
    else if (r.dense)
      std::cout << fmt::format("    dense eigen solution of the {}-DOF a-set (Lanczos finds at most "
                               "n - 1 modes)\n", r.a_size);
    else
      std::cout << "    " << r.summary.brief_report() << "\n";
    std::cout << "    eigenpair checks: " << r.checks.summary_line() << "\n";
  }
  std::cout << fmt::format("  times: read {:.3f} s, assemble {:.3f} s, reduce {:.3f} s, eigen "
                           "{:.3f} s, output {:.3f} s (modes .vtu {:.3f} s), total {:.3f} s\n",
                           times.read, times.assemble, times.reduce, times.eigen, times.output,
                           times.modes_vtu, since(start));
  for (const fs::path& p : written) std::cout << "  wrote " << p.string() << "\n";
  if (aero_stage) {
    // The results of the modes stage are written, but what the user asked for did not happen:
    // batch scripts must see a failure.
    for (const std::string& w : outcome.user_warnings) std::cerr << "*** USER WARNING MESSAGE: " << w << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a deck (SOL 101 statics, SOL 103 real modes, SOL 107/110 complex modes) and write its results");
  cmd->add_option("deck", options->deck, "Nastran input deck")->required();
  cmd->add_option("--out", options->out, "Directory for the results (default: current directory)");
  cmd->add_option("--cache", options->cache,
                  "Reduction cache folder for part superelements (default: $CVM_CACHE_DIR, else "
                  "$XDG_CACHE_HOME/cvm/components, else ~/.cache/cvm/components)");
  cmd->add_flag("--no-cache", options->no_cache, "Reduce every part superelement, read and write no cache");
  cmd->add_option("--vtu-modes", options->vtu_modes,
                  "SOL 103: mode shapes written to <stem>_modes.vtu (default 20, 0: all; the f06, CSV and "
                  "JSON keep every mode)")
      ->check(CLI::Range(0, 1000000));
  cmd->callback([options] { set_exit_code(run(*options)); });
}

}  // namespace cvm::app
