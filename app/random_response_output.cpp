// add_random_response_files: <stem>_psd.csv, <stem>_rms.csv and the f06 random-response tables
// (see random_response.hpp and docs/random_response.md "Output").
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "cvm/studies/iso2631.hpp"
#include "random_response.hpp"

namespace cvm::app {

namespace {

std::string component_name(int c) {
  static const char* const names[] = {"S", "T1", "T2", "T3", "R1", "R2", "R3"};
  return c >= 0 && c <= 6 ? names[c] : "?";
}

/// MSC's four-letter curve types of XYPLOT requests (DISP, VELO, ACCE).
std::string curve_type(const std::string& quantity) { return quantity.substr(0, 4); }

std::string f06_tables(const std::vector<RandomCurve>& curves) {
  std::ostringstream o;
  // One PSDF table per curve (frequency, PSD), then the summary in the column order of MSC's
  // "X Y - O U T P U T   S U M M A R Y   ( A U T O   O R   P S D F )".
  for (const RandomCurve& c : curves) {
    o << "\n                              R A N D O M   R E S P O N S E   ( P S D F )\n";
    o << fmt::format("      SUBCASE {:<8d} {} PSDF   POINT-ID = {:<10d} COMPONENT = {}\n", c.subcase,
                     curve_type(c.quantity), c.point, component_name(c.component));
    o << "          FREQUENCY           PSDF\n";
    for (std::size_t i = 0; i < c.f.size(); ++i) o << fmt::format("      {:15.6E}  {:15.6E}\n", c.f[i], c.psd[i]);
  }
  o << "\n                   X Y - O U T P U T   S U M M A R Y   ( A U T O   O R   P S D F )\n\n";
  o << " PLOT CURVE SUBCASE  POINT ID  COMPONENT   XMIN-ALL DATA  XMAX-ALL DATA    YMAX-ALL DATA    X FOR YMAX"
       "       RMS VALUE     NO. POSITIVE\n";
  o << " TYPE  TYPE                                                                                               "
       "                   CROSSINGS\n";
  for (const RandomCurve& c : curves) {
    const auto top = std::max_element(c.psd.begin(), c.psd.end());
    const double ymax = top == c.psd.end() ? 0.0 : *top;
    const double xmax = top == c.psd.end() ? 0.0 : c.f[static_cast<std::size_t>(top - c.psd.begin())];
    o << fmt::format(" PSDF {:<5} {:8d} {:9d} {:>9}   {:14.6E} {:14.6E}   {:14.6E} {:14.6E} {:14.6E} {:14.6E}\n",
                     curve_type(c.quantity), c.subcase, c.point, component_name(c.component),
                     c.f.empty() ? 0.0 : c.f.front(), c.f.empty() ? 0.0 : c.f.back(), ymax, xmax, c.rms, c.n0);
  }
  return o.str();
}

}  // namespace

std::string add_random_response_files(const bulk::Deck& deck, const FrequencyResponseOutcome& outcome,
                                      const std::string& stem, OutputFiles& files) {
  const bool any = std::any_of(deck.case_control.subcases.begin(), deck.case_control.subcases.end(),
                               [](const bulk::Subcase& s) { return s.find("RANDOM") != nullptr; }) ||
                   deck.case_control.global.find("RANDOM") != nullptr;
  if (!any) return {};
  const RandomPlan plan = plan_random_response(deck);
  if (!plan.errors.empty()) throw std::runtime_error(plan.errors.front());
  const std::vector<RandomCurve> curves = random_response_curves(deck, plan, outcome);
  std::string psd = "subcase,grid,component,quantity,frequency_hz,psd,weighting,weighted_psd\n";
  std::string rms = "subcase,grid,component,quantity,f_low,f_high,rms,n0,weighting,weighted_rms\n";
  std::string weighted_f06;
  for (const RandomCurve& c : curves) {
    // ISO 2631-1 comfort weighting of seat accelerations (Table 1: x, y W_d, z W_k; the vehicle
    // axes x rearward, y right, z up are the seat's up to sign, which |W|^2 ignores).
    const std::optional<studies::Weighting> w =
        c.quantity == "ACCELERATION" ? studies::seat_weighting(c.component) : std::nullopt;
    const std::string name = w ? std::string(studies::weighting_name(*w)) : "";
    for (std::size_t i = 0; i < c.f.size(); ++i) {
      psd += fmt::format("{},{},{},{},{:.17g},{:.17g},{},", c.subcase, c.point, c.component, c.quantity, c.f[i],
                         c.psd[i], name);
      if (w) psd += fmt::format("{:.17g}", std::pow(studies::weighting_magnitude(*w, c.f[i]), 2) * c.psd[i]);
      psd += '\n';
    }
    rms += fmt::format("{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{},", c.subcase, c.point, c.component, c.quantity,
                       c.f.empty() ? 0.0 : c.f.front(), c.f.empty() ? 0.0 : c.f.back(), c.rms, c.n0, name);
    if (w && c.f.size() >= 2) {
      const double a_w = studies::weighted_rms(*w, c.f, c.psd);
      rms += fmt::format("{:.17g}", a_w);
      weighted_f06 += fmt::format("      {:8d} {:9d} {:>9}   {:>9}   {:14.6E} {:14.6E}\n", c.subcase, c.point,
                                  component_name(c.component), name, c.rms, a_w);
    }
    rms += '\n';
  }
  files.add(stem + "_psd.csv", std::move(psd));
  files.add(stem + "_rms.csv", std::move(rms));
  std::string f06 = f06_tables(curves);
  if (!weighted_f06.empty())
    f06 += "\n                   I S O   2 6 3 1 - 1   W E I G H T E D   A C C E L E R A T I O N\n\n"
           "       SUBCASE  POINT ID  COMPONENT   WEIGHTING      RMS VALUE    WEIGHTED RMS\n" +
           weighted_f06;
  return f06;
}

}  // namespace cvm::app
