#include "cvm/studies/study_spec.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

namespace cvm::studies {

namespace {

std::string where_of(const toml::node& n, const std::filesystem::path& file) {
  const toml::source_region& s = n.source();
  return s.begin.line > 0 ? fmt::format("{}:{}", file.string(), s.begin.line) : file.string();
}

/// One TOML table with the study file's name for messages.
class Section {
 public:
  Section(const toml::table& t, std::string prefix, const std::filesystem::path& file)
      : t_(t), prefix_(std::move(prefix)), file_(file) {}
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    const toml::node* n = t_.get(key);
    throw StudyError(fmt::format("{}: {}{}: {}", where_of(n ? *n : static_cast<const toml::node&>(t_), file_),
                                 prefix_, key, message));
  }
  bool has(const std::string& key) const { return t_.contains(key); }
  std::string where() const { return where_of(t_, file_); }
  std::optional<std::string> text(const std::string& key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(key, "must be a string");
    return *n->value<std::string>();
  }
  std::string required_text(const std::string& key) const {
    std::optional<std::string> s = text(key);
    if (!s || s->empty()) fail(key, "missing (required)");
    return *s;
  }
  static std::optional<double> number_of(const toml::node& n) {
    if (auto i = n.value_exact<int64_t>()) return static_cast<double>(*i);
    if (auto d = n.value_exact<double>()) return *d;
    return std::nullopt;
  }
  std::optional<double> number(const std::string& key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    const std::optional<double> v = number_of(*n);
    if (!v || !std::isfinite(*v)) fail(key, "must be a finite number");
    return v;
  }
  std::optional<std::int64_t> integer(const std::string& key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (auto i = n->value_exact<int64_t>()) return *i;
    fail(key, "must be an integer");
  }
  std::vector<double> numbers(const std::string& key) const {
    const toml::node* n = t_.get(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) fail(key, "must be an array of numbers");
    std::vector<double> out;
    for (const toml::node& e : *a) {
      const std::optional<double> v = number_of(e);
      if (!v || !std::isfinite(*v)) fail(key, "must be an array of finite numbers");
      out.push_back(*v);
    }
    return out;
  }
  const toml::table& table() const { return t_; }

