#include "cvm/bulk_parser/cross_reference.hpp"
#include "cards/random_parts.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace cvm::bulk {

const IdDefinition* IdIndex::define(IdSpace space, int id, std::string card, CardOrigin origin) {
  auto [it, inserted] = maps_[static_cast<int>(space)].try_emplace(id, IdDefinition{std::move(card), origin});
  return inserted ? nullptr : &it->second;
}

const IdDefinition* IdIndex::find(IdSpace space, int id) const {
  const auto& m = maps_[static_cast<int>(space)];
  const auto it = m.find(id);
  return it == m.end() ? nullptr : &it->second;
}

namespace {
std::string location_text(const SourceLocation& l) {
  return l.line > 0 ? fmt::format("{}:{}", l.file, l.line) : l.file;
}
}  // namespace

bool XrefContext::require(IdSpace space, int id, std::string_view kind, std::string_view card,
                          int card_id, const CardOrigin& origin,
                          std::initializer_list<std::string_view> allowed) {
  if (space == IdSpace::Coord && id == 0) return true;  // the basic system
  const IdDefinition* def = index_.find(space, id);
  const SourceLocation at = where(origin);
  if (!def) {
    sink_.add(Diagnostic{Severity::Error, at, {}, {}, -1, {},
                         fmt::format("{} {} not defined; required by {} {} ({})", kind, id, card,
                                     card_id, location_text(at))});
    return false;
  }
  if (allowed.size() > 0 &&
      std::find(allowed.begin(), allowed.end(), std::string_view(def->card)) == allowed.end()) {
    std::string names;
    for (auto a : allowed) names += (names.empty() ? "" : ", ") + std::string(a);
    sink_.add(Diagnostic{Severity::Error, at, {}, {}, -1, {},
                         fmt::format("{} {} {} ({}) is not a {} ({}); required by {} {}", kind,
                                     def->card, id, location_text(where(def->origin)), kind, names,
                                     card, card_id)});
    return false;
  }
  return true;
}

void XrefContext::error(const CardOrigin& origin, std::string_view card, int card_id,
                        std::string message) {
  sink_.add(Diagnostic{Severity::Error, where(origin), std::string(card),
                       card.empty() ? std::string() : std::to_string(card_id), -1, {},
                       std::move(message)});
}

void XrefContext::field_error(const CardOrigin& origin, std::string_view card, int card_id,
                              int field, std::string_view field_name, std::string message) {
  sink_.add(Diagnostic{Severity::Error, where(origin), std::string(card), std::to_string(card_id),
                       field, std::string(field_name), std::move(message)});
}

void XrefContext::duplicate(IdSpace, int id, const std::string& card, const CardOrigin& origin,
                            const IdDefinition& earlier) {
  const std::string what = card == earlier.card ? fmt::format("{} {} defined twice", card, id)
                                                : fmt::format("{} {} reuses the id of {} {}", card,
                                                              id, earlier.card, id);
  sink_.add(Diagnostic{Severity::Error, where(origin), {}, {}, -1, {},
                       fmt::format("{} (first at {})", what, location_text(where(earlier.origin)))});
}

void cross_reference_section(const Deck& deck, const BulkData& bulk, DiagnosticSink& sink) {
  IdIndex index;
  XrefContext ctx(deck, index, sink);
  index_geometry_cards(bulk, index, ctx);
  index_element_cards(bulk, index, ctx);
  index_property_cards(bulk, index, ctx);
  index_material_cards(bulk, index, ctx);
  index_constraint_cards(bulk, index, ctx);
  index_superelement_cards(bulk, index, ctx);
  // Part superelements (BEGIN SUPER=n) are superelement ids in every section (SEBULK may also
  // define them; the earlier definition is kept).
  for (const auto& part : deck.parts)
    index.define(IdSpace::Superelement, part.first, "BEGIN SUPER", {});
  index_dynamics_cards(bulk, index, ctx);
  index_load_cards(bulk, index, ctx);
  index_vehicle_cards(bulk, index, ctx);
  index_random_cards(bulk, index, ctx);
  check_geometry_cards(bulk, ctx);
  check_element_cards(bulk, ctx);
  check_property_cards(bulk, ctx);
  check_material_cards(bulk, ctx);
  check_constraint_cards(bulk, ctx);
  check_superelement_cards(bulk, ctx);
  check_dynamics_cards(bulk, ctx);
  check_load_cards(bulk, ctx);
  check_vehicle_cards(bulk, ctx);
  check_random_cards(bulk, ctx);
  // The PARAMs cvm reads as YES/NO switches: any other value would silently mean the default.
  for (const Param& p : bulk.params)
    if ((p.name == "AUTOSPC" || p.name == "CVMROTI") && p.value1 != "YES" && p.value1 != "NO")
      ctx.error(p.origin, {}, 0,
                fmt::format("PARAM {} field 2 (V1): {} is not YES or NO", p.name,
                            p.value1.empty() ? std::string("blank") : fmt::format("'{}'", p.value1)));
}

void cross_reference_deck(const Deck& deck, DiagnosticSink& sink) {
  cross_reference_section(deck, deck.bulk, sink);
  for (const auto& [id, part] : deck.parts) cross_reference_section(deck, part, sink);
}

}  // namespace cvm::bulk
