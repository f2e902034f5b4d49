#include "cvm/studies/iso2631.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cvm::studies {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ISO 2631-1:1997 Table A.2 (f in Hz). Band limiting is 0.4-100 Hz for all the weightings
// here; W_k's step (f5, f6) lifts the 4-8 Hz region where the seated body's vertical
// resonance makes it most sensitive.
constexpr WeightingParameters kWk{0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91};
constexpr WeightingParameters kWd{0.4, 100.0, 2.0, 2.0, 0.63, kInf, 1.0, kInf, 1.0};
constexpr WeightingParameters kWc{0.4, 100.0, 8.0, 8.0, 0.63, kInf, 1.0, kInf, 1.0};
constexpr WeightingParameters kWe{0.4, 100.0, 1.0, 1.0, 0.63, kInf, 1.0, kInf, 1.0};
constexpr WeightingParameters kWj{0.4, 100.0, kInf, kInf, 1.0, 3.75, 0.91, 5.32, 0.91};

// 1 + p/(Q w) + (p/w)^2, the quadratic of the Annex A stages; 1 for an infinite corner.
std::complex<double> quadratic(std::complex<double> p, double f, double q) {
  if (std::isinf(f)) return 1.0;
  const double w = 2.0 * std::numbers::pi * f;
  return 1.0 + p / (q * w) + (p / w) * (p / w);
}

void check_table(std::span<const double> f, std::span<const double> s) {
  if (f.size() != s.size()) throw std::invalid_argument("PSD table: frequency and PSD columns differ in length");
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!(f[i] >= 0.0) || !std::isfinite(f[i]))
      throw std::invalid_argument("PSD table: frequency " + std::to_string(f[i]) + " at row " + std::to_string(i + 1) + " is not >= 0");
    if (i > 0 && !(f[i] > f[i - 1]))
      throw std::invalid_argument("PSD table: frequencies not strictly increasing at row " + std::to_string(i + 1));
    if (!(s[i] >= 0.0) || !std::isfinite(s[i]))
      throw std::invalid_argument("PSD table: PSD " + std::to_string(s[i]) + " at row " + std::to_string(i + 1) + " is not >= 0");
  }
}

}  // namespace

const WeightingParameters& weighting_parameters(Weighting w) {
  switch (w) {
    case Weighting::Wk: return kWk;
    case Weighting::Wd: return kWd;
    case Weighting::Wc: return kWc;
    case Weighting::We: return kWe;
    case Weighting::Wj: return kWj;
  }
  return kWk;
}

std::complex<double> weighting_response(Weighting w, double frequency_hz) {
  const WeightingParameters& a = weighting_parameters(w);
  const std::complex<double> p(0.0, 2.0 * std::numbers::pi * frequency_hz);
  if (frequency_hz == 0.0) return 0.0;  // the high pass H_h has a double zero at p = 0
  const double q = 1.0 / std::numbers::sqrt2;
  const double w1 = 2.0 * std::numbers::pi * a.f1;
  // H_h = 1 / (1 + w1/(Q p) + (w1/p)^2), H_l = 1 / (1 + p/(Q w2) + (p/w2)^2)   (Annex A.2.1)
  const std::complex<double> hh = 1.0 / (1.0 + w1 / (q * p) + (w1 / p) * (w1 / p));
  const std::complex<double> hl = 1.0 / quadratic(p, a.f2, q);
  // H_t = (1 + p/w3) / (1 + p/(Q4 w4) + (p/w4)^2)   (A.2.2)
  const std::complex<double> num_t = std::isinf(a.f3) ? 1.0 : 1.0 + p / (2.0 * std::numbers::pi * a.f3);
  const std::complex<double> ht = num_t / quadratic(p, a.f4, a.q4);
  // H_s = (1 + p/(Q5 w5) + (p/w5)^2) / (1 + p/(Q6 w6) + (p/w6)^2) (w5/w6)^2   (A.2.3)
  std::complex<double> hs = 1.0;
  if (!std::isinf(a.f5)) hs = quadratic(p, a.f5, a.q5) / quadratic(p, a.f6, a.q6) * (a.f5 / a.f6) * (a.f5 / a.f6);
  return hh * hl * ht * hs;
}

double weighting_magnitude(Weighting w, double frequency_hz) { return std::abs(weighting_response(w, frequency_hz)); }

std::optional<Weighting> weighting_from_name(std::string_view name) {
  std::string s;
  for (char c : name) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s.size() == 2 && s[0] == 'w') s.erase(0, 1);
  if (s == "k") return Weighting::Wk;
  if (s == "d") return Weighting::Wd;
  if (s == "c") return Weighting::Wc;
  if (s == "e") return Weighting::We;
  if (s == "j") return Weighting::Wj;
  return std::nullopt;
}

std::string_view weighting_name(Weighting w) {
  switch (w) {
    case Weighting::Wk: return "Wk";
    case Weighting::Wd: return "Wd";
    case Weighting::Wc: return "Wc";
    case Weighting::We: return "We";
    case Weighting::Wj: return "Wj";
  }
  return "Wk";
}

std::optional<Weighting> seat_weighting(int component) {
  if (component == 1 || component == 2) return Weighting::Wd;
  if (component == 3) return Weighting::Wk;
  return std::nullopt;
}

double psd_rms(std::span<const double> f, std::span<const double> s) {
  check_table(f, s);
  double sum = 0.0;
  for (std::size_t i = 1; i < f.size(); ++i) sum += 0.5 * (s[i] + s[i - 1]) * (f[i] - f[i - 1]);
  return std::sqrt(sum);
}

double weighted_rms(Weighting w, std::span<const double> f, std::span<const double> s) {
  check_table(f, s);
  double sum = 0.0, prev = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double m = weighting_magnitude(w, f[i]);
    const double cur = m * m * s[i];
    if (i > 0) sum += 0.5 * (cur + prev) * (f[i] - f[i - 1]);
    prev = cur;
  }
  return std::sqrt(sum);
}

}  // namespace cvm::studies