 private:
  const toml::table& t_;
  std::string prefix_;
  const std::filesystem::path& file_;
};

/// Column names: letters, digits, '_' and '-' (CSV header, HDF5 dataset names), not the
/// table's own columns.
void check_column_name(const Section& s, const std::string& name) {
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      s.fail("name", fmt::format("'{}': use letters, digits, '_' and '-' only (it names a table column)", name));
  for (const char* reserved : {"index", "status", "error", "INDEX", "STATUS", "ERROR", "SECONDS"})
    if (name == reserved) s.fail("name", fmt::format("'{}' is a column of the table itself", name));
}

std::filesystem::path resolve(const std::filesystem::path& file, const std::string& p) {
  const std::filesystem::path path(p);
  if (path.is_absolute()) return path;
  const std::filesystem::path dir = file.parent_path();
  return dir.empty() ? path : dir / path;
}

Parameter read_parameter(const Section& s) {
  Parameter p;
  p.where = s.where();
  p.name = s.required_text("name");
  check_column_name(s, p.name);
  const bool card = s.has("card"), speed = s.has("speed");
  if (card == speed) s.fail(card ? "speed" : "card", "give either card (with id and field, or PARAM with name) or speed");
  if (speed) {
    p.kind = ParameterKind::Speed;
    p.speed_unit = *s.text("speed");
    if (p.speed_unit == "km/h") p.speed_scale = 1.0;
    else if (p.speed_unit == "m/s") p.speed_scale = 3.6;
    else s.fail("speed", fmt::format("'{}': the unit must be \"km/h\" or \"m/s\"", p.speed_unit));
  } else {
    p.card = s.required_text("card");
    for (char& c : p.card) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (p.card == "PARAM") {
      p.kind = ParameterKind::Param;
      // `name` is the study column; the PARAM's own name is `param` (or the column name).
      p.param = s.text("param").value_or(p.name);
      for (char& c : p.param) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    } else {
      const std::optional<std::int64_t> id = s.integer("id");
      if (!id || *id <= 0) s.fail("id", "missing or not a positive card id");
      p.id = static_cast<int>(*id);
      const toml::node* f = s.table().get("field");
      if (!f) s.fail("field", "missing (a field name such as \"K3\" or a field number)");
      if (auto n = f->value_exact<int64_t>()) {
        if (*n < 2 || *n > 200) s.fail("field", fmt::format("field number {} is outside 2..200", *n));
        p.field_number = static_cast<int>(*n);
      } else if (f->is_string()) {
        p.field = *f->value<std::string>();
        for (char& c : p.field) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      } else {
        s.fail("field", "must be a field name (string) or a field number (integer)");
      }
    }
  }
  p.values = s.numbers("values");
  p.lower = s.number("lower");
  p.upper = s.number("upper");
  if (const auto l = s.integer("levels")) p.levels = static_cast<int>(*l);
  if (p.values.empty() && !(p.lower && p.upper)) s.fail("values", "give values = [...] or lower and upper");
  if (p.lower && p.upper && !(*p.lower < *p.upper)) s.fail("upper", "must be greater than lower");
  if (s.has("values") && p.values.empty()) s.fail("values", "is empty");
  return p;
}

Response read_response(const Section& s) {
  Response r;
  r.where = s.where();
  r.name = s.required_text("name");
  check_column_name(s, r.name);
  const std::string type = s.required_text("type");
  if (type == "frf_peak") r.kind = ResponseKind::FrfPeak;
  else if (type == "frf_rms") r.kind = ResponseKind::FrfRms;
  else if (type == "mode_frequency") r.kind = ResponseKind::ModeFrequency;
  else if (type == "mode_damping") r.kind = ResponseKind::ModeDamping;
  else if (type == "min_damping") r.kind = ResponseKind::MinDamping;
  else if (type == "static_deflection") r.kind = ResponseKind::StaticDeflection;
  else if (type == "road_rms") r.kind = ResponseKind::RoadRms;
  else if (type == "road_weighted_rms") r.kind = ResponseKind::RoadWeightedRms;
  else s.fail("type", fmt::format("'{}' is not frf_peak, frf_rms, mode_frequency, mode_damping, min_damping, "
                                  "static_deflection, road_rms or road_weighted_rms", type));
  const bool frf = r.kind == ResponseKind::FrfPeak || r.kind == ResponseKind::FrfRms;
  const bool road = r.kind == ResponseKind::RoadRms || r.kind == ResponseKind::RoadWeightedRms;
  if (frf || road || r.kind == ResponseKind::StaticDeflection) {
    const auto g = s.integer("grid");
    if (!g || *g <= 0) s.fail("grid", "missing or not a positive grid id");
    r.grid = static_cast<int>(*g);
    const auto c = s.integer("component");
    if (!c || *c < 0 || *c > 6) s.fail("component", "missing or not 0-6");
    r.component = static_cast<int>(*c);
  }
  if (frf || road) {
    const std::string q = s.text("quantity").value_or("acceleration");
    if (q == "acceleration") r.quantity = FrfQuantity::Acceleration;
    else if (q == "velocity") r.quantity = FrfQuantity::Velocity;
    else if (q == "displacement") r.quantity = FrfQuantity::Displacement;
    else s.fail("quantity", fmt::format("'{}' is not acceleration, velocity or displacement", q));
  }
  if (frf) {
    const std::vector<double> band = s.numbers("band");
    if (band.size() != 2 || !(band[0] >= 0 && band[0] < band[1])) s.fail("band", "must be [f1, f2] Hz with 0 <= f1 < f2");
    r.f1 = band[0];
    r.f2 = band[1];
  }
  if (r.kind == ResponseKind::RoadWeightedRms && (r.component < 1 || r.component > 3))
    s.fail("component", "a weighted road RMS needs a translation 1-3 (ISO 2631-1 seat axes: 1, 2 W_d, 3 W_k)");
  if (r.kind == ResponseKind::ModeFrequency || r.kind == ResponseKind::ModeDamping) {
    const std::optional<double> near = s.number("near_hz");
    if (!near || !(*near > 0)) s.fail("near_hz", "missing or not > 0 (the tracked mode's frequency at the first variant)");
    r.near_hz = *near;
  }
  return r;
}

}  // namespace

