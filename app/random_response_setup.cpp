// plan_random_response and run_frequency_response_command: see random_response.hpp. The ROAD
// expansion builds, per wheel, a unit road displacement input as ordinary bulk cards (SPCD +
// RLOAD1 TYPE DISP on the road grid's T3, or RUNOUT E = 1 on a TYRE whose road end is ground: the
// same force (KZ + i w CZ) Z_r, docs/tyre_boundary.md "Run-out and unbalance"), so the SOL 108 and
// SOL 111 solvers run them unchanged.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>

#include "cvm/bulk_parser/cards/random.hpp"
#include "cvm/bulk_parser/diagnostics.hpp"
#include "cvm/studies/road_psd.hpp"
#include "cvm/tyre_boundary/speeds.hpp"
#include "random_response.hpp"
#include "sol108_output.hpp"
#include "sol111.hpp"

namespace cvm::app {

namespace {

constexpr const char* kMarker = "CVMROADINPUT";

std::string at_card(const bulk::Deck& deck, const bulk::CardOrigin& o, std::string_view card, int id, int field,
                    std::string_view field_name, const std::string& message,
                    bulk::Severity sev = bulk::Severity::Error) {
  return bulk::format_diagnostic(bulk::Diagnostic{sev, deck.location(o), std::string(card), std::to_string(id), field,
                                                  std::string(field_name), message});
}

std::string at_command(const bulk::CaseCommand& c, const std::string& message) {
  return bulk::format_diagnostic(bulk::Diagnostic{bulk::Severity::Error, c.where, {}, {}, -1, {}, message});
}

/// A TABRND1 as a TABLED1 (same interpolation rules, FLAT as EXTRAP).
std::optional<DynamicTable> tabrnd1_table(const bulk::RandomCards& b, int id) {
  for (const bulk::Tabrnd1& t : b.tabrnd1)
    if (t.id == id) {
      bulk::BulkData one;
      one.tabled1s.push_back(bulk::Tabled1{t.id, t.xaxis, t.yaxis, t.flat, t.x, t.y, t.origin});
      return DynamicTable::find(one, id);
    }
  return std::nullopt;
}

const bulk::Grid* grid_of(const bulk::BulkData& b, int id) {
  for (const bulk::Grid& g : b.grids)
    if (g.id == id) return &g;
  return nullptr;
}

/// The largest id among the load and constraint sets, so generated sets cannot collide.
int largest_set_id(const bulk::BulkData& b) {
  int m = 0;
  const auto take = [&](const auto& table, auto member) {
    for (const auto& c : table) m = std::max(m, c.*member);
  };
  take(b.rload1s, &bulk::Rload1::sid);
  take(b.rload1s, &bulk::Rload1::excite_id);
  take(b.rload2s, &bulk::Rload2::sid);
  take(b.rload2s, &bulk::Rload2::excite_id);
  take(b.dloads, &bulk::Dload::sid);
  take(b.runouts, &bulk::Runout::sid);
  take(b.unbals, &bulk::Unbal::sid);
  take(b.spcds, &bulk::Spcd::sid);
  take(b.spcs, &bulk::Spc::sid);
  take(b.spc1s, &bulk::Spc1::sid);
  take(b.dareas, &bulk::Darea::sid);
  return m;
}

/// The road group of a ROAD card for `subcase` (speed, delays, tracks); problems to `errors`.
RandomGroup road_group(const bulk::Deck& deck, const bulk::Road& road, const bulk::Subcase& sub, int label,
                       std::vector<std::string>& errors) {
  RandomGroup g;
  g.random_sid = road.sid;
  g.subcase = label == 0 ? 1 : label;
  g.road = true;
  g.lr = road.lr;
  bulk::DiagnosticSink sink;
  const double metres = tyre::length_unit_in_metres(deck, sink);
  const std::vector<double> speeds = tyre::subcase_speeds(deck, sub, sink);
  for (const bulk::Diagnostic& d : sink.diagnostics())
    if (d.severity == bulk::Severity::Error) errors.push_back(bulk::format_diagnostic(d));
  if (road.v && !speeds.empty() && std::abs(speeds.front() - *road.v) > 1e-12 * *road.v)
    errors.push_back(at_card(deck, road.origin, "ROAD", road.sid, 4, "V",
                             fmt::format("V = {} differs from the case-control SPEED {} of subcase {}", *road.v,
                                         speeds.front(), label)));
  if (road.v) g.speed = *road.v;
  else if (speeds.size() == 1) g.speed = speeds.front();
  else
    errors.push_back(at_card(deck, road.origin, "ROAD", road.sid, 4, "V",
                             fmt::format("no speed: give V or one case-control SPEED in subcase {}", label)));
  // The class mean stays in SI (m^3 at n0 = 0.1 cycles/m); road_psd converts G_z to deck units.
  g.metres = metres;
  if (!road.road_class.empty()) g.gd_n0 = *studies::iso8608_class_mean(road.road_class[0]);
  if (road.table > 0) g.profile = DynamicTable::find(deck.bulk, road.table);
  if (road.tcoh > 0) g.coherence = DynamicTable::find(deck.bulk, road.tcoh);
  // Delay from the road-contact x: the vehicle travels in -x (x rearward, docs/tyre_boundary.md),
  // so the wheel with the smallest x meets a road point first; tau_i = (x_i - x_front) / V0.
  std::vector<double> x;
  for (std::size_t k = 0; k < road.wheels.size(); ++k) {
    const bulk::RoadWheel& w = road.wheels[k];
    int point = w.id;
    if (road.kind == "TYRE")
      for (const bulk::Tyre& t : deck.bulk.tyres)
        if (t.tid == w.id) point = t.groad ? *t.groad : t.gc;
    const bulk::Grid* grid = grid_of(deck.bulk, point);
    if (!grid || (grid->cp && *grid->cp != 0)) {
      errors.push_back(at_card(deck, road.origin, "ROAD", road.sid, static_cast<int>(9 + 2 * k), "ID",
                               fmt::format("the road-contact grid {} of wheel {} must be a GRID in the basic system "
                                           "(CP blank or 0): its x sets the wheelbase delay",
                                           point, w.id)));
      x.push_back(0.0);
      continue;
    }
    x.push_back(grid->x[0]);
    g.track.push_back(w.track[0]);
  }
  const double front = x.empty() ? 0.0 : *std::min_element(x.begin(), x.end());
  for (double xi : x) g.tau.push_back(g.speed > 0.0 ? (xi - front) / g.speed : 0.0);
  return g;
}

/// Adds the unit road input Z_r = 1 of wheel `k` as load set `sid`: SPCD + RLOAD1 TYPE DISP on
/// the road grid's T3, or a RUNOUT E = 1 when the TYRE's road end is ground. The cards carry the
/// ROAD's origin, so a solver error about them (a road grid not in the SPC set) names its line.
void add_unit_input(bulk::BulkData& b, const bulk::Road& road, std::size_t k, int sid) {
  const bulk::RoadWheel& w = road.wheels[k];
  std::optional<int> grid;
  if (road.kind == "GRID") grid = w.id;
  else
    for (const bulk::Tyre& t : b.tyres)
      if (t.tid == w.id) grid = t.groad;
  if (!grid) {  // tyre on ground: (KZ + i w CZ) Z_r on GW, a run-out of E = 1
    b.runouts.push_back(bulk::Runout{sid, w.id, 1, 1.0, 0.0, std::nullopt, road.origin});
    return;
  }
  bulk::Components t3;
  t3.mask = 1u << 3;
  b.spcds.push_back(bulk::Spcd{sid, {bulk::SpcPoint{*grid, t3, 1.0}}, road.origin});
  bulk::Rload1 r;
  r.sid = sid;
  r.excite_id = sid;
  r.tc.value = 1.0;
  r.type = bulk::ExcitationType::Displacement;
  r.origin = road.origin;
  b.rload1s.push_back(r);
}

}  // namespace

RandomPlan plan_random_response(const bulk::Deck& deck) {
  RandomPlan plan;
  std::optional<bulk::Deck> copy;  // made only when a ROAD subcase is expanded
  const bulk::CaseControl& cc = deck.case_control;
  const std::vector<const bulk::Subcase*> subs = cc.effective_subcases();
  const bulk::RandomCards cards = bulk::random_cards(deck.bulk);
  for (const bulk::Randt1& t : cards.randt1)
    plan.warnings.push_back(at_card(deck, t.origin, "RANDT1", t.sid, -1, {},
                                    "autocorrelation not computed (cvm gives PSD, RMS and N0 only)",
                                    bulk::Severity::Warning));
  // Already expanded: rebuild the road groups from the marker subcases.
  std::map<int, std::size_t> road_group_of;  // original subcase -> group index
  for (const bulk::Subcase* s : subs) {
    const bulk::CaseCommand* m = s->find(kMarker);
    if (!m) continue;
    std::istringstream in(m->value);
    int label = 0;
    in >> label;
    const bulk::CaseCommand* r = cc.lookup(*s, "RANDOM");
    const int sid = r ? std::atoi(r->value.c_str()) : 0;
    const auto road = std::find_if(cards.roads.begin(), cards.roads.end(),
                                   [&](const bulk::Road& x) { return x.sid == sid; });
    if (road == cards.roads.end()) continue;
    if (!road_group_of.contains(label)) {
      road_group_of[label] = plan.groups.size();
      plan.groups.push_back(road_group(deck, *road, *s, label, plan.errors));
    }
    plan.groups[road_group_of[label]].inputs.push_back(s->id);
  }

  std::map<int, bool> randps_done;
  int next_subcase = 0, next_sid = largest_set_id(deck.bulk) + 1;
  for (const bulk::Subcase* s : subs) next_subcase = std::max(next_subcase, s->id + 1);
  std::vector<bulk::Subcase> expanded;
  bool any_road = false;
  for (const bulk::Subcase* s : subs) {
    const bulk::CaseCommand* r = cc.lookup(*s, "RANDOM");
    if (!r || r->value.empty() || r->value == "NONE" || s->find(kMarker)) {
      expanded.push_back(*s);
      continue;
    }
    int sid = 0;
    try {
      sid = std::stoi(r->value);
    } catch (const std::exception&) {
      plan.errors.push_back(at_command(*r, fmt::format("RANDOM = {}: not a set id", r->value)));
      continue;
    }
    const auto road = std::find_if(cards.roads.begin(), cards.roads.end(),
                                   [&](const bulk::Road& x) { return x.sid == sid; });
    const bool has_randps = std::any_of(cards.randps.begin(), cards.randps.end(),
                                        [&](const bulk::Randps& p) { return p.sid == sid; });
    if (road == cards.roads.end() && !has_randps) {
      plan.errors.push_back(at_command(*r, fmt::format("RANDOM = {}: no RANDPS or ROAD card has SID {}", sid, sid)));
      continue;
    }
    if (road != cards.roads.end() && has_randps) {
      plan.errors.push_back(at_command(*r, fmt::format("RANDOM = {}: both RANDPS and ROAD cards have SID {}", sid, sid)));
      continue;
    }
    if (has_randps) {
      expanded.push_back(*s);
      if (randps_done[sid]) continue;
      randps_done[sid] = true;
      RandomGroup g;
      g.random_sid = sid;
      std::map<int, std::size_t> index;
      for (const bulk::Randps& p : cards.randps) {
        if (p.sid != sid) continue;
        for (const auto& [id, field, name] : {std::tuple{p.j, 2, "J"}, std::tuple{p.k, 3, "K"}}) {
          if (std::none_of(subs.begin(), subs.end(), [&](const bulk::Subcase* x) { return x->id == id; })) {
            plan.errors.push_back(at_card(deck, p.origin, "RANDPS", p.sid, field, name,
                                          fmt::format("subcase {} is not in the case control", id)));
            continue;
          }
          if (!index.contains(id)) {
            index[id] = g.inputs.size();
            g.inputs.push_back(id);
          }
        }
        if (!index.contains(p.j) || !index.contains(p.k)) continue;
        RandomGroup::Term t{index[p.j], index[p.k], {p.x, p.y}, std::nullopt};
        if (p.tid > 0) {
          t.g = tabrnd1_table(cards, p.tid);
          if (!t.g) {
            plan.errors.push_back(at_card(deck, p.origin, "RANDPS", p.sid, 6, "TID",
                                          fmt::format("TABRND1 {} is not defined", p.tid)));
            continue;
          }
        }
        g.terms.push_back(t);
      }
      g.subcase = g.inputs.empty() ? s->id : *std::min_element(g.inputs.begin(), g.inputs.end());
      plan.groups.push_back(std::move(g));
      continue;
    }
    // ROAD: one subcase per wheel.
    any_road = true;
    if (!copy) copy = deck;
    for (std::size_t k = 0; k < road->wheels.size(); ++k) {
      bulk::Subcase w;
      w.id = next_subcase++;
      w.where = s->where;
      if (s != &cc.global) std::copy_if(s->commands.begin(), s->commands.end(), std::back_inserter(w.commands),
                                        [](const bulk::CaseCommand& c) { return c.name != "DLOAD"; });
      const int load = next_sid++;
      add_unit_input(copy->bulk, *road, k, load);
      w.commands.push_back(bulk::CaseCommand{"DLOAD", {}, std::to_string(load), r->where});
      w.commands.push_back(bulk::CaseCommand{kMarker, {}, fmt::format("{} {}", s->id, k), r->where});
      w.commands.push_back(bulk::CaseCommand{"RANDOM", {}, std::to_string(sid), r->where});
      if (road->v && !cc.lookup(*s, "SPEED"))
        w.commands.push_back(bulk::CaseCommand{"SPEED", {}, fmt::format("{:.17g}", *road->v), r->where});
      expanded.push_back(std::move(w));
    }
  }
  if (any_road && plan.errors.empty()) {
    copy->case_control.subcases = std::move(expanded);
    RandomPlan again = plan_random_response(*copy);  // the groups, from the marker subcases
    again.deck = std::move(*copy);
    again.expanded = true;
    return again;
  }
  return plan;
}

int run_frequency_response_command(const std::string& deck_path, const std::string& out_dir, const bulk::Deck& deck,
                                   int sol, const Sol103Options& options) {
  RandomPlan plan = plan_random_response(deck);
  for (const std::string& w : plan.warnings) std::cerr << w << "\n";
  if (!plan.errors.empty()) {
    for (const std::string& e : plan.errors) std::cerr << e << "\n";
    std::cerr << "cvm run: error: the random response input is wrong; nothing was solved\n";
    return 1;
  }
  const bulk::Deck& used = plan.expanded ? plan.deck : deck;
  return sol == 108 ? run_direct_frequency_response(deck_path, out_dir, used, options)
                    : run_modal_frequency_response(deck_path, out_dir, used, options);
}

}  // namespace cvm::app
