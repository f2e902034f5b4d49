// The speed-consistent SOL 111 response: see speed_response.hpp.
#include "speed_response.hpp"

#include "residual_assembly.hpp"
#include "sol108_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "cvm/tyre_boundary/speeds.hpp"
#include "deck_lookup.hpp"
#include "sol111_setup.hpp"
#include "speed_matrix.hpp"
#include "tyre_sweep.hpp"

namespace cvm::app {
namespace {

std::string where_of(const bulk::SourceLocation& l) {
  if (l.file.empty()) return "";
  return l.line > 0 ? fmt::format("{}:{}: ", l.file, l.line) : l.file + ": ";
}

/// The RUNOUT/UNBAL card names of the load sets DLOAD = `dload` selects ("RUNOUT 10").
std::vector<std::string> wheel_cards(const bulk::BulkData& bulk, int dload) {
  std::vector<int> sids{dload};
  for (const bulk::Dload& d : bulk.dloads)
    if (d.sid == dload)
      for (const bulk::ScaledSet& t : d.terms) sids.push_back(t.id);
  std::vector<std::string> out;
  for (int sid : sids) {
    for (const bulk::Runout& c : bulk.runouts)
      if (c.sid == sid) out.push_back(fmt::format("RUNOUT {}", sid));
    for (const bulk::Unbal& c : bulk.unbals)
      if (c.sid == sid) out.push_back(fmt::format("UNBAL {}", sid));
  }
  return out;
}

/// The one excitation (ORDER, RE) of the load's terms, or the error: every term must be a wheel
/// excitation and all must give the same f = n V / (2 pi RE) at a speed.
std::string common_excitation(const FrequencyLoad& load, const std::string& where, int dload, int& order,
                              double& re) {
  const WheelExcitation* first = nullptr;
  for (const FrequencyLoadTerm& t : load.terms) {
    if (!t.wheel)
      return fmt::format("error: {}: DLOAD = {} holds an RLOAD1/RLOAD2 term; a speed-consistent response "
                         "(SPEED(LIST)) excites at f = n V / (2 pi RE) and takes RUNOUT and UNBAL sets only",
                         where, dload);
    const WheelExcitation& w = *t.wheel;
    if (!(w.re > 0.0))
      return fmt::format("error: {}: {} has a blank RE and its TYRE a blank loaded radius R: give RE, the "
                         "effective rolling radius of f = n V / (2 pi RE)",
                         where, w.source);
    if (!first) {
      first = &w;
      continue;
    }
    if (std::abs(w.order * first->re - first->order * w.re) > 1e-12 * first->order * w.re)  // n / RE must agree
      return fmt::format("error: {}: DLOAD = {} mixes excitation frequencies: {} has ORDER {} and RE {}, {} has "
                         "ORDER {} and RE {}; a speed-consistent response solves one f = n V / (2 pi RE) per "
                         "speed: put each order in its own subcase",
                         where, dload, first->source, first->order, first->re, w.source, w.order, w.re);
  }
  if (!first) return fmt::format("error: {}: DLOAD = {} holds no load term", where, dload);
  order = first->order;
  re = first->re;
  return {};
}

}  // namespace

bool is_speed_response(const bulk::Deck& deck, const bulk::Subcase& sub) {
  const bulk::CaseCommand* c = deck.case_control.lookup(sub, "SPEED");
  return c && c->options == "LIST";
}

std::string wheel_excitation_speed_error(const bulk::Deck& deck, const bulk::Subcase& sub, int dload) {
  if (deck.case_control.lookup(sub, "SPEED")) return {};
  const std::vector<std::string> cards = wheel_cards(deck.bulk, dload);
  if (cards.empty()) return {};
  return fmt::format("{}error: SUBCASE {}: DLOAD = {} selects {}, a rolling-wheel excitation, and the subcase has "
                     "no forward speed: give SPEED = v (the response over FREQUENCY at that speed) or "
                     "SPEED(LIST) = n (the speed-consistent response at f = n V / (2 pi RE))",
                     where_of(sub.where), sub.id == 0 ? 1 : sub.id, dload, cards.front());
}

void solve_speed_response(const bulk::Deck& deck, const bulk::Subcase& sub, FrequencyResponseSubcase& out,
                          ModalResponseBasis& basis, std::vector<std::string>& errors,
                          std::vector<std::string>& warnings, bool first, const std::vector<PartSuperelement>* parts_in) {
  const bulk::CaseControl& cc = deck.case_control;
  const std::size_t first_error = errors.size();
  out.subcase = sub.id == 0 ? 1 : sub.id;
  const std::string where = fmt::format("SUBCASE {}", out.subcase);
  const std::optional<int> dload = integer_value(cc.lookup(sub, "DLOAD"));
  if (!dload) {
    errors.push_back(fmt::format("{}error: {}: SOL 111 needs DLOAD = n (a RUNOUT/UNBAL set with SPEED(LIST))",
                                 where_of(sub.where), where));
    return;
  }
  out.dload = *dload;
  if (const bulk::CaseCommand* freq = cc.lookup(sub, "FREQUENCY"))
    basis.notes.push_back(fmt::format("{}: FREQUENCY = {} is not used: SPEED(LIST) solves each speed V at the "
                                      "excitation frequency f = n V / (2 pi RE)",
                                      where, freq->value));
  ModalResponseSetup setup;
  setup.s.parts = parts_in;
  if (!prepare_modal_response(deck, sub, out.subcase, out.dload, true, basis, setup, errors, warnings, first)) return;
  int order = 1;
  double re = 0.0;
  if (const std::string e = common_excitation(setup.load, where, out.dload, order, re); !e.empty()) {
    errors.push_back(e);
    return;
  }

  // With several speeds only the constant part of the tyre terms is in the structure; the V and
  // 1/V parts join the h-set matrices per speed. A one-speed list already holds them all.
  const DynamicSubcase& s = setup.s;
  if (s.speeds.empty()) {
    errors.push_back(fmt::format("error: {}: SPEED(LIST) selects no speed", where));
    return;
  }
  const se::SpeedTerms parts = s.speeds.size() > 1 ? tyre_speed_parts(s) : se::SpeedTerms{};
  const auto on_h = [&](const se::ComplexSparse& a) -> Eigen::MatrixXcd {
    return setup.phi_h.transpose() * (a * setup.phi_h);  // transpose, as project_on_h_set
  };
  SpeedMatrix<Eigen::MatrixXcd> hk, hb, hm;
  try {
    hk = speed_matrix<Eigen::MatrixXcd>(setup.h.k, parts.K, s, on_h);
    hb = speed_matrix<Eigen::MatrixXcd>(setup.h.b, parts.B, s, on_h);
    hm = speed_matrix<Eigen::MatrixXcd>(setup.h.m, parts.M, s, on_h);
  } catch (const std::exception& e) {
    errors.push_back(fmt::format("error: {}: {}", where, e.what()));
    return;
  }
  const bool speed_dependent = hk.has_linear || hk.has_inverse || hb.has_linear || hb.has_inverse ||
                               hm.has_linear || hm.has_inverse;
  if (basis.mode_acceleration && speed_dependent) {
    // Mode acceleration would need K(V), B(V), M(V) on the d-set at every speed.
    errors.push_back(fmt::format("error: {}: PARAM,MODACC (mode acceleration) is not supported with SPEED(LIST); "
                                 "remove MODACC",
                                 where));
    return;
  }

  out.dofs = s.p.dofs;
  out.d_size = static_cast<int>(s.d.d_dofs.size());
  bool all_uncoupled = true;
  for (double v : s.speeds) {
    // PHYSICS.md (14): order n run-out or unbalance excites at f = n V / (2 pi R_e).
    const double f = order * v / (2.0 * std::numbers::pi * re);
    const HSetMatrices h{hk.at(v), hb.at(v), hm.at(v)};
    const bool diagonal = uncoupled(h);
    all_uncoupled = all_uncoupled && diagonal;
    Eigen::VectorXcd u_p;
    const std::string at = fmt::format("{}, SPEED = {}", where, v);
    if (const std::string e = modal_response_at(setup, basis, h, diagonal, f, at, u_p); !e.empty()) {
      errors.push_back(e);
      out.u.clear();
      return;
    }
    out.speeds.push_back(v);
    out.frequencies.push_back(f);
    out.u.push_back(std::move(u_p));
  }
  basis.uncoupled = all_uncoupled;
  basis.notes.push_back(fmt::format("{}: speed-consistent response, {} speed(s) {} .. {} (length unit/s), "
                                    "ORDER {}, RE {}: f = {:.6g} .. {:.6g} Hz",
                                    where, s.speeds.size(), s.speeds.front(), s.speeds.back(), order, re,
                                    out.frequencies.front(), out.frequencies.back()));
  if (errors.size() > first_error) {
    out.u.clear();
    return;
  }
  if (parts_in)
    for (const PartSuperelement& part : *parts_in)
      if (!part.component.recovery_dofs.empty())
        out.parts.push_back(part_frequency_response(part, setup.s.model, out.u,
                                                    [&](int point) { return response_point_requested(cc, sub, point); }));
}

}  // namespace cvm::app
