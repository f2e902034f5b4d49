// Field descriptions of the rolling-vehicle extension cards TYRE, CENTRIF, VSPEED, VSPEED1,
// RUNOUT, UNBAL (docs/tyre_boundary.md). TYRE keeps a fixed field layout: truck-deck generators write it.
#include "../text_util.hpp"
#include "dynamics_parts.hpp"
#include "family_registration.hpp"
#include "cvm/bulk_parser/cards/vehicle.hpp"

namespace cvm::bulk {

using dyn::positive_id;

namespace {

template <class IO>
void nonnegative(IO& io, std::size_t i, const char* name, double& v) {
  io.real_or(i, name, v, 0.0);
  io.check(v >= 0.0, i, name, "must be >= 0");
}

template <class IO>
void optional_id(IO& io, std::size_t i, const char* name, std::optional<int>& v) {
  io.optional_integer(i, name, v);
  io.check(!v || (*v > 0 && *v < 100000000), i, name, "must be between 1 and 99999999 (or blank)");
}

/// UNIT of VSPEED/VSPEED1: blank (deck length unit per second), KMH or MPH.
template <class IO>
void speed_unit(IO& io, std::size_t i, std::string& unit) {
  io.text_or(i, "UNIT", unit, "");
  io.check(unit.empty() || unit == "KMH" || unit == "MPH", i, "UNIT",
           "must be blank (length unit per second), KMH or MPH");
}

/// RUNOUT and UNBAL share one layout: SID TID ORDER AMPLITUDE PHASE RE.
template <class IO, class Card>
void wheel_excitation(IO& io, Card& c, const char* amplitude_name, double& amplitude) {
  positive_id(io, 1, "SID", c.sid);
  positive_id(io, 2, "TID", c.tid);
  io.integer_or(3, "ORDER", c.order, 1);
  io.check(c.order >= 1, 3, "ORDER", "the harmonic order must be an integer >= 1");
  io.real(4, amplitude_name, amplitude);
  io.real_or(5, "PHASE", c.phase, 0.0);
  io.optional_real(6, "RE", c.re);
  io.no_more_fields(6);
  if constexpr (IO::reading) io.check(!c.re || *c.re > 0.0, 6, "RE", "must be > 0 (or blank for the TYRE's R)");
}

}  // namespace

template <class IO>
void fields(IO& io, Runout& c) {
  wheel_excitation(io, c, "E", c.e);
}

template <class IO>
void fields(IO& io, Unbal& c) {
  wheel_excitation(io, c, "MUE", c.mue);
}

template <class IO>
void fields(IO& io, Tyre& c) {
  positive_id(io, 1, "TID", c.tid);
  positive_id(io, 2, "GW", c.gw);
  positive_id(io, 3, "GC", c.gc);
  optional_id(io, 4, "GROAD", c.groad);
  positive_id(io, 5, "GREF", c.gref);
  nonnegative(io, 6, "CA", c.ca);
  nonnegative(io, 7, "CM", c.cm);
  nonnegative(io, 8, "S", c.s);
  nonnegative(io, 9, "A", c.a);
  nonnegative(io, 10, "K", c.k);
  nonnegative(io, 11, "KZ", c.kz);
  nonnegative(io, 12, "CZ", c.cz);
  io.optional_real(13, "R", c.r);
  nonnegative(io, 14, "IW", c.iw);
  io.optional_real(15, "MA", c.ma);
  optional_id(io, 16, "EPID", c.epid);
  io.no_more_fields(16);
  if constexpr (IO::reading) {
    io.check(!c.r || *c.r > 0.0, 13, "R", "must be > 0");
    io.check(c.iw == 0.0 || c.r, 13, "R", "a loaded radius is required when IW > 0 (spin w = -V/R)");
    io.check(!c.ma || *c.ma > 0.0, 15, "MA", "must be > 0 (or blank for the default)");
    io.check(c.ma || c.s + c.a > 0.0, 15, "MA",
             "the default slip mass scales with S + A, which are both 0: give MA explicitly");
    io.check(c.gc != c.gref, 5, "GREF", "the reference-yaw grid must differ from the contact grid GC");
  }
}

/// Ids with `A THRU B` ranges from field `first` to the last used field (CENTRIF grids or SEIDs).
template <class IO>
void read_id_ranges(IO& io, std::size_t first, const char* name, std::vector<IdRange>& out) {
  out.clear();
  const std::size_t last = io.last_used();
  for (std::size_t i = first; i <= last; ++i) {
    if (io.blank(i)) continue;
    if (iequals(io.text(i), "THRU")) {
      io.check(!out.empty() && out.back().first == out.back().last, i, "THRU",
               fmt::format("THRU needs a single {} id before it", name));
      std::size_t j = i + 1;
      while (j <= last && io.blank(j)) ++j;
      int hi = 0;
      positive_id(io, j, name, hi);
      io.check(hi > out.back().first, j, name, "a THRU range must run upwards");
      out.back().last = hi;
      i = j;
      continue;
    }
    int g = 0;
    positive_id(io, i, name, g);
    out.push_back({g, g});
  }
}

template <class IO>
void write_id_ranges(IO& io, std::size_t first, const char* name, const std::vector<IdRange>& ranges) {
  std::size_t i = first;
  for (const IdRange& r : ranges) {
    io.integer(i++, name, r.first);
    if (r.last != r.first) {
      io.set(i++, "THRU");
      io.integer(i++, name, r.last);
    }
  }
}

template <class IO>
void fields(IO& io, Centrif& c) {
  positive_id(io, 1, "CID", c.cid);
  positive_id(io, 2, "GREF", c.gref);
  if constexpr (IO::reading) {
    const bool se_form = !io.blank(3) && iequals(io.text(3), "SE");
    if (se_form) {
      c.ranges.clear();
      read_id_ranges(io, 4, "SEID", c.superelements);
      io.check(!c.superelements.empty(), 4, "SEID", "CENTRIF SE needs at least one superelement id");
    } else {
      c.superelements.clear();
      read_id_ranges(io, 3, "G", c.ranges);
      io.check(!c.ranges.empty(), 3, "G1", "at least one mass grid is required");
    }
  } else if (!c.superelements.empty()) {
    io.set(3, "SE");
    write_id_ranges(io, 4, "SEID", c.superelements);
  } else {
    write_id_ranges(io, 3, "G", c.ranges);
  }
}

template <class IO>
void fields(IO& io, Vspeed& c) {
  positive_id(io, 1, "SID", c.sid);
  speed_unit(io, 2, c.unit);
  if constexpr (IO::reading) {
    c.v.clear();
    for (std::size_t i = 3; i <= io.last_used(); ++i) {
      if (io.blank(i)) continue;
      double v = 0.0;
      io.real(i, "V", v);
      io.check(v > 0.0, i, "V", "speeds must be > 0");
      c.v.push_back(v);
    }
    io.check(!c.v.empty(), 3, "V1", "at least one speed is required");
  } else {
    for (std::size_t k = 0; k < c.v.size(); ++k) io.real(3 + k, "V", c.v[k]);
  }
}

template <class IO>
void fields(IO& io, Vspeed1& c) {
  positive_id(io, 1, "SID", c.sid);
  speed_unit(io, 2, c.unit);
  io.real(3, "V0", c.v0);
  io.real(4, "DV", c.dv);
  io.integer(5, "N", c.n);
  io.no_more_fields(5);
  if constexpr (IO::reading) {
    io.check(c.v0 > 0.0, 3, "V0", "must be > 0");
    io.check(c.n >= 0, 5, "N", "must be >= 0");
    io.check(c.v0 + c.n * c.dv > 0.0, 4, "DV", "the last speed V0 + N DV must be > 0");
  }
}

CVM_GENERIC_WRITER(Tyre)
CVM_GENERIC_WRITER(Centrif)
CVM_GENERIC_WRITER(Vspeed)
CVM_GENERIC_WRITER(Vspeed1)
CVM_GENERIC_WRITER(Runout)
CVM_GENERIC_WRITER(Unbal)

void register_vehicle_cards(CardRegistry& r) {
  r.add("TYRE", read_generic<Tyre>, "vehicle");
  r.add("CENTRIF", read_generic<Centrif>, "vehicle");
  r.add("VSPEED", read_generic<Vspeed>, "vehicle");
  r.add("VSPEED1", read_generic<Vspeed1>, "vehicle");
  r.add("RUNOUT", read_generic<Runout>, "vehicle");
  r.add("UNBAL", read_generic<Unbal>, "vehicle");
}

}  // namespace cvm::bulk
