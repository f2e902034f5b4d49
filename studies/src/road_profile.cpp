#include "cvm/studies/road_profile.hpp"

#include <unsupported/Eigen/FFT>

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace cvm::studies {

namespace {

// u in [0, 1) from the top 53 bits: a portable uniform variate (see the header).
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void check_options(const ProfileOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(fmt::format("{} must be > 0 (got {:g})", name, v));
  };
  positive(o.length, "length");
  positive(o.dx, "dx");
  positive(o.n_min, "n_min");
  positive(o.n_max, "n_max");
  if (!(o.n_max > o.n_min)) throw std::invalid_argument("n_max must exceed n_min");
  if (o.length < 2.0 * o.dx) throw std::invalid_argument("length must be at least two samples (2 dx)");
  if (o.n_max > 0.5 / o.dx)
    throw std::invalid_argument(fmt::format("n_max {:g} cycles/m is above the Nyquist 1/(2 dx) = {:g} cycles/m", o.n_max, 0.5 / o.dx));
  if (o.spacing == HarmonicSpacing::Periodic && o.n_max - o.n_min < 1.0 / o.length)
    throw std::invalid_argument("the band n_min..n_max is narrower than 1/length: no periodic harmonic in it");
  if (o.spacing == HarmonicSpacing::Logarithmic && o.harmonics == 0) throw std::invalid_argument("harmonics must be >= 1");
}

// The harmonics n_m, S_m of the band.
void place_harmonics(const std::function<double(double)>& psd, const ProfileOptions& o, std::size_t samples,
                     RoadProfile& p) {
  if (o.spacing == HarmonicSpacing::Periodic) {
    const double period = static_cast<double>(samples) * o.dx, dn = 1.0 / period;
    // m / period inside [n_min, n_max], below the Nyquist bin (a Nyquist sine samples to zero).
    for (auto m = static_cast<std::size_t>(std::ceil(o.n_min * period)); static_cast<double>(m) * dn <= o.n_max && 2 * m < samples; ++m) {
      if (m == 0) continue;
      const double n = static_cast<double>(m) * dn;
      p.n.push_back(n);
      p.amplitude.push_back(std::sqrt(2.0 * psd(n) * dn));
    }
    return;
  }
  const double ratio = std::pow(o.n_max / o.n_min, 1.0 / static_cast<double>(o.harmonics));
  for (std::size_t m = 0; m < o.harmonics; ++m) {
    const double lo = o.n_min * std::pow(ratio, static_cast<double>(m)), hi = lo * ratio;
    const double n = std::sqrt(lo * hi);  // the bin's geometric centre
    p.n.push_back(n);
    p.amplitude.push_back(std::sqrt(2.0 * psd(n) * (hi - lo)));
  }
}

// z_k = sum_m S_m sin(2 pi n_m x_k + phi_m).
std::vector<double> evaluate(const RoadProfile& p, const std::vector<double>& phase, std::size_t samples, double dx,
                             bool periodic) {
  std::vector<double> z(samples, 0.0);
  if (periodic) {
    // n_m = m / (N dx): the sum is Im of the inverse DFT of S_m e^{i phi_m} placed at bin m.
    std::vector<std::complex<double>> spectrum(samples, 0.0);
    const double period = static_cast<double>(samples) * dx;
    for (std::size_t i = 0; i < p.n.size(); ++i) {
      const auto m = static_cast<std::size_t>(std::llround(p.n[i] * period));
      spectrum[m] = std::polar(p.amplitude[i], phase[i]);
    }
    std::vector<std::complex<double>> field;
    Eigen::FFT<double> fft;
    fft.inv(field, spectrum);  // Eigen's inverse includes 1/N
    for (std::size_t k = 0; k < samples; ++k) z[k] = field[k].imag() * static_cast<double>(samples);
    return z;
  }
  for (std::size_t i = 0; i < p.n.size(); ++i) {
    // The harmonic by rotation e^{i 2 pi n dx} per sample, renormalised to keep |r| = 1.
    const std::complex<double> step = std::polar(1.0, 2.0 * std::numbers::pi * p.n[i] * dx);
    std::complex<double> r = std::polar(1.0, phase[i]);
    for (std::size_t k = 0; k < samples; ++k) {
      z[k] += p.amplitude[i] * r.imag();
      r *= step;
      if ((k & 1023) == 1023) r /= std::abs(r);
    }
  }
  return z;
}

}  // namespace

double RoadProfile::variance() const {
  double v = 0.0;
  for (double s : amplitude) v += 0.5 * s * s;
  return v;
}

RoadProfile synthesise_profile(const std::function<double(double)>& psd, const ProfileOptions& o) {
  check_options(o);
  const auto samples = static_cast<std::size_t>(std::llround(o.length / o.dx));
  RoadProfile p;
  place_harmonics(psd, o, samples, p);
  for (std::size_t i = 0; i < p.n.size(); ++i)
    if (!(p.amplitude[i] >= 0.0) || !std::isfinite(p.amplitude[i]))
      throw std::invalid_argument(fmt::format("road PSD is not finite and >= 0 at n = {:g} cycles/m", p.n[i]));
  std::mt19937_64 rng(o.seed);
  std::vector<double> phase(p.n.size());
  for (double& t : phase) t = 2.0 * std::numbers::pi * unit_uniform(rng);
  const bool periodic = o.spacing == HarmonicSpacing::Periodic;
  p.x.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) p.x[k] = static_cast<double>(k) * o.dx;
  p.z = evaluate(p, phase, samples, o.dx, periodic);
  p.phase = phase;
  if (o.coherence) {
    std::vector<double> right(p.n.size());
    for (std::size_t i = 0; i < p.n.size(); ++i) {
      const double c = o.coherence(p.n[i]);
      if (!(c >= 0.0 && c <= 1.0)) throw std::invalid_argument(fmt::format("coherence {:g} at n = {:g} cycles/m is outside [0, 1]", c, p.n[i]));
      const double sign = unit_uniform(rng) < 0.5 ? -1.0 : 1.0;
      right[i] = phase[i] + sign * std::acos(c);
    }
    p.z_right = evaluate(p, right, samples, o.dx, periodic);
    p.phase_right = right;
  }
  return p;
}

}  // namespace cvm::studies
