// ISO 2631-1 frequency weightings against the standard's tabulated values, and the weighted RMS.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "cvm/studies/iso2631.hpp"

namespace CVM_TEST_NS {

// ISO 2631-1:1997 Table 3, "Principal frequency weightings in one-third octaves", weighting
// factors x 1000 at the NOMINAL one-third-octave centre frequencies 0.5..80 Hz, rounded by the
// standard to three significant figures (so a table entry carries up to 0.5/100 = 0.5 % of
// rounding where it is near 100, less elsewhere). The tabulated factors include the 0.4-100 Hz
// band limiting. The W_k column (0.418, 0.459, ... 0.132) is also transcribed in public ride-
// comfort scripts on GitHub; W_d at 10 Hz is 202 (a public transcription reads 0.201). The
// Annex A parameters used by the code are restated in the Larson Davis HVM200 Reference Manual,
// Table 3.1 ("source: ISO 8041"), manualshive.com/en/manual/larson-davis/hvm200/3698114?page=33.
constexpr std::array<double, 23> kNominalHz{0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3,
                                            8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0};
constexpr std::array<double, 23> kWk{418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054,
                                     1036, 988, 902, 768, 636, 513, 405, 314, 246, 186, 132};
constexpr std::array<double, 23> kWd{853, 944, 992, 1011, 1008, 968, 890, 776, 642, 512, 409, 323,
                                     253, 202, 161, 125, 100, 80.0, 63.2, 49.4, 38.8, 29.5, 21.1};

TEST(Iso2631, WkAndWdMatchTable3AtTheOneThirdOctaveCentresToOnePercent) {
  double worst = 0.0;
  for (std::size_t i = 0; i < kNominalHz.size(); ++i) {
    const double wk = 1000.0 * cvm::studies::weighting_magnitude(cvm::studies::Weighting::Wk, kNominalHz[i]);
    const double wd = 1000.0 * cvm::studies::weighting_magnitude(cvm::studies::Weighting::Wd, kNominalHz[i]);
    EXPECT_NEAR(wk, kWk[i], 0.01 * kWk[i]) << "W_k at " << kNominalHz[i] << " Hz";
    EXPECT_NEAR(wd, kWd[i], 0.01 * kWd[i]) << "W_d at " << kNominalHz[i] << " Hz";
    worst = std::max({worst, std::abs(wk / kWk[i] - 1.0), std::abs(wd / kWd[i] - 1.0)});
  }
  // The deviations are the table's 3-figure rounding (0.35 % at most here), far inside 1 %.
  EXPECT_LT(worst, 0.004);
}

TEST(Iso2631, StagesBehaveAsAnnexADescribes) {
  using cvm::studies::Weighting;
  // High frequencies: H_t ~ w4^2/(w3 p) and H_l roll off, so W_k falls (here by > 10x per decade above 100 Hz).
  EXPECT_LT(cvm::studies::weighting_magnitude(Weighting::Wk, 1000.0),
            0.1 * cvm::studies::weighting_magnitude(Weighting::Wk, 100.0));
  // The band-limiting high pass at 0.4 Hz is a Butterworth: |H_h(f1)| = 1/sqrt 2. At 0.4 Hz W_d's
  // transition (f3 = f4 = 2 Hz) is within 2 % of 1, so W_d(0.4) ~ 0.707.
  EXPECT_NEAR(cvm::studies::weighting_magnitude(Weighting::Wd, 0.4), 1.0 / std::sqrt(2.0), 0.02);
  EXPECT_EQ(cvm::studies::weighting_magnitude(Weighting::Wk, 0.0), 0.0);
  // Complex response: a magnitude consistent with the modulus of the response.
  const std::complex<double> w = cvm::studies::weighting_response(Weighting::Wc, 8.0);
  EXPECT_DOUBLE_EQ(std::abs(w), cvm::studies::weighting_magnitude(Weighting::Wc, 8.0));
}

TEST(Iso2631, SeatAxesAndNames) {
  using cvm::studies::Weighting;
  EXPECT_EQ(cvm::studies::seat_weighting(1), Weighting::Wd);
  EXPECT_EQ(cvm::studies::seat_weighting(2), Weighting::Wd);
  EXPECT_EQ(cvm::studies::seat_weighting(3), Weighting::Wk);
  EXPECT_FALSE(cvm::studies::seat_weighting(4));
  EXPECT_EQ(cvm::studies::weighting_from_name("WK"), Weighting::Wk);
  EXPECT_EQ(cvm::studies::weighting_from_name("d"), Weighting::Wd);
  EXPECT_FALSE(cvm::studies::weighting_from_name("Wx"));
  EXPECT_EQ(cvm::studies::weighting_name(Weighting::We), "We");
}

TEST(Iso2631, WeightedRmsOfANarrowBandIsTheWeightAtItsCentreTimesTheRms) {
  // A triangle of PSD 1 (m/s^2)^2/Hz peak, 0.02 Hz wide at 5 Hz: RMS^2 = 0.01 exactly by the
  // trapezoid, and |W_k| varies by < 0.1 % across it.
  const std::vector<double> f{4.0, 4.99, 5.0, 5.01, 6.0}, s{0.0, 0.0, 1.0, 0.0, 0.0};
  EXPECT_NEAR(cvm::studies::psd_rms(f, s), 0.1, 1e-12);
  const double wk5 = cvm::studies::weighting_magnitude(cvm::studies::Weighting::Wk, 5.0);
  EXPECT_NEAR(cvm::studies::weighted_rms(cvm::studies::Weighting::Wk, f, s), 0.1 * wk5, 1e-4 * wk5);
  // Bad tables name the row.
  const std::vector<double> repeated{1.0, 1.0}, increasing{1.0, 2.0}, two{1.0, 1.0}, neg{1.0, -1.0};
  EXPECT_THROW(cvm::studies::psd_rms(repeated, two), std::invalid_argument);
  EXPECT_THROW(cvm::studies::weighted_rms(cvm::studies::Weighting::Wd, increasing, neg), std::invalid_argument);
  EXPECT_THROW(cvm::studies::psd_rms(f, two), std::invalid_argument);  // lengths differ
}

}  // namespace CVM_TEST_NS
