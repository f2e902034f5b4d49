#pragma once
// Field overrides of a study variant (docs/studies.md "Parameters"): a card field addressed by
// card name, id and field (a Nastran field name for the common vehicle-tuning cards, or a field
// number for any card), a PARAM value, or the case-control SPEED.
#include <string>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/studies/study_spec.hpp"

namespace cvm::app {

/// Sets the field `p` addresses in `deck` (the main bulk data and every part's) to `value`. The
/// empty string on success, else the reason naming the card, id and field.
std::string apply_override(bulk::Deck& deck, const studies::Parameter& p, double value);

}  // namespace cvm::app
