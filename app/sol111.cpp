// solve_modal_frequency_response: see sol111.hpp (steps 1-5 and the per-frequency solve in
// sol111_setup.cpp; the speed-consistent response of SPEED(LIST) decks in speed_response.cpp).
#include "sol111.hpp"

#include <fmt/format.h>

#include "deck_lookup.hpp"
#include "residual_assembly.hpp"
#include "sol108_output.hpp"
#include "sol111_setup.hpp"
#include "speed_response.hpp"

namespace cvm::app {
namespace {

std::string where_of(const bulk::SourceLocation& l) {
  if (l.file.empty()) return "";
  return l.line > 0 ? fmt::format("{}:{}: ", l.file, l.line) : l.file + ": ";
}

/// One subcase; errors go to `errors` and nothing is solved then.
void solve_subcase(const bulk::Deck& deck, const bulk::Subcase& sub, FrequencyResponseSubcase& out,
                   ModalResponseBasis& basis, std::vector<std::string>& errors, std::vector<std::string>& warnings,
                   bool first, const std::vector<PartSuperelement>* parts) {
  const bulk::CaseControl& cc = deck.case_control;
  const std::size_t first_error = errors.size();
  out.subcase = sub.id == 0 ? 1 : sub.id;
  const std::string where = fmt::format("SUBCASE {}", out.subcase);
  const bulk::CaseCommand* dload = cc.lookup(sub, "DLOAD");
  const bulk::CaseCommand* freq = cc.lookup(sub, "FREQUENCY");
  if (!freq) freq = cc.lookup(sub, "FREQ");
  if (!integer_value(dload))
    errors.push_back(fmt::format("{}error: {}: SOL 111 needs DLOAD = n", where_of(sub.where), where));
  if (!integer_value(freq))
    errors.push_back(fmt::format("{}error: {}: SOL 111 needs FREQUENCY = n", where_of(sub.where), where));
  if (!integer_value(cc.lookup(sub, "METHOD")))
    errors.push_back(fmt::format("{}error: {}: SOL 111 needs METHOD = n (the EIGRL or EIGR of the modal basis)",
                                 where_of(sub.where), where));
  if (errors.size() > first_error) return;
  out.dload = *integer_value(dload);
  out.frequency_set = *integer_value(freq);
  if (const std::string e = wheel_excitation_speed_error(deck, sub, out.dload); !e.empty()) {
    errors.push_back(e);
    return;
  }
  ModalResponseSetup setup;
  setup.s.parts = parts;
  if (!prepare_modal_response(deck, sub, out.subcase, out.dload, false, basis, setup, errors, warnings, first)) return;

  // Frequencies (FREQ3-5 from the natural frequencies of the kept modes).
  const FrequencyList list = frequency_list(deck, deck.bulk, out.frequency_set, &setup.natural_hz);
  errors.insert(errors.end(), list.errors.begin(), list.errors.end());
  if (errors.size() > first_error) return;

  out.dofs = setup.s.p.dofs;
  out.frequencies = list.f;
  out.d_size = static_cast<int>(setup.s.d.d_dofs.size());
  basis.uncoupled = uncoupled(setup.h);
  for (double f : list.f) {
    Eigen::VectorXcd u_p;
    if (const std::string e = modal_response_at(setup, basis, setup.h, basis.uncoupled, f, where, u_p); !e.empty()) {
      errors.push_back(e);
      out.u.clear();
      return;
    }
    out.u.push_back(std::move(u_p));
  }
  if (parts)
    for (const PartSuperelement& part : *parts)
      if (!part.component.recovery_dofs.empty())
        out.parts.push_back(part_frequency_response(part, setup.s.model, out.u,
                                                    [&](int point) { return response_point_requested(cc, sub, point); }));
}

}  // namespace

ModalFrequencyResponseOutcome solve_modal_frequency_response(const bulk::Deck& deck, const Sol103Options& options) {
  ModalFrequencyResponseOutcome outcome;
  StageTimes times;
  const DynamicParts parts = reduce_dynamic_parts(deck, times, options, outcome.frf.errors, outcome.warnings);
  if (!outcome.ok()) return outcome;
  outcome.frf.components = parts.reports;
  for (const bulk::Subcase* sub : residual_subcases(deck.case_control)) {
    FrequencyResponseSubcase s;
    ModalResponseBasis b;
    if (is_speed_response(deck, *sub))
      solve_speed_response(deck, *sub, s, b, outcome.frf.errors, outcome.warnings, outcome.frf.subcases.empty(),
                           parts.parts());
    else
      solve_subcase(deck, *sub, s, b, outcome.frf.errors, outcome.warnings, outcome.frf.subcases.empty(),
                    parts.parts());
    if (!outcome.frf.ok()) break;
    outcome.frf.subcases.push_back(std::move(s));
    outcome.bases.push_back(std::move(b));
  }
  if (!outcome.ok()) {
    outcome.frf.subcases.clear();
    outcome.bases.clear();
  }
  return outcome;
}

}  // namespace cvm::app
