// Field descriptions of the dynamic tables TABLED1-4 and TABDMP1: a header line, then values
// from field 9 up to the word ENDT (MSC QRG field numbering).
#include <string>

#include "dynamics_parts.hpp"
#include "../text_util.hpp"
#include "random_parts.hpp"

namespace cvm::bulk {

using dyn::positive_id;

namespace {

bool is_word_at(const CardReader& r, std::size_t i, std::string_view w) {
  return iequals(r.text(i), w);
}

/// Fails unless ENDT at `endt` is the card's last non-blank field.
void nothing_after_endt(const CardReader& r, std::size_t endt) {
  if (r.last_used() > endt)
    r.fail(r.last_used(), nullptr,
           fmt::format("unexpected value '{}' after ENDT", r.text(r.last_used())));
}

/// (x, y) pairs from field `first` to ENDT; pairs holding SKIP are dropped. When writing, the
/// pairs and then ENDT.
template <class IO>
void xy_pairs(IO& io, std::size_t first, const char* xname, const char* yname,
              std::vector<double>& x, std::vector<double>& y) {
  if constexpr (IO::reading) {
    x.clear();
    y.clear();
    const std::size_t last = io.last_used();
    for (std::size_t i = first;; i += 2) {
      if (i > last) io.fail(last + 1, xname, "the table must end with ENDT");
      if (is_word_at(io, i, "ENDT")) {
        nothing_after_endt(io, i);
        break;
      }
      if (is_word_at(io, i + 1, "ENDT"))
        io.fail(i + 1, yname, "ENDT inside an (x, y) pair: " + std::string(yname) + " is missing");
      if (is_word_at(io, i, "SKIP") || is_word_at(io, i + 1, "SKIP")) continue;
      double xv = 0.0, yv = 0.0;
      io.real(i, xname, xv);
      io.real(i + 1, yname, yv);
      x.push_back(xv);
      y.push_back(yv);
    }
    io.check(!x.empty(), first, xname, "the table needs at least one (x, y) pair");
    for (std::size_t k = 1; k < x.size(); ++k)
      io.check(x[k] >= x[k - 1], first + 2 * k, xname,
               "x values must not decrease (" + format_nastran_real(x[k], 0) + " after " +
                   format_nastran_real(x[k - 1], 0) + ")");
  } else {
    for (std::size_t k = 0; k < x.size(); ++k) {
      io.real(first + 2 * k, xname, x[k]);
      io.real(first + 2 * k + 1, yname, y[k]);
    }
    io.set(first + 2 * x.size(), "ENDT");
  }
}

template <class IO>
void axis(IO& io, std::size_t i, const char* name, std::string& v) {
  io.word_or(i, name, v, "LINEAR");
  io.check(v == "LINEAR" || v == "LOG", i, name, "'" + v + "' is not LINEAR or LOG");
}

template <class IO>
void extrap(IO& io, std::size_t i, std::optional<int>& v) {
  io.optional_integer(i, "EXTRAP", v);
  io.check(!v || *v == 0 || *v == 1, i, "EXTRAP", "must be 0 or 1");
}

template <class IO>
void blank_header_fields(IO& io, std::size_t from) {
  if constexpr (IO::reading)
    for (std::size_t i = from; i <= 8; ++i)
      io.check(io.blank(i), i, nullptr,
               fmt::format("unexpected value '{}' in the table header", io.text(i)));
}

}  // namespace

template <class IO>
void fields(IO& io, Tabled1& c) {
  positive_id(io, 1, "ID", c.id);
  axis(io, 2, "XAXIS", c.xaxis);
  axis(io, 3, "YAXIS", c.yaxis);
  extrap(io, 4, c.extrap);
  blank_header_fields(io, 5);
  xy_pairs(io, 9, "x", "y", c.x, c.y);
  if constexpr (IO::reading) {
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      io.check(c.xaxis != "LOG" || c.x[k] > 0.0, 9 + 2 * k, "x", "x must be > 0 on a LOG axis");
      io.check(c.yaxis != "LOG" || c.y[k] > 0.0, 10 + 2 * k, "y", "y must be > 0 on a LOG axis");
    }
  }
}

