#include "study_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <ostream>

#include "component_memory.hpp"
#include "cvm/bulk_parser/cross_reference.hpp"
#include "cvm/studies/sampling.hpp"
#include "cvm/superelements/component_cache.hpp"
#include "rotor_terms.hpp"
#include "study_base.hpp"
#include "study_override.hpp"
#include "study_variant.hpp"
#include "tyre_sweep.hpp"

namespace cvm::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string duration_text(double s) {
  if (s < 120) return fmt::format("{:.1f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

/// One line per component the first time it enters the memory (reduced, or read from the disk
/// cache), so the log shows each component obtained once.
void log_new_components(const ComponentMemory& memory, std::size_t& logged, std::ostream& log) {
  for (; logged < memory.entries().size(); ++logged) {
    const RememberedComponent& e = *memory.entries()[logged];
    log << fmt::format("  SUPERELEMENT {}: {} in {:.3f} s (hash {}){}\n", e.seid,
                       e.from_disk ? "read from the disk cache" : "reduced", e.seconds, e.component.content_hash,
                       e.cache_file.empty() ? "" : ", " + e.cache_file.string());
  }
}

/// Progress with ETA: one line redrawn with \r on a terminal, else a line every ~10 %.
class Progress {
 public:
  Progress(std::ostream& out, std::size_t total, bool tty) : out_(out), total_(total), tty_(tty), start_(Clock::now()) {}
  void update(std::size_t done, std::size_t failed) {
    const double t = since(start_);
    const double eta = done > 0 ? t / static_cast<double>(done) * static_cast<double>(total_ - done) : 0.0;
    const std::string line = fmt::format("study: {}/{} variants ({:.0f} %), {} failed, elapsed {}, ETA {}", done, total_,
                                         100.0 * static_cast<double>(done) / static_cast<double>(total_), failed,
                                         duration_text(t), duration_text(eta));
    if (tty_) {
      out_ << "\r" << line << (done == total_ ? "\n" : "") << std::flush;
      return;
    }
    const std::size_t decile = done * 10 / total_;
    if (decile > last_decile_ || done == total_) {
      last_decile_ = decile;
      out_ << line << "\n" << std::flush;
    }
  }

 private:
  std::ostream& out_;
  std::size_t total_;
  bool tty_;
  Clock::time_point start_;
  std::size_t last_decile_ = 0;
};

}  // namespace

StudyRunOutcome run_study(const StudyRunOptions& o, std::ostream& log, std::ostream& progress) {
  StudyRunOutcome out;
  const auto start = Clock::now();
  auto fail = [&](const std::string& m) {
    progress << "cvm study run: error: " << m << "\n";
    out.exit_code = kStudyNotRun;
    return out;
  };
  studies::StudySpec spec;
  std::optional<studies::Design> design;
  try {
    spec = studies::read_study(o.study);
    design.emplace(spec.parameters, spec.sampling);
  } catch (const studies::StudyError& e) {
    return fail(e.what());
  }
  if (design->size() == 0) return fail(fmt::format("{}: the sampling gives no variant", o.study.string()));

  // The base deck, read and cross-referenced once.
  auto t0 = Clock::now();
  bulk::ReadResult read = bulk::read_deck(spec.base);
  if (!read.diagnostics.has_errors()) bulk::cross_reference_deck(read.deck, read.diagnostics);
  if (read.diagnostics.has_errors()) {
    for (const bulk::Diagnostic& d : read.diagnostics.diagnostics())
      if (d.severity == bulk::Severity::Error) progress << bulk::format_diagnostic(d) << "\n";
    return fail(fmt::format("the base deck {} has {} error(s); nothing was run", spec.base.string(),
                            read.diagnostics.error_count()));
  }
  bulk::Deck& base = read.deck;
  const double read_seconds = since(t0);
  if (!base.executive.sol) return fail(fmt::format("the base deck {} has no SOL statement", spec.base.string()));
  const int sol = *base.executive.sol;
  const bool sweep = (sol == 107 || sol == 110) && (has_rotor_sweep(base) || has_tyre_sweep(base));
  for (const studies::Response& r : spec.responses)
    if (std::string e = response_solution_error(r, sol, sweep); !e.empty()) return fail(e);

  const fs::path out_dir = o.out ? *o.out : !spec.out.empty() ? spec.out : fs::path(".");
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) return fail(fmt::format("{}: cannot create the output folder ({})", out_dir.string(), ec.message()));

