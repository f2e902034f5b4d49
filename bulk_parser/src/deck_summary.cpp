#include "cvm/bulk_parser/deck_summary.hpp"

#include <fmt/format.h>

#include <map>

#include "cvm/bulk_parser/card_registry.hpp"

namespace cvm::bulk {

bool is_element_card(std::string_view name) {
  if (name.size() < 2) return false;
  if (name[0] == 'C' && name.rfind("CORD", 0) != 0 && name != "CSET" && name != "CSET1")
    return true;  // CQUAD4, CBAR, CELAS1, CONM2, CRIGD1, ...
  return name.rfind("RBE", 0) == 0 || name == "RBAR" || name == "PLOTEL" || name == "GENEL";
}

DeckSummary summarize(const Deck& deck, const DiagnosticSink& diagnostics) {
  DeckSummary s;
  std::map<std::string, std::size_t> cards;
  auto add = [&](const BulkData& b) {
    for (const auto& [name, n] : count_cards(b)) cards[name] += n;
    s.grids += b.grids.size();
    for (const auto& sp : b.spoints) s.scalar_points += sp.ids.size();
    for (const auto& ep : b.epoints) s.scalar_points += ep.ids.size();
    // The random-response cards are read and checked but kept in `unsupported` (cards/random.hpp).
    for (const UnsupportedCard& u : b.unsupported)
      if (!CardRegistry::standard().find(u.name)) ++s.unsupported;
  };
  add(deck.bulk);
  for (const auto& [id, part] : deck.parts) {
    add(part);
    s.part_superelements.push_back(id);
  }
  std::map<std::string, std::size_t> elements;
  for (const auto& [name, n] : cards) {
    s.total_cards += n;
    if (is_element_card(name)) {
      elements[name] += n;
      s.elements += n;
    }
  }
  s.cards.assign(cards.begin(), cards.end());
  s.elements_by_type.assign(elements.begin(), elements.end());
  s.sol = deck.executive.sol ? fmt::format("{}", *deck.executive.sol) : "";
  if (!deck.executive.sol_name.empty() && s.sol != deck.executive.sol_name)
    s.sol += fmt::format(" ({})", deck.executive.sol_name);
  s.subcases = deck.case_control.subcases.size();
  s.errors = diagnostics.error_count();
  s.warnings = diagnostics.warning_count();
  s.bulk_only = deck.bulk_only;
  return s;
}

std::string format_summary(const DeckSummary& s, const std::string& deck_name) {
  std::string out = fmt::format("deck {}\n", deck_name);
  if (s.bulk_only) out += "  bulk data only (no executive or case control)\n";
  else out += fmt::format("  SOL {}   subcases {}\n", s.sol.empty() ? "-" : s.sol, s.subcases);
  out += fmt::format("  cards {}   grids {}   scalar/extra points {}   elements {}\n",
                     s.total_cards, s.grids, s.scalar_points, s.elements);
  if (!s.part_superelements.empty()) {
    out += "  part superelements:";
    for (int id : s.part_superelements) out += fmt::format(" {}", id);
    out += "\n";
  }
  if (!s.elements_by_type.empty()) {
    out += "  elements:";
    for (const auto& [name, n] : s.elements_by_type) out += fmt::format(" {} {}", name, n);
    out += "\n";
  }
  out += "  cards:";
  int col = 0;
  for (const auto& [name, n] : s.cards) {
    if (col++ % 8 == 0) out += "\n   ";
    out += fmt::format(" {:<8} {:>6}", name, n);
  }
  out += "\n";
  out += fmt::format("  {} errors, {} warnings ({} unsupported cards kept)\n", s.errors, s.warnings,
                     s.unsupported);
  return out;
}

}  // namespace cvm::bulk