// TABRND1 (random response PSD, MSC QRG): the TABLED1 layout with FLAT in place of EXTRAP.
template <class IO>
void fields(IO& io, Tabrnd1& c) {
  positive_id(io, 1, "ID", c.id);
  axis(io, 2, "XAXIS", c.xaxis);
  axis(io, 3, "YAXIS", c.yaxis);
  io.optional_integer(4, "FLAT", c.flat);
  io.check(!c.flat || *c.flat == 0 || *c.flat == 1, 4, "FLAT", "must be 0 or 1");
  blank_header_fields(io, 5);
  xy_pairs(io, 9, "f", "g", c.x, c.y);
  if constexpr (IO::reading)
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      io.check(c.x[k] >= 0.0 && (c.xaxis != "LOG" || c.x[k] > 0.0), 9 + 2 * k, "f",
               "frequencies must be >= 0 (> 0 on a LOG axis)");
      io.check(c.yaxis != "LOG" || c.y[k] > 0.0, 10 + 2 * k, "g", "g must be > 0 on a LOG axis");
    }
}

template <class IO>
void fields(IO& io, Tabled2& c) {
  positive_id(io, 1, "ID", c.id);
  io.real(2, "X1", c.x1);
  extrap(io, 3, c.extrap);
  blank_header_fields(io, 4);
  xy_pairs(io, 9, "x", "y", c.x, c.y);
}

template <class IO>
void fields(IO& io, Tabled3& c) {
  positive_id(io, 1, "ID", c.id);
  io.real(2, "X1", c.x1);
  io.real(3, "X2", c.x2);
  extrap(io, 4, c.extrap);
  blank_header_fields(io, 5);
  io.check(c.x2 != 0.0, 3, "X2", "must not be 0");
  xy_pairs(io, 9, "x", "y", c.x, c.y);
}

template <class IO>
void fields(IO& io, Tabled4& c) {
  positive_id(io, 1, "ID", c.id);
  io.real(2, "X1", c.x1);
  io.real(3, "X2", c.x2);
  io.real(4, "X3", c.x3);
  io.real(5, "X4", c.x4);
  blank_header_fields(io, 6);
  io.check(c.x2 != 0.0, 3, "X2", "must not be 0");
  io.check(c.x3 < c.x4, 5, "X4", "must be greater than X3");
  if constexpr (IO::reading) {
    c.a.clear();
    const std::size_t last = io.last_used();
    for (std::size_t i = 9;; ++i) {
      if (i > last) io.fail(last + 1, "A", "the table must end with ENDT");
      if (is_word_at(io, i, "ENDT")) {
        nothing_after_endt(io, i);
        break;
      }
      double a = 0.0;
      io.real(i, "A", a);
      c.a.push_back(a);
    }
    io.check(!c.a.empty(), 9, "A0", "at least one coefficient is required");
  } else {
    io.real_list(9, "A", c.a);
    io.set(9 + c.a.size(), "ENDT");
  }
}

template <class IO>
void fields(IO& io, Tabdmp1& c) {
  positive_id(io, 1, "ID", c.id);
  io.word_or(2, "TYPE", c.type, "G");
  io.check(c.type == "G" || c.type == "CRIT" || c.type == "Q", 2, "TYPE",
           "'" + c.type + "' is not G, CRIT or Q");
  blank_header_fields(io, 3);
  xy_pairs(io, 9, "f", "g", c.f, c.g);
}

CVM_GENERIC_WRITER(Tabled1)
CVM_GENERIC_WRITER(Tabled2)
CVM_GENERIC_WRITER(Tabled3)
CVM_GENERIC_WRITER(Tabled4)
CVM_GENERIC_WRITER(Tabdmp1)

void tabrnd1_fields(const CardReader& r, Tabrnd1& c) { fields(r, c); }

void register_dynamics_table_cards(CardRegistry& r) {
  r.add("TABLED1", read_generic<Tabled1>, "dynamics");
  r.add("TABLED2", read_generic<Tabled2>, "dynamics");
  r.add("TABLED3", read_generic<Tabled3>, "dynamics");
  r.add("TABLED4", read_generic<Tabled4>, "dynamics");
  r.add("TABDMP1", read_generic<Tabdmp1>, "dynamics");
}

}  // namespace cvm::bulk
