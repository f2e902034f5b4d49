// The spectral matrices of random groups and the response PSD curves: see random_response.hpp.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "cvm/studies/road_psd.hpp"
#include "random_response.hpp"
#include "sol108_output.hpp"

namespace cvm::app {

using C = std::complex<double>;

double RandomGroup::road_psd(double f) const {
  if (!(f > 0.0) || !(speed > 0.0))
    throw std::runtime_error(fmt::format("ROAD {}: the road PSD needs f > 0 and a speed > 0 (f = {} Hz)", random_sid, f));
  // G_z(f) = G_d(f/V)/V (PHYSICS.md (16)); a class is evaluated in SI by studies/road_psd.hpp and
  // converted to the deck's length^2/Hz, a measured TABLED1 is already in deck units.
  if (profile) return (*profile)(f / speed) / speed;
  return studies::road_temporal_psd(gd_n0, speed * metres, f) / (metres * metres);
}

Eigen::MatrixXcd RandomGroup::matrix(double f) const {
  const auto n = static_cast<Eigen::Index>(inputs.size());
  Eigen::MatrixXcd s = Eigen::MatrixXcd::Zero(n, n);
  if (!road) {
    for (const Term& t : terms) {
      const C v = t.xy * (t.g ? (*t.g)(f) : 1.0);
      const auto j = static_cast<Eigen::Index>(t.j), k = static_cast<Eigen::Index>(t.k);
      s(j, k) += v;
      if (j != k) s(k, j) += std::conj(v);  // S is Hermitian: RANDPS gives K >= J only
    }
    return s;
  }
  const double g = road_psd(f), w = 2.0 * std::numbers::pi * f;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto uj = static_cast<std::size_t>(j), uk = static_cast<std::size_t>(k);
      double c = 1.0;  // same track: the same profile, delayed
      if (track[uj] != track[uk]) c = lr == "SAME" ? 1.0 : lr == "INDEP" ? 0.0 : (*coherence)(f / speed);
      s(j, k) = g * c * std::exp(C(0.0, -w * (tau[uj] - tau[uk])));
    }
  return s;
}

namespace {

const FrequencyResponseSubcase& input_subcase(const FrequencyResponseOutcome& outcome, int id) {
  for (const FrequencyResponseSubcase& s : outcome.subcases)
    if (s.subcase == id) return s;
  throw std::runtime_error(fmt::format("random response: subcase {} has no frequency response", id));
}

/// The subcase whose output requests a group follows: its label subcase, else its first input.
const bulk::Subcase* request_subcase(const bulk::CaseControl& cc, const RandomGroup& g) {
  for (const bulk::Subcase& s : cc.subcases)
    if (s.id == g.subcase) return &s;
  for (const bulk::Subcase& s : cc.subcases)
    if (!g.inputs.empty() && s.id == g.inputs.front()) return &s;
  return &cc.global;
}

/// Trapezoid integral of y over x.
double trapezoid(const std::vector<double>& x, const std::vector<double>& y) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += 0.5 * (y[i] + y[i - 1]) * (x[i] - x[i - 1]);
  return sum;
}

}  // namespace

std::vector<RandomCurve> random_response_curves(const bulk::Deck& deck, const RandomPlan& plan,
                                                const FrequencyResponseOutcome& outcome) {
  const bulk::CaseControl& cc = deck.case_control;
  std::vector<RandomCurve> curves;
  for (const RandomGroup& g : plan.groups) {
    std::vector<const FrequencyResponseSubcase*> in;
    for (int id : g.inputs) in.push_back(&input_subcase(outcome, id));
    if (in.empty()) continue;
    const FrequencyResponseSubcase& first = *in.front();
    for (const FrequencyResponseSubcase* s : in)
      if (s->frequencies != first.frequencies || s->dofs.size() != first.dofs.size())
        throw std::runtime_error(fmt::format("random response RANDOM = {}: subcases {} and {} have different "
                                             "frequencies or models (give them the same FREQUENCY)",
                                             g.random_sid, first.subcase, s->subcase));
    const std::vector<double>& f = first.frequencies;
    std::vector<Eigen::MatrixXcd> spectra;
    for (double fi : f) spectra.push_back(g.matrix(fi));
    const bulk::Subcase& sub = *request_subcase(cc, g);
    // The curves of the points of one set (the residual's p-set, or a part's recovered points),
    // H_j of input j at frequency i being response(j, i)(row).
    const auto add_curves = [&](const se::DofMap& dofs, const auto& response) {
      for (const char* quantity : {"DISPLACEMENT", "VELOCITY", "ACCELERATION"}) {
        const bulk::CaseCommand* c = cc.lookup(sub, quantity);
        if (!c || c->value == "NONE") continue;
        const int power = quantity[0] == 'D' ? 0 : quantity[0] == 'V' ? 1 : 2;
        for (const se::PointDofs& p : dofs.points()) {
          if (!request_selects(cc, *c, p.id)) continue;
          const int n_comp = p.kind == se::PointKind::Grid ? std::min(p.count, 6) : 1;
          for (int k = 0; k < n_comp; ++k) {
            RandomCurve r{g.subcase, p.id, p.kind == se::PointKind::Grid ? k + 1 : 0, quantity, f, {}, 0.0, 0.0};
            const Eigen::Index row = p.first + k;
            for (std::size_t i = 0; i < f.size(); ++i) {
              // H_j: the response of unit input j; velocity i w u, acceleration -w^2 u.
              const C factor = std::pow(C(0.0, 2.0 * std::numbers::pi * f[i]), power);
              Eigen::VectorXcd h(static_cast<Eigen::Index>(in.size()));
              for (std::size_t j = 0; j < in.size(); ++j) h(static_cast<Eigen::Index>(j)) = factor * response(j, i)(row);
              // S_out = sum_jk H_j S_jk conj(H_k) (PHYSICS.md (16) with cross-spectra).
              r.psd.push_back((h.transpose() * spectra[i] * h.conjugate()).value().real());
            }
            // A component no input reaches (held DOFs, other directions) is left out.
            if (std::all_of(r.psd.begin(), r.psd.end(), [](double v) { return v == 0.0; })) continue;
            const double m0 = trapezoid(f, r.psd);
            std::vector<double> f2s(f.size());
            for (std::size_t i = 0; i < f.size(); ++i) f2s[i] = f[i] * f[i] * r.psd[i];
            r.rms = std::sqrt(std::max(m0, 0.0));
            r.n0 = m0 > 0.0 ? std::sqrt(trapezoid(f, f2s) / m0) : 0.0;
            curves.push_back(std::move(r));
          }
        }
      }
    };
    add_curves(first.dofs, [&](std::size_t j, std::size_t i) -> const Eigen::VectorXcd& { return in[j]->u[i]; });
    // Points recovered inside part superelements (the seat inside the cab): the same part of
    // every input subcase.
    for (const PartFrequencyResponse& part : first.parts) {
      std::vector<const PartFrequencyResponse*> parts_in;
      for (const FrequencyResponseSubcase* s : in)
        for (const PartFrequencyResponse& q : s->parts)
          if (q.seid == part.seid && q.dofs.size() == part.dofs.size() && q.u.size() == f.size()) parts_in.push_back(&q);
      if (parts_in.size() != in.size()) continue;  // not recovered alike in every input
      add_curves(part.dofs, [&](std::size_t j, std::size_t i) -> const Eigen::VectorXcd& { return parts_in[j]->u[i]; });
    }
  }
  return curves;
}

}  // namespace cvm::app
