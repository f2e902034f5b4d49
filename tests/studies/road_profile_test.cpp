// Harmonic road synthesis against the ISO 8608 class PSD it is built from (road_iso8608.md),
// through the Welch estimator; the exact variance sum S_m^2/2; the two-track coherence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "cvm/studies/road_profile.hpp"
#include "cvm/studies/road_psd.hpp"

namespace CVM_TEST_NS {

constexpr double kSpeed = 80.0 / 3.6;  // m/s

double class_b(double n) { return cvm::studies::road_spatial_psd(*cvm::studies::iso8608_class_mean('B'), n); }

// Ratio of the Welch estimate to the class PSD summed over the Welch bins of each one-third-
// octave band of temporal frequency f = n V (centres 10^(k/10) Hz, edges x 2^(+-1/6), clipped to
// lo..hi Hz). Summing over a band averages the estimate's scatter across its bins.
std::vector<std::pair<double, double>> band_ratios(const cvm::studies::WelchEstimate& e, double lo, double hi) {
  std::vector<std::pair<double, double>> out;
  for (int k = -3; k <= 15; ++k) {
    const double fc = std::pow(10.0, k / 10.0);
    const double a = std::max(lo, fc * std::pow(2.0, -1.0 / 6.0)), b = std::min(hi, fc * std::pow(2.0, 1.0 / 6.0));
    if (!(b > a)) continue;
    double est = 0.0, ref = 0.0;
    for (std::size_t i = 1; i < e.frequency.size(); ++i) {
      const double f = e.frequency[i] * kSpeed;
      if (f < a || f >= b) continue;
      est += e.psd[i];
      ref += class_b(e.frequency[i]);
    }
    if (ref > 0.0) out.emplace_back(fc, est / ref);
  }
  return out;
}

// h(x) = sum S_m sin(2 pi n_m x + theta_m) summed term by term.
double direct_sum(const cvm::studies::RoadProfile& p, const std::vector<double>& phase, double x) {
  double z = 0.0;
  for (std::size_t m = 0; m < p.n.size(); ++m) z += p.amplitude[m] * std::sin(2.0 * std::numbers::pi * p.n[m] * x + phase[m]);
  return z;
}

TEST(RoadProfile, WelchPsdOfTheSeededProfileIsWithinTenPercentOfClassBOver05To30HzAt80Kmh) {
  cvm::studies::ProfileOptions o;
  o.dx = 0.1;                  // Nyquist 5 cycles/m = 111 Hz at 80 km/h
  o.length = 262144 * o.dx;    // 26.2 km
  double worst = 0.0;
  // Three seeds, not one picked: each must pass.
  for (std::uint64_t seed : {1u, 2u, 20261215u}) {
    o.seed = seed;
    const cvm::studies::RoadProfile p = cvm::studies::synthesise_profile(class_b, o);
    // 16384-sample segments (1.64 km, bins of 6.1e-4 cycles/m = 0.0136 Hz): 31 segments; the
    // lowest band (0.5 Hz) spans 8 bins, 37 bin widths above the band's start.
    const cvm::studies::WelchEstimate e = cvm::studies::welch_psd(p.z, o.dx, 16384);
    EXPECT_EQ(e.segments, 31u);
    const auto ratios = band_ratios(e, 0.5, 30.0);
    ASSERT_EQ(ratios.size(), 19u);  // 0.5 .. 31.5 Hz band centres
    for (const auto& [fc, r] : ratios) {
      EXPECT_NEAR(r, 1.0, 0.10) << "band at " << fc << " Hz, seed " << seed;
      worst = std::max(worst, std::abs(r - 1.0));
    }
  }
  RecordProperty("worst_band_deviation", std::to_string(worst));
}

TEST(RoadProfile, SampleVarianceIsSumOfHalfSquaredAmplitudes) {
  cvm::studies::ProfileOptions o;
  o.length = 4096.0;
  o.dx = 0.125;
  o.seed = 7;
  const cvm::studies::RoadProfile p = cvm::studies::synthesise_profile(class_b, o);
  ASSERT_EQ(p.z.size(), 32768u);
  double mean = 0.0, var = 0.0;
  for (double z : p.z) mean += z;
  mean /= static_cast<double>(p.z.size());
  for (double z : p.z) var += (z - mean) * (z - mean);
  var /= static_cast<double>(p.z.size());
  // Over whole periods of every harmonic, the mean square of sum S_m sin(...) is sum S_m^2/2 (orthogonality).
  EXPECT_NEAR(var, p.variance(), 1e-9 * p.variance());
  EXPECT_NEAR(mean, 0.0, 1e-12);
  // The inverse-FFT evaluation is the harmonic sum itself.
  for (std::size_t k : {0u, 777u, 32767u}) EXPECT_NEAR(p.z[k], direct_sum(p, p.phase, p.x[k]), 1e-12);
  // The variance is the band integral of G_d: G_d(n0) n0^2 (1/n_min - 1/n_max) for w = 2, within
  // the midpoint-free grid's discretisation (harmonics at m / L from n_min up).
  const double gd = *cvm::studies::iso8608_class_mean('B'), n0 = 0.1;
  const double integral = gd * n0 * n0 * (1.0 / p.n.front() - 1.0 / p.n.back());
  EXPECT_NEAR(p.variance(), integral, 0.03 * integral);
  // The seed fixes the profile: a second run is identical, another seed is not.
  EXPECT_EQ(cvm::studies::synthesise_profile(class_b, o).z, p.z);
  o.seed = 8;
  EXPECT_NE(cvm::studies::synthesise_profile(class_b, o).z, p.z);
}

TEST(RoadProfile, LogarithmicSpacingCarriesTheSameVarianceByDirectSummation) {
  cvm::studies::ProfileOptions o;
  o.length = 2000.0;
  o.dx = 0.1;
  o.spacing = cvm::studies::HarmonicSpacing::Logarithmic;
  o.harmonics = 400;
  const cvm::studies::RoadProfile p = cvm::studies::synthesise_profile(class_b, o);
  ASSERT_EQ(p.n.size(), 400u);
  const double gd = *cvm::studies::iso8608_class_mean('B'), n0 = 0.1;
  const double integral = gd * n0 * n0 * (1.0 / o.n_min - 1.0 / o.n_max);
  EXPECT_NEAR(p.variance(), integral, 1e-3 * integral);  // geometric-centre rule on n^-2
  // Not periodic over L, so the sample variance is only near sum S_m^2/2: the lowest harmonics
  // (0.011 cycles/m, 22 cycles over 2 km) dominate it.
  double var = 0.0, mean = 0.0;
  for (double z : p.z) mean += z;
  mean /= static_cast<double>(p.z.size());
  for (double z : p.z) var += (z - mean) * (z - mean);
  var /= static_cast<double>(p.z.size());
  EXPECT_NEAR(var, p.variance(), 0.25 * p.variance());
  for (std::size_t k : {0u, 12345u, 19999u}) EXPECT_NEAR(p.z[k], direct_sum(p, p.phase, p.x[k]), 1e-9 * std::sqrt(var));
}

TEST(RoadProfile, SecondTrackHasTheCoherenceAskedFor) {
  cvm::studies::ProfileOptions o;
  o.dx = 0.1;
  o.length = 65536 * o.dx;
  o.coherence = [](double) { return 0.6; };
  const cvm::studies::RoadProfile p = cvm::studies::synthesise_profile(class_b, o);
  ASSERT_EQ(p.z_right.size(), p.z.size());
  const cvm::studies::WelchEstimate e = cvm::studies::welch_psd(p.z, o.dx, 8192, p.z_right);
  // Over 0.05-1 cycles/m: the right track's PSD equals the left's (same amplitudes), and the
  // real part of the band-summed cross PSD over the PSD is the coherence c = 0.6.
  double cross = 0.0, left = 0.0, right = 0.0;
  for (std::size_t i = 0; i < e.frequency.size(); ++i) {
    if (e.frequency[i] < 0.05 || e.frequency[i] > 1.0) continue;
    cross += e.cross[i].real();
    left += e.psd[i];
    right += e.psd2[i];
  }
  EXPECT_NEAR(right / left, 1.0, 0.05);
  EXPECT_NEAR(cross / left, 0.6, 0.03);
  // c = 1: identical tracks; c = 0: uncorrelated.
  o.coherence = [](double) { return 1.0; };
  const cvm::studies::RoadProfile same = cvm::studies::synthesise_profile(class_b, o);
  for (std::size_t k = 0; k < same.z.size(); k += 997) EXPECT_NEAR(same.z_right[k], same.z[k], 1e-12);
  o.coherence = [](double) { return 1.5; };
  EXPECT_THROW(cvm::studies::synthesise_profile(class_b, o), std::invalid_argument);
}

TEST(RoadProfile, WelchNormalisationIsParsevalOnASine) {
  // A unit sine at a bin frequency: the PSD integral sum P_k df is its mean square 1/2.
  const std::size_t n = 4096;
  std::vector<double> y(n * 8);
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = std::sin(2.0 * std::numbers::pi * 64.0 * static_cast<double>(k) / n);
  const cvm::studies::WelchEstimate e = cvm::studies::welch_psd(y, 0.01, n);
  double power = 0.0;
  for (double v : e.psd) power += v / (static_cast<double>(n) * 0.01);
  EXPECT_NEAR(power, 0.5, 1e-9);
  EXPECT_EQ(e.segments, 15u);
  EXPECT_THROW(cvm::studies::welch_psd(y, 0.01, 4), std::invalid_argument);
  EXPECT_THROW(cvm::studies::welch_psd(y, 0.0, n), std::invalid_argument);
}

TEST(RoadProfile, PsdTableIsInterpolatedLogLogAndItsErrorsNameTheLine) {
  const auto dir = std::filesystem::temp_directory_path() / "cvm_road_profile_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "b.csv");
    f << "# class B\nspatial_frequency_cpm,psd_m3\n0.01,6.4e-3\n0.1,6.4e-5\n10,6.4e-9\n";
  }
  const cvm::studies::SpatialPsdTable t = cvm::studies::read_spatial_psd_csv((dir / "b.csv").string());
  EXPECT_NEAR(t.at(0.5), class_b(0.5), 1e-12 * class_b(0.5));  // a power law is exact in log-log
  EXPECT_THROW(t.at(20.0), std::invalid_argument);
  {
    std::ofstream f(dir / "bad.csv");
    f << "n,psd\n0.01,6.4e-3\n0.1,abc\n";
  }
  try {
    cvm::studies::read_spatial_psd_csv((dir / "bad.csv").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("bad.csv:3"), std::string::npos) << err.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace CVM_TEST_NS