std::string Parameter::address() const {
  switch (kind) {
    case ParameterKind::Param: return "PARAM " + param;
    case ParameterKind::Speed: return fmt::format("SPEED ({})", speed_unit);
    case ParameterKind::CardField: break;
  }
  return field_number ? fmt::format("{} {} field {}", card, id, *field_number) : fmt::format("{} {} {}", card, id, field);
}

StudySpec parse_study(const std::string& text, const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw StudyError(fmt::format("{}:{}:{}: TOML syntax error: {}", file.string(), e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  StudySpec spec;
  spec.file = file;
  const toml::table* study = root["study"].as_table();
  if (!study) throw StudyError(fmt::format("{}: [study]: missing (with name and base)", file.string()));
  const Section st(*study, "study.", file);
  spec.name = st.required_text("name");
  for (char c : spec.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      st.fail("name", "use letters, digits, '_' and '-' only (it names the output files)");
  spec.base = resolve(file, st.required_text("base"));
  if (const toml::table* out = root["output"].as_table()) {
    const Section o(*out, "output.", file);
    if (auto d = o.text("dir")) spec.out = resolve(file, *d);
  }
  const toml::array* params = root["parameter"].as_array();
  if (!params || params->empty()) throw StudyError(fmt::format("{}: [[parameter]]: at least one is needed", file.string()));
  for (std::size_t i = 0; i < params->size(); ++i) {
    const toml::table* t = (*params)[i].as_table();
    if (!t) throw StudyError(fmt::format("{}: parameter {}: must be a table", file.string(), i + 1));
    spec.parameters.push_back(read_parameter(Section(*t, fmt::format("parameter[{}].", i + 1), file)));
    for (std::size_t j = 0; j < i; ++j)
      if (spec.parameters[j].name == spec.parameters[i].name)
        Section(*t, fmt::format("parameter[{}].", i + 1), file).fail("name", "repeats an earlier parameter's name");
  }
  if (const toml::table* s = root["sampling"].as_table()) {
    const Section sa(*s, "sampling.", file);
    const std::string m = sa.text("method").value_or("grid");
    if (m == "list") spec.sampling.method = SamplingMethod::List;
    else if (m == "grid") spec.sampling.method = SamplingMethod::Grid;
    else if (m == "lhs") spec.sampling.method = SamplingMethod::Lhs;
    else sa.fail("method", fmt::format("'{}' is not list, grid or lhs", m));
    if (auto n = sa.integer("samples")) spec.sampling.samples = static_cast<int>(*n);
    if (auto n = sa.integer("seed")) spec.sampling.seed = static_cast<std::uint64_t>(*n);
    if (spec.sampling.method == SamplingMethod::Lhs && spec.sampling.samples <= 0)
      sa.fail("samples", "LHS needs samples > 0");
  }
  const toml::array* responses = root["response"].as_array();
  if (!responses || responses->empty()) throw StudyError(fmt::format("{}: [[response]]: at least one is needed", file.string()));
  for (std::size_t i = 0; i < responses->size(); ++i) {
    const toml::table* t = (*responses)[i].as_table();
    if (!t) throw StudyError(fmt::format("{}: response {}: must be a table", file.string(), i + 1));
    const Section section(*t, fmt::format("response[{}].", i + 1), file);
    spec.responses.push_back(read_response(section));
    for (const Parameter& p : spec.parameters)
      if (p.name == spec.responses.back().name) section.fail("name", "repeats a parameter's name");
    for (std::size_t j = 0; j < i; ++j)
      if (spec.responses[j].name == spec.responses[i].name) section.fail("name", "repeats an earlier response's name");
  }
  return spec;
}

StudySpec read_study(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw StudyError(fmt::format("{}: cannot open the study file", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study(text.str(), file);
}

}  // namespace cvm::studies
