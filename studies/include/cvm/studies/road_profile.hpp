#pragma once
// Road profile synthesis by harmonic superposition with seeded random phases, and the Welch PSD
// estimator that checks it (road_iso8608.md "Harmonic synthesis", PHYSICS.md (16),
// docs/road_comfort.md).
#include <complex>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace cvm::studies {

// A measured spatial displacement PSD G_d(n): n in cycles/m (strictly increasing, > 0), G_d in
// m^3 (> 0). Interpolated linearly in log n - log G_d (road spectra are power laws); outside the
// table the PSD is undefined (synthesis bands must lie inside it).
struct SpatialPsdTable {
  std::vector<double> spatial_frequency;
  std::vector<double> psd;
  void validate() const;  // std::invalid_argument naming the row
  double at(double spatial_frequency) const;
};
// Reads a CSV "spatial_frequency_cpm,psd_m3" (a non-numeric first line is a header; '#' lines
// are comments); std::runtime_error naming file:line for a bad row.
SpatialPsdTable read_spatial_psd_csv(const std::string& path);

enum class HarmonicSpacing {
  Periodic,     // Omega_m on the grid m / L of the profile length: the sum is L-periodic and is
                // evaluated exactly by one inverse FFT; the sample variance is exactly sum S_m^2/2
  Logarithmic,  // `harmonics` geometric bins over the band (fewer terms for long profiles);
                // summed directly
};

struct ProfileOptions {
  double length = 1000.0;  // m; the samples are x_k = k dx, k = 0 .. round(L/dx) - 1
  double dx = 0.05;        // m
  double n_min = 0.011;    // cycles/m: the spatial band, ISO 8608's 0.011-2.83 cycles/m by default
  double n_max = 2.83;
  HarmonicSpacing spacing = HarmonicSpacing::Periodic;
  std::size_t harmonics = 2000;  // for Logarithmic
  std::uint64_t seed = 1;
  // Second (right) track: coherence c(n) in [0, 1] between the tracks (real part of the cross
  // PSD over the PSD); empty = a single track. c = 1 identical tracks, c = 0 uncorrelated.
  std::function<double(double)> coherence;
};

struct RoadProfile {
  std::vector<double> x, z, z_right;  // m; z_right empty for a single track
  std::vector<double> n, amplitude;   // the harmonics: n_m (cycles/m) and S_m (m)
  std::vector<double> phase, phase_right;  // theta_m (rad) of the tracks
  double variance() const;            // sum S_m^2 / 2, the variance of the harmonic sum
};

// h(x) = sum S_m sin(Omega_m x + theta_m), Omega_m = 2 pi n_m, S_m = sqrt(2 G(Omega_m) dOmega)
// = sqrt(2 G_d(n_m) dn_m) (the angular and the cycles/m forms carry the same variance per band).
// theta_m = 2 pi u_m with u_m = (r >> 11) 2^-53 from std::mt19937_64(seed): uniform on [0, 1),
// portable (the standard fixes mt19937_64's output; std::uniform_real_distribution is not
// reproducible across library implementations). The right track is the left track's harmonics
// with the phases theta_m + s_m arccos c(n_m), s_m = +-1 from the same generator: each harmonic
// keeps its amplitude (the right track has the same PSD) and the cross PSD is c G_d.
// std::invalid_argument for a bad option (naming it).
RoadProfile synthesise_profile(const std::function<double(double)>& spatial_psd, const ProfileOptions& options);

struct WelchEstimate {
  std::vector<double> frequency;  // k / (N d), k = 0 .. N/2, in 1/unit of the spacing d
  std::vector<double> psd;        // one-sided auto PSD of the first signal
  std::vector<std::complex<double>> cross;  // one-sided cross PSD conj(X1) X2 (empty without y2)
  std::vector<double> psd2;       // one-sided auto PSD of the second signal (empty without y2)
  std::size_t segments = 0;
};
// Welch's averaged modified periodogram: segments of N samples (N >= 8, <= the signal length),
// each starting N/2 after the previous (50 % overlap), mean removed, Hann window
// w_j = 0.5 - 0.5 cos(2 pi j / N). Normalisation: P_k = c_k |X_k|^2 d / sum_j w_j^2 averaged over
// the segments, c_k = 2 except at k = 0 and k = N/2 (c = 1), so that sum_k P_k / (N d) is the
// mean-square of the windowed signal (Parseval): a one-sided density in unit^2 per (1/unit of d).
WelchEstimate welch_psd(std::span<const double> y, double spacing, std::size_t segment_length,
                        std::span<const double> y2 = {});

}  // namespace cvm::studies
