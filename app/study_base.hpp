#pragma once
// Changes made once to a study's base deck before its variants are copied from it, to solve
// only what the responses read (docs/studies.md "Speed"):
//  - with FRF responses only, every FREQUENCY = n list becomes a FREQ holding its frequencies
//    inside the union of the response bands (peak and RMS use those alone, so the values do
//    not change; the speed-consistent SOL 111 response is left alone, as its frequencies follow
//    the speeds);
//  - the part superelements' interior recovery is cut to the response points
//    (ComponentMemory::keep_recovery_points).
#include <string>
#include <vector>

#include "component_memory.hpp"
#include "cvm/bulk_parser/deck.hpp"
#include "cvm/studies/study_spec.hpp"

namespace cvm::app {

/// Restricts the frequency lists of `deck`; one note per list changed (or why not).
std::vector<std::string> restrict_frequencies(bulk::Deck& deck, const std::vector<studies::Response>& responses);

/// The response points to keep in the parts' recovery (FRF and static responses).
std::vector<int> response_points(const std::vector<studies::Response>& responses);

}  // namespace cvm::app
