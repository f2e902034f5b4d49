// The dynamic-stiffness table of `cvm fit` (bushing_fit.hpp, docs/fit.md): a CSV file with a
// header. Every error names file:line and the column.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>

#include "cvm/studies/bushing_fit.hpp"

namespace cvm::studies {

namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(
        std::string_view(line).substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

bool skipped(const std::string& line) {
  const std::string t = trim(line);
  return t.empty() || t[0] == '#';
}

struct Columns {
  std::size_t frequency, amplitude, stiffness, loss, weight;
  bool has_weight = false;
};

Columns find_columns(const std::vector<std::string>& header, const std::string& where,
                     const std::string& weight) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < header.size(); ++i) index.emplace(header[i], i);
  const auto column = [&](const std::string& name) {
    const auto it = index.find(name);
    if (it == index.end())
      throw TableError(fmt::format(
          "{}: missing column '{}' (the header needs frequency_hz, amplitude, stiffness, "
          "loss_angle_deg{})",
          where, name, weight.empty() ? "" : ", " + weight));
    return it->second;
  };
  Columns c{column("frequency_hz"), column("amplitude"), column("stiffness"),
            column("loss_angle_deg"), 0};
  if (!weight.empty()) {
    c.weight = column(weight);
    c.has_weight = true;
  }
  return c;
}

double number(const std::vector<std::string>& cells, std::size_t i, const std::string& name,
              const std::string& where) {
  const std::string& text = cells[i];
  double v = 0;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, v);
  if (text.empty() || ec != std::errc() || end != last || !std::isfinite(v))
    throw TableError(
        fmt::format("{}: column '{}': '{}' is not a finite number", where, name, text));
  return v;
}

}  // namespace

std::complex<double> StiffnessPoint::complex_stiffness() const {
  return std::polar(stiffness, loss_angle_deg * std::numbers::pi / 180.0);
}

std::vector<StiffnessPoint> read_stiffness_table(std::istream& in, const std::string& file_name,
                                                 const std::string& weight_column) {
  std::string line;
  int line_no = 0;
  std::optional<Columns> columns;
  std::size_t header_size = 0;
  std::vector<StiffnessPoint> rows;
  while (std::getline(in, line)) {
    ++line_no;
    // Spreadsheets often save CSV with a UTF-8 byte-order mark before the header.
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (skipped(line)) continue;
    const std::vector<std::string> cells = split_csv(line);
    const std::string where = fmt::format("{}:{}", file_name, line_no);
    if (!columns) {
      columns = find_columns(cells, where, weight_column);
      header_size = cells.size();
      continue;
    }
    if (cells.size() != header_size)
      throw TableError(
          fmt::format("{}: {} cells but the header has {}", where, cells.size(), header_size));
    StiffnessPoint p;
    p.line = line_no;
    p.frequency_hz = number(cells, columns->frequency, "frequency_hz", where);
    p.amplitude = number(cells, columns->amplitude, "amplitude", where);
    p.stiffness = number(cells, columns->stiffness, "stiffness", where);
    p.loss_angle_deg = number(cells, columns->loss, "loss_angle_deg", where);
    if (columns->has_weight) p.weight = number(cells, columns->weight, weight_column, where);
    if (p.frequency_hz <= 0)
      throw TableError(fmt::format("{}: column 'frequency_hz': {} must be > 0", where,
                                   cells[columns->frequency]));
    if (p.amplitude < 0)
      throw TableError(
          fmt::format("{}: column 'amplitude': {} must be >= 0", where, cells[columns->amplitude]));
    if (p.stiffness <= 0)
      throw TableError(fmt::format("{}: column 'stiffness': {} must be > 0 (|K*|)", where,
                                   cells[columns->stiffness]));
    if (!(p.loss_angle_deg > -90 && p.loss_angle_deg < 90))
      throw TableError(fmt::format("{}: column 'loss_angle_deg': {} must be in (-90, 90) degrees",
                                   where, cells[columns->loss]));
    if (p.weight < 0)
      throw TableError(fmt::format("{}: column '{}': {} must be >= 0", where, weight_column,
                                   cells[columns->weight]));
    rows.push_back(p);
  }
  if (!columns) throw TableError(fmt::format("{}: empty table (no header)", file_name));
  if (rows.empty()) throw TableError(fmt::format("{}: no data rows after the header", file_name));
  return rows;
}

std::vector<StiffnessPoint> read_stiffness_table_file(const std::string& path,
                                                      const std::string& weight_column) {
  std::ifstream in(path);
  if (!in) throw TableError(fmt::format("{}: cannot open the table", path));
  return read_stiffness_table(in, path, weight_column);
}

std::vector<std::vector<StiffnessPoint>> split_by_amplitude(
    const std::vector<StiffnessPoint>& rows) {
  std::map<double, std::vector<StiffnessPoint>> groups;
  for (const StiffnessPoint& p : rows) groups[p.amplitude].push_back(p);
  std::vector<std::vector<StiffnessPoint>> out;
  for (auto& [amplitude, group] : groups) out.push_back(std::move(group));
  return out;
}

}  // namespace cvm::studies
