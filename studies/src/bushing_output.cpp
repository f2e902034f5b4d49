// JSON and CSV output of `cvm fit` (bushing_output.hpp); the cards are in bushing_cards.cpp.
#include "cvm/studies/bushing_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>

namespace cvm::studies {

double reference_frequency(const std::vector<StiffnessPoint>& rows, const FitCardOptions& options) {
  if (options.reference_hz > 0) return options.reference_hz;
  const auto [lo, hi] = std::minmax_element(
      rows.begin(), rows.end(),
      [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
  return std::sqrt(lo->frequency_hz * hi->frequency_hz);
}

void write_fit_json(std::ostream& out, const FitReport& report, const FitCardOptions& options) {
  nlohmann::ordered_json j;
  j["table"] = report.table;
  j["model"] = report.model.name();
  j["error_measure"] =
      "sqrt(sum w |K_model - K_table|^2 / |K_table|^2 / sum w), relative complex stiffness";
  j["per_amplitude"] = report.groups.size() > 1;
  nlohmann::ordered_json fits = nlohmann::ordered_json::array();
  for (std::size_t a = 0; a < report.fits.size(); ++a) {
    const BushingFit& f = report.fits[a];
    nlohmann::ordered_json item;
    item["amplitude"] = f.amplitude;
    item["rows"] = report.groups[a].size();
    item["k0"] = f.parameters[0];
    item["c0"] = f.parameters[1];
    nlohmann::ordered_json branches = nlohmann::ordered_json::array();
    for (int b = 0; b < f.model.maxwell_branches; ++b) {
      const double k = f.parameters[2 + 2 * b], c = f.parameters[3 + 2 * b];
      branches.push_back({{"k", k},
                          {"c", c},
                          {"time_constant_s", c / k},
                          {"corner_hz", k / c / (2 * std::numbers::pi)}});
    }
    item["maxwell"] = branches;
    item["rms_error"] = f.rms_error;
    item["ipopt_status"] = f.status;
    item["converged"] = f.converged;
    item["iterations"] = f.iterations;
    item["starts"] = f.starts;
    item["property_id"] = options.property_id + static_cast<int>(a);
    item["reference_hz"] = reference_frequency(report.groups[a], options);
    fits.push_back(item);
  }
  j["fits"] = fits;
  out << j.dump(2) << "\n";
}

void write_fit_csv(std::ostream& out, const FitReport& report) {
  out << "amplitude,frequency_hz,stiffness,loss_angle_deg,model_stiffness,model_loss_angle_deg,"
         "relative_error\n";
  for (std::size_t a = 0; a < report.fits.size(); ++a) {
    std::vector<StiffnessPoint> rows = report.groups[a];
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& x, const auto& y) { return x.frequency_hz < y.frequency_hz; });
    for (const StiffnessPoint& r : rows) {
      const auto k = bushing_stiffness(report.model, report.fits[a].parameters,
                                       2 * std::numbers::pi * r.frequency_hz);
      out << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.6e}\n", r.amplitude,
                         r.frequency_hz, r.stiffness, r.loss_angle_deg, std::abs(k),
                         std::arg(k) * 180 / std::numbers::pi,
                         std::abs(k - r.complex_stiffness()) / r.stiffness);
    }
  }
}

}  // namespace cvm::studies
