// Cross-references of the random-response cards: TABRND1 ids are tables; RANDPS names an existing
// TABRND1 (or 0); ROAD names an existing TABLED1 (profile PSD, coherence) and existing TYREs or
// grids. The subcases J, K of RANDPS are case-control ids: app/random_response_setup.cpp checks
// them.
#include <fmt/format.h>

#include <unordered_set>

#include "random_parts.hpp"

namespace cvm::bulk {

void index_random_cards(const BulkData& b, IdIndex& index, XrefContext& ctx) {
  const RandomCards rc = random_cards(b);
  for (const auto& t : rc.tabrnd1)
    if (const IdDefinition* earlier = index.define(IdSpace::Table, t.id, "TABRND1", t.origin))
      ctx.duplicate(IdSpace::Table, t.id, "TABRND1", t.origin, *earlier);
  std::unordered_set<int> roads;
  for (const auto& r : rc.roads)
    if (!roads.insert(r.sid).second) ctx.error(r.origin, "ROAD", r.sid, fmt::format("ROAD {} is defined twice", r.sid));
}

void check_random_cards(const BulkData& b, XrefContext& ctx) {
  const RandomCards rc = random_cards(b);
  for (const auto& c : rc.randps)
    ctx.require_nonzero(IdSpace::Table, c.tid, "TABRND1", "RANDPS", c.sid, c.origin, {"TABRND1"});
  std::unordered_set<int> tyres;
  for (const auto& t : b.tyres) tyres.insert(t.tid);
  for (const auto& r : rc.roads) {
    ctx.require_nonzero(IdSpace::Table, r.table, "TABLED1", "ROAD", r.sid, r.origin, {"TABLED1"});
    ctx.require_nonzero(IdSpace::Table, r.tcoh, "TABLED1", "ROAD", r.sid, r.origin, {"TABLED1"});
    for (std::size_t k = 0; k < r.wheels.size(); ++k) {
      const int id = r.wheels[k].id;
      const int field = static_cast<int>(9 + 2 * k);
      if (r.kind == "TYRE" && !tyres.contains(id))
        ctx.field_error(r.origin, "ROAD", r.sid, field, "ID",
                        fmt::format("TYRE {} is not defined (KIND = TYRE: the ids are tyre ids)", id));
      if (r.kind == "GRID") ctx.require(IdSpace::Point, id, "GRID", "ROAD", r.sid, r.origin, {"GRID"});
    }
  }
}

}  // namespace cvm::bulk
