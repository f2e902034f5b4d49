#include <fmt/format.h>

#include <cmath>

#include "cvm/studies/study_table.hpp"

namespace cvm::studies {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::string number(double v) { return std::isnan(v) ? "nan" : fmt::format("{:.17g}", v); }

}  // namespace

std::string study_csv(const StudyTable& table) {
  std::string out = "index";
  for (const std::string& n : table.parameter_names) out.append(",").append(n);
  for (const std::string& n : table.response_names) out.append(",").append(n);
  out += ",status,error\n";
  for (const StudyRow& r : table.rows) {
    out += std::to_string(r.index);
    for (double v : r.parameters) out.append(",").append(number(v));
    for (double v : r.responses) out.append(",").append(number(v));
    if (r.ok) out.append(",ok,");
    else out.append(",failed,").append(quoted(r.error));
    out += "\n";
  }
  return out;
}

}  // namespace cvm::studies
