#include "study_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "frequency_loads.hpp"

namespace cvm::app {

namespace {

bool is_frf(const studies::Response& r) {
  return r.kind == studies::ResponseKind::FrfPeak || r.kind == studies::ResponseKind::FrfRms;
}

template <class Card>
void erase_sid(std::vector<Card>& cards, int sid) {
  std::erase_if(cards, [sid](const Card& c) { return c.sid == sid; });
}

template <class Card>
bool has_sid(const std::vector<Card>& cards, int sid) {
  return std::any_of(cards.begin(), cards.end(), [sid](const Card& c) { return c.sid == sid; });
}

}  // namespace

std::vector<std::string> restrict_frequencies(bulk::Deck& deck, const std::vector<studies::Response>& responses) {
  std::vector<std::string> notes;
  if (responses.empty() || !std::all_of(responses.begin(), responses.end(), is_frf)) return notes;
  // The speed-consistent response (SOL 111 SPEED(LIST)) ties frequency to speed: leave it.
  auto speed_list = [&](const bulk::Subcase& s) {
    for (const bulk::CaseCommand& c : s.commands)
      if (c.name == "SPEED" && !c.options.empty()) return true;
    return false;
  };
  if (speed_list(deck.case_control.global) ||
      std::any_of(deck.case_control.subcases.begin(), deck.case_control.subcases.end(), speed_list))
    return {"frequencies: a SPEED(LIST) response solves every frequency of its list"};
  std::set<int> sids;
  auto collect = [&](const bulk::Subcase& s) {
    if (const bulk::CaseCommand* c = s.find("FREQUENCY")) {
      try {
        sids.insert(std::stoi(c->value));
      } catch (const std::exception&) {
      }
    }
  };
  collect(deck.case_control.global);
  for (const bulk::Subcase& s : deck.case_control.subcases) collect(s);
  for (int sid : sids) {
    const bulk::BulkData& b = deck.bulk;
    if (has_sid(b.freq3s, sid) || has_sid(b.freq4s, sid) || has_sid(b.freq5s, sid)) {
      notes.push_back(fmt::format("frequencies: FREQUENCY = {} has FREQ3-5 cards (they follow the modes): every "
                                  "frequency is solved", sid));
      continue;
    }
    const FrequencyList list = frequency_list(deck, b, sid);
    if (!list.errors.empty() || list.f.empty()) continue;  // the solution reports it
    std::vector<double> kept;
    for (double f : list.f)
      for (const studies::Response& r : responses)
        if (f >= r.f1 - 1e-9 && f <= r.f2 + 1e-9) {
          kept.push_back(f);
          break;
        }
    if (kept.empty() || kept.size() == list.f.size()) continue;
    erase_sid(deck.bulk.freqs, sid);
    erase_sid(deck.bulk.freq1s, sid);
    erase_sid(deck.bulk.freq2s, sid);
    bulk::Freq freq;
    freq.sid = sid;
    freq.f = kept;
    deck.bulk.freqs.push_back(freq);
    notes.push_back(fmt::format("frequencies: FREQUENCY = {}: {} of its {} frequencies are inside the response bands "
                                "and solved", sid, kept.size(), list.f.size()));
  }
  return notes;
}

std::vector<int> response_points(const std::vector<studies::Response>& responses) {
  std::vector<int> out;
  for (const studies::Response& r : responses)
    if (r.grid > 0 && std::find(out.begin(), out.end(), r.grid) == out.end()) out.push_back(r.grid);
  return out;
}

}  // namespace cvm::app
