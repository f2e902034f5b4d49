// The Nastran cards of `cvm fit` (docs/fit.md), in large field so the reals keep 11 digits:
//   PBUSH  PID K  K1..K6 / blank B B1..B6            nominal values at the reference frequency
//   PBUSHT PID K  TKID1..TKID6 / blank B TBID1..TBID6  frequency tables (QRG PBUSHT: the K, B
//                                                        lines refer to TABLEDi ids per direction)
// The flag of a continuation line is in field 3, under the K of the first line (QRG PBUSH).
//   TABLED1 TID LINEAR LINEAR / x1 y1 x2 y2 ... ENDT
// with K(f) = Re K*(2 pi f) and B(f) = Im K*(2 pi f) / (2 pi f), the viscous equivalent that
// gives the fitted complex stiffness K + i w B at every table frequency.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <ostream>

#include "cvm/bulk_parser/card_writer.hpp"
#include "cvm/studies/bushing_output.hpp"

namespace cvm::studies {

namespace {

std::string real(double v) {
  return fmt::format(" {:<15}", bulk::format_nastran_real(v, 14));  // blanks around each real
}

// Logical fields 2..9 of the first line, then 2..9 of each continuation; each logical line is
// two physical large-field lines of four 16-column fields ("NAME*" then "*" continuations).
void write_large_card(std::ostream& out, const std::string& name, std::vector<std::string> fields) {
  while (fields.size() % 8 != 0) fields.emplace_back();
  for (std::size_t i = 0; i < fields.size(); i += 4) {
    out << fmt::format("{:<8}", i == 0 ? name + "*" : "*");
    for (std::size_t k = i; k < i + 4; ++k) out << fmt::format("{:<16}", fields[k]);
    out << "\n";
  }
}

// One logical line of a flagged card, fields 2..9: `first` (the PID, or blank on a
// continuation), the flag, then `value` in direction `component` (1..6) and blanks elsewhere.
std::vector<std::string> flagged_line(const std::string& first, const std::string& flag,
                                      int component, const std::string& value) {
  std::vector<std::string> f{first, flag, "", "", "", "", "", ""};
  f[1 + static_cast<std::size_t>(component)] = value;
  return f;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

void write_tabled1(std::ostream& out, int id, const std::vector<double>& x,
                   const std::vector<double>& y) {
  std::vector<std::string> f{std::to_string(id), "LINEAR", "LINEAR", "", "", "", "", ""};
  for (std::size_t i = 0; i < x.size(); ++i) {
    f.push_back(real(x[i]));
    f.push_back(real(y[i]));
  }
  f.emplace_back("ENDT");
  write_large_card(out, "TABLED1", f);
}

}  // namespace

void write_fit_bdf(std::ostream& out, const FitReport& report, const FitCardOptions& options) {
  if (options.component < 1 || options.component > 6)
    throw std::invalid_argument(
        fmt::format("component {} is not a PBUSH direction 1..6", options.component));
  out << fmt::format(
      "$ cvm fit {} --model {}: PBUSH at the reference frequency, PBUSHT with TABLED1\n",
      report.table, report.model.name());
  out << fmt::format("$ K(f) = Re K*, B(f) = Im K* / (2 pi f) in direction {} (docs/fit.md)\n",
                     options.component);
  for (std::size_t a = 0; a < report.fits.size(); ++a) {
    const BushingFit& fit = report.fits[a];
    const auto& rows = report.groups[a];
    const int pid = options.property_id + static_cast<int>(a);
    const int tk = options.table_id + 2 * static_cast<int>(a), tb = tk + 1;
    const double f_ref = reference_frequency(rows, options);
    const auto k_ref =
        bushing_stiffness(report.model, fit.parameters, 2 * std::numbers::pi * f_ref);
    out << fmt::format("$ amplitude {:.10g}: rms error {:.4e}, Ipopt {}, reference {:.6g} Hz\n",
                       fit.amplitude, fit.rms_error, fit.status, f_ref);
    std::vector<std::string> pbush =
        flagged_line(std::to_string(pid), "K", options.component, real(k_ref.real()));
    append(pbush, flagged_line("", "B", options.component,
                               real(k_ref.imag() / (2 * std::numbers::pi * f_ref))));
    write_large_card(out, "PBUSH", pbush);
    std::vector<std::string> pbusht =
        flagged_line(std::to_string(pid), "K", options.component, std::to_string(tk));
    append(pbusht, flagged_line("", "B", options.component, std::to_string(tb)));
    write_large_card(out, "PBUSHT", pbusht);

    double f_lo = rows.front().frequency_hz, f_hi = f_lo;
    for (const StiffnessPoint& r : rows) {
      f_lo = std::min(f_lo, r.frequency_hz);
      f_hi = std::max(f_hi, r.frequency_hz);
    }
    const int count = f_hi > f_lo ? std::max(options.table_points, 2) : 1;
    std::vector<double> f, k, b;
    for (int i = 0; i < count; ++i) {
      const double fi = count == 1 ? f_lo : f_lo * std::pow(f_hi / f_lo, i / (count - 1.0));
      const double w = 2 * std::numbers::pi * fi;
      const auto ks = bushing_stiffness(report.model, fit.parameters, w);
      f.push_back(fi);
      k.push_back(ks.real());
      b.push_back(ks.imag() / w);
    }
    write_tabled1(out, tk, f, k);
    write_tabled1(out, tb, f, b);
  }
}

}  // namespace cvm::studies
