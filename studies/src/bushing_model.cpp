// Kelvin-Voigt + Maxwell complex stiffness and its parameter derivatives (bushing_model.hpp).
#include "cvm/studies/bushing_model.hpp"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>

namespace cvm::studies {

namespace {

void check_size(const BushingModel& m, const std::vector<double>& p) {
  if (p.size() != m.parameter_count())
    throw std::invalid_argument(
        fmt::format("{} has {} parameters, {} given", m.name(), m.parameter_count(), p.size()));
}

}  // namespace

std::string BushingModel::name() const {
  return maxwell_branches == 0 ? "kv" : fmt::format("kv+maxwell:{}", maxwell_branches);
}

BushingModel parse_bushing_model(const std::string& text) {
  if (text == "kv") return {};
  const std::string prefix = "kv+maxwell:";
  int n = 0;
  if (text.rfind(prefix, 0) == 0) {
    const char* first = text.data() + prefix.size();
    const char* last = text.data() + text.size();
    const auto [end, ec] = std::from_chars(first, last, n);
    if (ec == std::errc() && end == last && n >= 1 && n <= 8) return {n};
  }
  throw std::invalid_argument(
      fmt::format("unknown bushing model '{}': expected kv or kv+maxwell:N with N = 1..8", text));
}

std::complex<double> bushing_stiffness(const BushingModel& model, const std::vector<double>& p,
                                       double omega) {
  check_size(model, p);
  const std::complex<double> iw(0.0, omega);
  std::complex<double> k = p[0] + iw * p[1];
  for (int b = 0; b < model.maxwell_branches; ++b) {
    const double kb = p[2 + 2 * b], cb = p[3 + 2 * b];
    k += kb * iw * cb / (kb + iw * cb);
  }
  return k;
}

std::vector<std::complex<double>> bushing_stiffness_gradient(const BushingModel& model,
                                                             const std::vector<double>& p,
                                                             double omega) {
  check_size(model, p);
  const std::complex<double> iw(0.0, omega);
  std::vector<std::complex<double>> d(p.size());
  d[0] = 1.0;
  d[1] = iw;
  for (int b = 0; b < model.maxwell_branches; ++b) {
    const double kb = p[2 + 2 * b], cb = p[3 + 2 * b];
    const std::complex<double> den = (kb + iw * cb) * (kb + iw * cb);
    d[2 + 2 * b] = (iw * cb) * (iw * cb) / den;
    d[3 + 2 * b] = iw * kb * kb / den;
  }
  return d;
}

}  // namespace cvm::studies