  // Solve only what the responses read (study_base.hpp).
  const std::vector<std::string> base_notes = restrict_frequencies(base, spec.responses);
  ComponentMemory memory;
  memory.keep_recovery_points = response_points(spec.responses);
  Sol103Options options;
  options.cache_dir = o.no_cache ? fs::path() : o.cache ? *o.cache : se::default_component_cache_dir();
  options.deck_dir = spec.base.parent_path().empty() ? fs::path(".") : spec.base.parent_path();
  options.memory = &memory;

  const std::size_t n = design->size();
  log << fmt::format("cvm study run {}: study {}, {} variant(s) of {} (SOL {}), {} parameter(s), {} response(s); "
                     "base deck read in {:.3f} s\n",
                     o.study.string(), spec.name, n, spec.base.string(), sol, spec.parameters.size(),
                     spec.responses.size(), read_seconds);
  for (const std::string& note : base_notes) log << "  " << note << "\n";
  studies::StudyTable& table = out.table;
  for (const studies::Parameter& p : spec.parameters) table.parameter_names.push_back(p.name);
  for (const studies::Response& r : spec.responses) table.response_names.push_back(r.name);

  Progress bar(progress, n, o.progress_tty);
  std::size_t logged = 0, failed = 0;
  ModeReferences refs;
  const auto loop_start = Clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    const auto v0 = Clock::now();
    studies::StudyRow row;
    row.index = i;
    row.parameters = design->variant(i);
    bulk::Deck deck = base;
    std::string error;
    for (std::size_t j = 0; j < spec.parameters.size() && error.empty(); ++j)
      error = apply_override(deck, spec.parameters[j], row.parameters[j]);
    if (error.empty()) {
      const VariantResult r = solve_variant(deck, spec.responses, options, refs);
      row.ok = r.ok;
      row.error = r.error;
      row.responses = r.responses;
      // The first variant fixes the roots the tracked-mode responses follow (every row, in any
      // order or rank split, refers to variant 0).
      if (i == 0) refs = mode_references(r);
    } else {
      row.responses.assign(spec.responses.size(), std::nan(""));
      row.error = error;
    }
    row.seconds = since(v0);
    failed += row.ok ? 0 : 1;
    log_new_components(memory, logged, log);
    if (!row.ok) {
      std::string values;
      for (std::size_t j = 0; j < spec.parameters.size(); ++j)
        values += fmt::format("{}{} = {:.6g}", j ? ", " : "", spec.parameters[j].name, row.parameters[j]);
      log << fmt::format("  variant {} ({}) failed: {}\n", i, values, row.error);
    }
    table.rows.push_back(std::move(row));
    bar.update(i + 1, failed);
  }
  const double loop_seconds = since(loop_start);

  out.csv = out_dir / (spec.name + "_study.csv");
  out.h5 = out_dir / (spec.name + "_study.h5");
  try {
    std::ofstream csv(out.csv);
    csv << studies::study_csv(table);
    if (!csv) throw std::runtime_error(fmt::format("{}: cannot write the table", out.csv.string()));
    studies::write_study_hdf5(table, out.h5);
  } catch (const std::exception& e) {
    return fail(e.what());
  }

  for (const auto& e : memory.entries())
    log << fmt::format("  SUPERELEMENT {}: reused from memory (hash {}) by {} variant(s)\n", e->seid,
                       e->component.content_hash, e->uses);
  double first = table.rows.front().seconds, rest = 0.0;
  for (std::size_t i = 1; i < n; ++i) rest += table.rows[i].seconds;
  log << fmt::format("  {} variant(s): {} ok, {} failed; variants {:.1f} s in all, first {:.3f} s (with the "
                     "component reductions), the others {:.4f} s each ({:.0f} variants per minute); total {:.1f} s\n",
                     n, n - failed, failed, loop_seconds, first, n > 1 ? rest / static_cast<double>(n - 1) : 0.0,
                     n > 1 && rest > 0 ? 60.0 * static_cast<double>(n - 1) / rest : 0.0, since(start));
  log << "  wrote " << out.csv.string() << "\n  wrote " << out.h5.string() << "\n";
  out.exit_code = failed == 0 ? kStudyOk : kStudyVariantsFailed;
  return out;
}

}  // namespace cvm::app
