#include <unsupported/Eigen/FFT>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cvm/studies/road_profile.hpp"

namespace cvm::studies {

namespace {

// The DFT of one mean-removed, Hann-windowed segment.
std::vector<std::complex<double>> segment_spectrum(Eigen::FFT<double>& fft, std::span<const double> seg,
                                                   const std::vector<double>& window) {
  double mean = 0.0;
  for (double v : seg) mean += v;
  mean /= static_cast<double>(seg.size());
  std::vector<double> buf(seg.size());
  for (std::size_t j = 0; j < seg.size(); ++j) buf[j] = (seg[j] - mean) * window[j];
  std::vector<std::complex<double>> out;
  fft.fwd(out, buf);
  return out;
}

}  // namespace

WelchEstimate welch_psd(std::span<const double> y, double spacing, std::size_t n, std::span<const double> y2) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) throw std::invalid_argument("Welch PSD: sample spacing must be > 0");
  if (n < 8 || n > y.size())
    throw std::invalid_argument("Welch PSD: segment length " + std::to_string(n) + " must be >= 8 and <= the " +
                                std::to_string(y.size()) + " samples");
  if (!y2.empty() && y2.size() != y.size()) throw std::invalid_argument("Welch PSD: the two signals differ in length");
  std::vector<double> window(n);
  double w2 = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    window[j] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n));
    w2 += window[j] * window[j];
  }
  const std::size_t bins = n / 2 + 1;
  WelchEstimate e;
  e.psd.assign(bins, 0.0);
  if (!y2.empty()) {
    e.cross.assign(bins, 0.0);
    e.psd2.assign(bins, 0.0);
  }
  Eigen::FFT<double> fft;
  const std::size_t hop = n / 2;
  for (std::size_t start = 0; start + n <= y.size(); start += hop) {
    const auto x1 = segment_spectrum(fft, y.subspan(start, n), window);
    std::vector<std::complex<double>> x2;
    if (!y2.empty()) x2 = segment_spectrum(fft, y2.subspan(start, n), window);
    for (std::size_t k = 0; k < bins; ++k) {
      e.psd[k] += std::norm(x1[k]);
      if (!y2.empty()) {
        e.cross[k] += std::conj(x1[k]) * x2[k];
        e.psd2[k] += std::norm(x2[k]);
      }
    }
    ++e.segments;
  }
  e.frequency.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    const bool edge = k == 0 || (n % 2 == 0 && k == n / 2);
    const double scale = (edge ? 1.0 : 2.0) * spacing / (w2 * static_cast<double>(e.segments));
    e.frequency[k] = static_cast<double>(k) / (static_cast<double>(n) * spacing);
    e.psd[k] *= scale;
    if (!y2.empty()) {
      e.cross[k] *= scale;
      e.psd2[k] *= scale;
    }
  }
  return e;
}

}  // namespace cvm::studies
