#include "study_variant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>

#include "cvm/studies/iso2631.hpp"
#include "random_response.hpp"
#include "rotor_terms.hpp"
#include "sol101.hpp"
#include "sol107.hpp"
#include "sol108.hpp"
#include "sol110.hpp"
#include "sol111.hpp"
#include "speed_sweep.hpp"
#include "tyre_sweep.hpp"

namespace cvm::app {

namespace {

using studies::Response;
using studies::ResponseKind;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The messages of a failed solution, joined (the first few).
std::string joined(const std::vector<std::string>& errors) {
  std::string out;
  for (std::size_t i = 0; i < errors.size() && i < 3; ++i) out += (i ? "; " : "") + errors[i];
  if (errors.size() > 3) out += fmt::format("; ... ({} more)", errors.size() - 3);
  return out;
}

/// The complex FRF of (grid, component) at each frequency of the first subcase holding it:
/// residual p-set first, then the recovered points of each part.
std::optional<std::vector<std::complex<double>>> frf_series(const FrequencyResponseSubcase& s, const Response& r) {
  std::vector<std::complex<double>> out;
  if (const int d = s.dofs.dof(r.grid, r.component); d >= 0) {
    for (const Eigen::VectorXcd& u : s.u) out.push_back(u(d));
    return out;
  }
  for (const PartFrequencyResponse& p : s.parts)
    if (const int d = p.dofs.dof(r.grid, r.component); d >= 0) {
      for (const Eigen::VectorXcd& u : p.u) out.push_back(u(d));
      return out;
    }
  return std::nullopt;
}

/// Peak or RMS of |x(f)| over [f1, f2], x = u (displacement), i w u (velocity) or -w^2 u
/// (acceleration). RMS over frequency, sqrt(1/(f_b - f_a) integral |x|^2 df) by the trapezoidal
/// rule on the solved frequencies f_a..f_b inside the band (as scripts/truck_summary.py).
std::string frf_value(const FrequencyResponseOutcome& o, const Response& r, double& value) {
  for (const FrequencyResponseSubcase& s : o.subcases) {
    const auto series = frf_series(s, r);
    if (!series) continue;
    std::vector<std::pair<double, double>> band;
    for (std::size_t k = 0; k < s.frequencies.size(); ++k) {
      const double f = s.frequencies[k];
      if (f < r.f1 - 1e-9 || f > r.f2 + 1e-9) continue;
      const double w = 2.0 * std::numbers::pi * f;
      const double scale = r.quantity == studies::FrfQuantity::Acceleration ? w * w
                           : r.quantity == studies::FrfQuantity::Velocity   ? w
                                                                            : 1.0;
      band.emplace_back(f, scale * std::abs((*series)[k]));
    }
    if (band.empty()) return fmt::format("response {}: no solved frequency in [{}, {}] Hz", r.name, r.f1, r.f2);
    if (r.kind == ResponseKind::FrfPeak) {
      value = 0.0;
      for (const auto& [f, a] : band) value = std::max(value, a);
      return {};
    }
    if (band.size() < 2) {
      value = band.front().second;
      return {};
    }
    double area = 0.0;
    for (std::size_t k = 1; k < band.size(); ++k)
      area += 0.5 * (band[k - 1].second * band[k - 1].second + band[k].second * band[k].second) *
              (band[k].first - band[k - 1].first);
    value = std::sqrt(area / (band.back().first - band.front().first));
    return {};
  }
  return fmt::format("response {}: grid {} component {} is not in the frequency response (residual p-set or a "
                     "part's recovered points: add it to the DISPLACEMENT request of its subcase)", r.name, r.grid,
                     r.component);
}

bool is_road(const Response& r) { return r.kind == ResponseKind::RoadRms || r.kind == ResponseKind::RoadWeightedRms; }

/// RMS, or ISO 2631-1 weighted RMS (seat axes: 1, 2 W_d, 3 W_k), of the random-response PSD of
/// the response's grid, component and quantity, over the deck's frequency list (as <stem>_rms.csv).
std::string road_value(const std::vector<RandomCurve>& curves, const Response& r, double& value) {
  const char* quantity = r.quantity == studies::FrfQuantity::Acceleration ? "ACCELERATION"
                         : r.quantity == studies::FrfQuantity::Velocity   ? "VELOCITY"
                                                                          : "DISPLACEMENT";
  for (const RandomCurve& c : curves) {
    if (c.point != r.grid || c.component != r.component || c.quantity != quantity) continue;
    if (r.kind == ResponseKind::RoadRms) {
      value = c.rms;
      return {};
    }
    const std::optional<studies::Weighting> w = studies::seat_weighting(c.component);
    if (!w || c.f.size() < 2) return fmt::format("response {}: no ISO 2631-1 seat weighting for component {}", r.name, c.component);
    value = studies::weighted_rms(*w, c.f, c.psd);
    return {};
  }
  return fmt::format("response {}: grid {} component {} has no {} PSD (request it in the RANDOM subcase; a component "
                     "whose PSD is zero everywhere is left out)", r.name, r.grid, r.component, quantity);
}

/// The oscillating root (imag > 0) nearest in frequency to `target`.
const postproc::ComplexRoot* nearest_root(const postproc::ComplexEigenSummary& t, double target) {
  const postproc::ComplexRoot* best = nullptr;
  for (const postproc::ComplexRoot& root : t.roots)
    if (root.imag > 0 && (!best || std::abs(root.frequency - target) < std::abs(best->frequency - target))) best = &root;
  return best;
}

std::string static_value(const Sol101Outcome& o, const Response& r, double& value) {
  if (r.component < 1 || r.component > 6) return fmt::format("response {}: component must be 1-6", r.name);
  for (const StaticSubcase& s : o.subcases) {
    std::vector<const StaticResults*> all{&s.residual_results};
    for (const StaticResults& p : s.part_results) all.push_back(&p);
    for (const StaticResults* res : all)
      for (const postproc::RealPointValues& v : res->displacements)
        if (v.point_id == r.grid) {
          value = v.values[static_cast<std::size_t>(r.component - 1)];
          return {};
        }
  }
  return fmt::format("response {}: grid {} is not in the DISPLACEMENT output of the SOL 101 solution", r.name, r.grid);
}

}  // namespace

std::string response_solution_error(const Response& r, int sol, bool speed_sweep) {
  switch (r.kind) {
    case ResponseKind::FrfPeak:
    case ResponseKind::FrfRms:
      if (sol == 108 || sol == 111) return {};
      return fmt::format("{}: response {}: an FRF response needs a SOL 108 or 111 base deck (this one is SOL {})", r.where,
                         r.name, sol);
    case ResponseKind::ModeFrequency:
    case ResponseKind::ModeDamping:
      if ((sol == 107 || sol == 110) && !speed_sweep) return {};
      return fmt::format("{}: response {}: a tracked mode needs a SOL 107 or 110 base deck at one speed (this one is SOL {}{})",
                         r.where, r.name, sol, speed_sweep ? " with a speed list" : "");
    case ResponseKind::MinDamping:
      if ((sol == 107 || sol == 110) && speed_sweep) return {};
      return fmt::format("{}: response {}: min_damping needs a SOL 107 or 110 base deck with SPEED(LIST) = n (or RMETHOD)",
                         r.where, r.name);
    case ResponseKind::RoadRms:
    case ResponseKind::RoadWeightedRms:
      if (sol == 108 || sol == 111) return {};
      return fmt::format("{}: response {}: a road response needs a SOL 108 or 111 base deck with RANDOM = n (this one is "
                         "SOL {})", r.where, r.name, sol);
    case ResponseKind::StaticDeflection:
      if (sol == 101) return {};
      return fmt::format("{}: response {}: static_deflection needs a SOL 101 base deck (this one is SOL {})", r.where,
                         r.name, sol);
  }
  return "unknown response";
}

ModeReferences mode_references(const VariantResult& first) {
  ModeReferences refs;
  for (double f : first.tracked_hz) refs.hz.push_back(std::isnan(f) ? std::nullopt : std::optional<double>(f));
  return refs;
}

VariantResult solve_variant(const bulk::Deck& deck, const std::vector<Response>& responses, const Sol103Options& options,
                            const ModeReferences& refs) {
  VariantResult out;
  out.responses.assign(responses.size(), kNaN);
  out.tracked_hz.assign(responses.size(), kNaN);
  std::vector<std::string> problems;
  try {
    const int sol = deck.executive.sol.value_or(0);
    StageTimes times;
    if (sol == 108 || sol == 111) {
      const bool random = std::any_of(responses.begin(), responses.end(), is_road);
      // A ROAD deck solves its expanded form (one unit-input subcase per wheel).
      std::optional<RandomPlan> plan;
      if (random) {
        plan = plan_random_response(deck);
        if (!plan->errors.empty()) throw std::runtime_error(joined(plan->errors));
      }
      const bulk::Deck& solved = plan && plan->expanded ? plan->deck : deck;
      FrequencyResponseOutcome frf;
      if (sol == 111) frf = solve_modal_frequency_response(solved, options).frf;
      else frf = solve_direct_frequency_response(solved, options);
      if (!frf.ok()) throw std::runtime_error(joined(frf.errors));
      std::vector<RandomCurve> curves;
      if (plan) curves = random_response_curves(solved, *plan, frf);
      for (std::size_t i = 0; i < responses.size(); ++i) {
        const std::string e = is_road(responses[i]) ? road_value(curves, responses[i], out.responses[i])
                                                    : frf_value(frf, responses[i], out.responses[i]);
        if (!e.empty()) problems.push_back(e);
      }
    } else if ((sol == 107 || sol == 110) && (has_rotor_sweep(deck) || has_tyre_sweep(deck))) {
      std::vector<std::string> errors;
      const std::optional<SpeedSweepSpec> spec = has_rotor_sweep(deck) ? rotor_sweep(deck, errors) : tyre_sweep(deck, errors);
      if (!spec) throw std::runtime_error(joined(errors));
      const SweepOutcome o = run_speed_sweep(deck, sol, *spec, times, options);
      if (!o.ok()) throw std::runtime_error(joined(o.errors));
      for (std::size_t i = 0; i < responses.size(); ++i) {
        const Response& r = responses[i];
        if (r.kind != ResponseKind::MinDamping) continue;
        // The least damping coefficient g of any oscillating root at any speed of the list
        // (inside [f1, f2] when the response gives a band).
        double g = std::numeric_limits<double>::infinity();
        for (const SubcaseSweep& s : o.subcases)
          for (const SweepPoint& p : s.points)
            for (const postproc::ComplexRoot& root : p.table.roots)
              if (root.imag > 0 && (r.f2 <= 0 || (root.frequency >= r.f1 && root.frequency <= r.f2)))
                g = std::min(g, root.damping);
        if (std::isinf(g)) problems.push_back(fmt::format("response {}: no oscillating root", r.name));
        else out.responses[i] = g;
      }
    } else if (sol == 107 || sol == 110) {
      const ComplexOutcome o = sol == 107 ? run_sol107(deck, times, options) : run_sol110(deck, times, options);
      if (!o.ok()) throw std::runtime_error(joined(o.errors));
      for (std::size_t i = 0; i < responses.size(); ++i) {
        const Response& r = responses[i];
        if (r.kind != ResponseKind::ModeFrequency && r.kind != ResponseKind::ModeDamping) continue;
        const double target = i < refs.hz.size() && refs.hz[i] ? *refs.hz[i] : r.near_hz;
        const postproc::ComplexRoot* root = o.subcases.empty() ? nullptr : nearest_root(o.subcases.front().table, target);
        if (!root) {
          problems.push_back(fmt::format("response {}: no oscillating root", r.name));
          continue;
        }
        out.tracked_hz[i] = root->frequency;
        out.responses[i] = r.kind == ResponseKind::ModeFrequency ? root->frequency : root->damping;
      }
    } else if (sol == 101) {
      const Sol101Outcome o = run_sol101(deck, times, options);
      if (!o.ok()) throw std::runtime_error(joined(o.errors));
      for (std::size_t i = 0; i < responses.size(); ++i)
        if (std::string e = static_value(o, responses[i], out.responses[i]); !e.empty()) problems.push_back(e);
    } else {
      throw std::runtime_error(fmt::format("SOL {} cannot be studied (cvm studies SOL 101, 107, 108, 110, 111)", sol));
    }
  } catch (const std::exception& e) {
    out.error = e.what();
    return out;
  }
  out.ok = problems.empty();
  out.error = joined(problems);
  return out;
}

}  // namespace cvm::app
