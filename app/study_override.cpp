#include "study_override.hpp"

#include <fmt/format.h>

#include <cmath>
#include <concepts>
#include <optional>
#include <sstream>

#include "cvm/bulk_parser/card_writer.hpp"

namespace cvm::app {

namespace {

using studies::Parameter;

template <class T>
int id_of(const T& c) {
  if constexpr (requires { { c.id } -> std::convertible_to<int>; }) return c.id;
  else if constexpr (requires { { c.tid } -> std::convertible_to<int>; }) return c.tid;
  else return -1;
}

/// Every card `name id` of the deck (main bulk and parts); the same id may be in several parts.
template <class T>
std::vector<T*> find_cards(bulk::Deck& deck, int id) {
  std::vector<T*> out;
  auto scan = [&](bulk::BulkData& b) {
    for (T& c : bulk::table<T>(b))
      if (id_of(c) == id) out.push_back(&c);
  };
  scan(deck.bulk);
  for (auto& [seid, b] : deck.parts) scan(b);
  return out;
}

/// "K3" -> 3 for a prefix of `stem`, in 1..n; nullopt otherwise.
std::optional<std::size_t> indexed(const std::string& field, const std::string& stem, std::size_t n) {
  if (field.size() != stem.size() + 1 || field.compare(0, stem.size(), stem) != 0) return std::nullopt;
  const int k = field.back() - '0';
  if (k < 1 || k > static_cast<int>(n)) return std::nullopt;
  return static_cast<std::size_t>(k - 1);
}

/// The named field of a card, as a pointer to the member to set; nullptr when the name is not
/// one of the fields supported by name for that card.
double* named_field(bulk::Pbush& c, const std::string& f) {
  if (auto k = indexed(f, "K", 6)) {
    if (!c.k) c.k.emplace().fill(0.0);
    return &(*c.k)[*k];
  }
  if (auto k = indexed(f, "B", 6)) {
    if (!c.b) c.b.emplace().fill(0.0);
    return &(*c.b)[*k];
  }
  if (auto k = indexed(f, "GE", 6)) {
    if (!c.ge) c.ge.emplace();
    if (!(*c.ge)[*k]) (*c.ge)[*k] = 0.0;
    return &*(*c.ge)[*k];
  }
  if (f == "GE") return named_field(c, "GE1");
  return nullptr;
}
double* named_field(bulk::Celas2& c, const std::string& f) { return f == "K" ? &c.k : f == "GE" ? &c.ge : nullptr; }
double* named_field(bulk::Pelas& c, const std::string& f) { return f == "K" ? &c.k : f == "GE" ? &c.ge : nullptr; }
double* named_field(bulk::Cdamp2& c, const std::string& f) { return f == "B" ? &c.b : nullptr; }
double* named_field(bulk::Pdamp& c, const std::string& f) { return f == "B" ? &c.b : nullptr; }
double* named_field(bulk::Conm2& c, const std::string& f) { return f == "M" ? &c.m : nullptr; }
double* named_field(bulk::Pshell& c, const std::string& f) {
  if (f != "T") return nullptr;
  if (!c.t) c.t = 0.0;
  return &*c.t;
}
double* named_field(bulk::Mat1& c, const std::string& f) {
  if (f == "RHO") return &c.rho;
  if (f == "GE") return &c.ge;
  std::optional<double>* o = f == "E" ? &c.e : f == "G" ? &c.g : f == "NU" ? &c.nu : nullptr;
  if (!o) return nullptr;
  if (!*o) *o = 0.0;
  return &**o;
}
double* named_field(bulk::Tyre& c, const std::string& f) {
  for (auto [name, member] : {std::pair{"CA", &c.ca}, {"CM", &c.cm}, {"S", &c.s}, {"A", &c.a}, {"K", &c.k},
                              {"KZ", &c.kz}, {"CZ", &c.cz}, {"IW", &c.iw}})
    if (f == name) return member;
  if (f == "R" || f == "MA") {
    std::optional<double>& o = f == "R" ? c.r : c.ma;
    if (!o) o = 0.0;
    return &*o;
  }
  return nullptr;
}

const char* named_fields_of(std::string_view card) {
  if (card == "PBUSH") return "K1-K6, B1-B6, GE1-GE6";
  if (card == "CELAS2" || card == "PELAS") return "K, GE";
  if (card == "CDAMP2" || card == "PDAMP") return "B";
  if (card == "CONM2") return "M";
  if (card == "PSHELL") return "T";
  if (card == "MAT1") return "E, G, NU, RHO, GE";
  if (card == "TYRE") return "CA, CM, S, A, K, KZ, CZ, R, IW, MA";
  return nullptr;
}

/// The field text of a real (always with a decimal point, exact).
std::string field_text(double v) { return bulk::format_nastran_real(v, 0); }

/// Field `number` (Nastran numbering: 1 the name, 2-9 the first line, 10-17 the first
/// continuation, ...) of `card` set to `value`: the card is written in free field, the field
/// replaced, and the text read back by the card's own reader, so its checks apply.
template <class T>
std::string set_field_number(T& card, int number, double value, bool integer_field, const std::string& what) {
  std::string text;
  bulk::write_card(text, card, bulk::FieldFormat::Free);
  std::vector<std::string> fields;
  std::istringstream lines(text);
  std::string line;
  bool first = true;
  while (std::getline(lines, line)) {
    std::istringstream parts(line);
    std::string f;
    bool head = true;
    while (std::getline(parts, f, ',')) {
      if (head && !first) {  // the continuation marker
        head = false;
        continue;
      }
      head = false;
      fields.push_back(f);
    }
    first = false;
  }
  const auto i = static_cast<std::size_t>(number - 1);
  if (fields.size() <= i) fields.resize(i + 1);
  fields[i] = integer_field ? fmt::format("{}", static_cast<long long>(std::llround(value))) : field_text(value);
  std::string out = fields[0];
  for (std::size_t k = 1; k < fields.size(); ++k) {
    if (k > 1 && (k - 1) % 8 == 0) out += "\n+";
    out += "," + fields[k];
  }
  bulk::ReadResult r = bulk::read_deck_text("(study override)", out + "\n", ".");
  const std::vector<T>& back = bulk::table<T>(r.deck.bulk);
  if (r.diagnostics.has_errors() || back.size() != 1) {
    std::string why;
    for (const bulk::Diagnostic& d : r.diagnostics.diagnostics())
      if (d.severity == bulk::Severity::Error) why = d.message;
    return fmt::format("{}: the value {} is not accepted ({})", what, fields[i], why.empty() ? "the card did not read back" : why);
  }
  const bulk::CardOrigin origin = card.origin;
  card = back.front();
  card.origin = origin;
  return {};
}

template <class T>
std::string override_card(bulk::Deck& deck, const Parameter& p, double value, bool& matched) {
  if constexpr (!requires { T::card_name; }) {
    return {};
  } else {
  if (std::string_view(T::card_name) != p.card) return {};
  matched = true;
  const std::vector<T*> cards = find_cards<T>(deck, p.id);
  const std::string what = fmt::format("parameter {} ({})", p.name, p.address());
  if (cards.empty()) return fmt::format("{}: the deck has no {} with id {}", what, p.card, p.id);
  for (T* c : cards) {
    if (p.field_number) {
      // A real first; an integral value the card refuses as a real is retried as an integer
      // (ids, flags, counts).
      if (std::string e = set_field_number(*c, *p.field_number, value, false, what); !e.empty()) {
        if (value != std::round(value)) return e;
        if (std::string e2 = set_field_number(*c, *p.field_number, value, true, what); !e2.empty()) return e;
      }
      continue;
    }
    if constexpr (requires { named_field(*c, p.field); }) {
      double* f = named_field(*c, p.field);
      if (!f)
        return fmt::format("{}: {} has no field {} (by name: {}; other fields by number, field = n)", what, p.card,
                           p.field, named_fields_of(p.card));
      *f = value;
    } else {
      return fmt::format("{}: fields of {} are addressed by number only (field = n)", what, p.card);
    }
  }
  return {};
  }
}

std::string override_param(bulk::Deck& deck, const Parameter& p, double value) {
  bool found = false;
  for (bulk::Param& q : deck.bulk.params)
    if (q.name == p.param) {
      q.value1 = field_text(value);
      found = true;
    }
  if (!found) {
    bulk::Param q;
    q.name = p.param;
    q.value1 = field_text(value);
    deck.bulk.params.push_back(q);
  }
  return {};
}

std::string override_speed(bulk::Deck& deck, const Parameter& p, double value) {
  if (!(value > 0)) return fmt::format("parameter {} (SPEED): {} {} is not a speed > 0", p.name, value, p.speed_unit);
  bool found = false;
  auto set = [&](bulk::Subcase& s) {
    for (bulk::CaseCommand& c : s.commands)
      if (c.name == "SPEED" && c.options.empty()) {
        c.value = fmt::format("{:.17g} KMH", value * p.speed_scale);
        found = true;
      }
  };
  set(deck.case_control.global);
  for (bulk::Subcase& s : deck.case_control.subcases) set(s);
  if (!found)
    return fmt::format("parameter {} (SPEED): the base deck has no case-control SPEED = v command to vary", p.name);
  return {};
}

}  // namespace

std::string apply_override(bulk::Deck& deck, const Parameter& p, double value) {
  if (!std::isfinite(value)) return fmt::format("parameter {} ({}): the value is not finite", p.name, p.address());
  if (p.kind == studies::ParameterKind::Param) return override_param(deck, p, value);
  if (p.kind == studies::ParameterKind::Speed) return override_speed(deck, p, value);
  bool matched = false;
  std::string error;
#define CVM_OVERRIDE_TABLE(Type, member) \
  if (!matched) error = override_card<bulk::Type>(deck, p, value, matched);
  CVM_ALL_CARD_TABLES(CVM_OVERRIDE_TABLE)
#undef CVM_OVERRIDE_TABLE
  if (!matched) return fmt::format("parameter {} ({}): {} is not a card cvm reads", p.name, p.address(), p.card);
  return error;
}

}  // namespace cvm::app
