// Field descriptions of the random-response cards RANDPS, RANDT1 (MSC QRG layouts) and the cvm
// road card ROAD (docs/cards.md "Rolling-vehicle cards", docs/random_response.md). TABRND1 shares
// the TABLED1 readers in dynamics_tables.cpp.
#include "../text_util.hpp"
#include "dynamics_parts.hpp"
#include "family_registration.hpp"
#include "random_parts.hpp"
#include "cvm/bulk_parser/cards/random.hpp"

namespace cvm::bulk {

using dyn::positive_id;

template <class IO>
void fields(IO& io, Randps& c) {
  positive_id(io, 1, "SID", c.sid);
  positive_id(io, 2, "J", c.j);
  positive_id(io, 3, "K", c.k);
  io.real_or(4, "X", c.x, 0.0);
  io.real_or(5, "Y", c.y, 0.0);
  io.integer_or(6, "TID", c.tid, 0);
  io.no_more_fields(6);
  if constexpr (IO::reading) {
    io.check(c.k >= c.j, 3, "K", "must be >= J (the lower triangle is the conjugate)");
    io.check(c.j != c.k || (c.x > 0.0 && c.y == 0.0), 4, "X",
             "an auto-spectrum (J = K) needs X > 0 and Y = 0");
    io.check(c.tid >= 0, 6, "TID", "must be >= 0 (0 or blank: G(f) = 1)");
  }
}

template <class IO>
void fields(IO& io, Randt1& c) {
  positive_id(io, 1, "SID", c.sid);
  io.integer(2, "N", c.n);
  io.real(3, "T0", c.t0);
  io.real(4, "TMAX", c.tmax);
  io.no_more_fields(4);
  if constexpr (IO::reading) {
    io.check(c.n > 0, 2, "N", "must be > 0");
    io.check(c.t0 >= 0.0, 3, "T0", "must be >= 0");
    io.check(c.tmax > c.t0, 4, "TMAX", "must be greater than T0");
  }
}

template <class IO>
void fields(IO& io, Road& c) {
  positive_id(io, 1, "SID", c.sid);
  io.word_or(2, "CLASS", c.road_class, "");
  io.integer_or(3, "TABLE", c.table, 0);
  io.optional_real(4, "V", c.v);
  io.word_or(5, "KIND", c.kind, "TYRE");
  io.word_or(6, "LR", c.lr, "SAME");
  io.integer_or(7, "TCOH", c.tcoh, 0);
  if constexpr (IO::reading) {
    io.check(io.blank(8), 8, nullptr, "field 9 must be blank (the wheels start on the continuation)");
    io.check(c.road_class.empty() || (c.road_class.size() == 1 && c.road_class[0] >= 'A' && c.road_class[0] <= 'H'),
             2, "CLASS", "'" + c.road_class + "' is not an ISO 8608 class A to H");
    io.check(c.road_class.empty() != (c.table == 0), 3, "TABLE",
             "give exactly one of CLASS (A-H) and TABLE (a TABLED1 of G_d(n))");
    io.check(c.table >= 0, 3, "TABLE", "must be a TABLED1 id > 0 (or blank with a CLASS)");
    io.check(!c.v || *c.v > 0.0, 4, "V", "must be > 0 (or blank for the case-control SPEED)");
    io.check(c.kind == "TYRE" || c.kind == "GRID", 5, "KIND", "'" + c.kind + "' is not TYRE or GRID");
    io.check(c.lr == "SAME" || c.lr == "INDEP" || c.lr == "COHER", 6, "LR",
             "'" + c.lr + "' is not SAME, INDEP or COHER");
    io.check((c.lr == "COHER") == (c.tcoh > 0), 7, "TCOH",
             "LR = COHER needs TCOH, a TABLED1 of the coherence gamma(n); other LR values leave it blank");
    c.wheels.clear();
    for (std::size_t i = 9; i <= io.last_used(); i += 2) {
      if (io.blank(i) && io.blank(i + 1)) continue;
      RoadWheel w;
      positive_id(io, i, "ID", w.id);
      io.word_or(i + 1, "TRACK", w.track, "");
      io.check(w.track == "L" || w.track == "R", i + 1, "TRACK", "'" + w.track + "' is not L or R");
      c.wheels.push_back(w);
    }
    io.check(!c.wheels.empty(), 9, "ID1", "at least one wheel (ID TRACK) is required");
  } else {
    for (std::size_t k = 0; k < c.wheels.size(); ++k) {
      io.integer(9 + 2 * k, "ID", c.wheels[k].id);
      io.set(10 + 2 * k, c.wheels[k].track);
    }
  }
}

namespace {

void read_fields(const CardReader& r, Randps& c) { fields(r, c); }
void read_fields(const CardReader& r, Randt1& c) { fields(r, c); }
void read_fields(const CardReader& r, Road& c) { fields(r, c); }
void read_fields(const CardReader& r, Tabrnd1& c) { tabrnd1_fields(r, c); }

/// Reads (so every field is checked where the card is) and keeps the card verbatim.
template <class T>
void read_kept(const CardReader& r, BulkData& b, CardOrigin origin) {
  T card;
  read_fields(r, card);
  UnsupportedCard& u = b.unsupported.emplace_back();
  u.name = r.raw().name;
  for (std::string_view f : r.raw().fields) u.fields.emplace_back(f);
  for (const SourceLine* l : r.raw().physical_lines) u.lines.emplace_back(l->text);
  u.origin = origin;
}

template <class T>
void reread(const UnsupportedCard& u, std::vector<T>& out) {
  RawCard raw;
  raw.name = u.name;
  for (const std::string& f : u.fields) raw.fields.emplace_back(f);
  T card;
  read_fields(CardReader(raw), card);
  card.origin = u.origin;
  out.push_back(std::move(card));
}

}  // namespace

RandomCards random_cards(const BulkData& b) {
  RandomCards c;
  for (const UnsupportedCard& u : b.unsupported) {
    if (u.name == "RANDPS") reread(u, c.randps);
    else if (u.name == "RANDT1") reread(u, c.randt1);
    else if (u.name == "TABRND1") reread(u, c.tabrnd1);
    else if (u.name == "ROAD") reread(u, c.roads);
  }
  return c;
}

void register_random_cards(CardRegistry& r) {
  r.add("RANDPS", read_kept<Randps>, "random");
  r.add("RANDT1", read_kept<Randt1>, "random");
  r.add("TABRND1", read_kept<Tabrnd1>, "random");
  r.add("ROAD", read_kept<Road>, "random");
}

}  // namespace cvm::bulk
