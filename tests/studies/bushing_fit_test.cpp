// Bushing identification (issue 9 acceptance 3): tables generated here from chosen parameters by
// the model equation K* = k0 + i w c0 + sum k_i i w c_i / (k_i + i w c_i) (seed 002, Eq. (2)).
#include "cvm/studies/bushing_fit.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <sstream>

#include "cvm/studies/bushing_model.hpp"
#include "cvm/studies/nlp.hpp"

namespace CVM_TEST_NS {

using cvm::studies::BushingModel;
using cvm::studies::StiffnessPoint;

std::vector<double> frequencies(double f0, double f1, int count) {  // log-spaced, Hz
  std::vector<double> f;
  for (int i = 0; i < count; ++i) f.push_back(f0 * std::pow(f1 / f0, i / (count - 1.0)));
  return f;
}

// A CSV table of the model at the frequencies, with optional multiplicative complex noise
// (1 + sigma (g1 + i g2) / sqrt 2), g standard normal: a relative complex error of RMS sigma.
std::string table_csv(const BushingModel& m, const std::vector<double>& p,
                      const std::vector<double>& f, double amplitude, double sigma = 0,
                      unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::string csv;
  for (const double fi : f) {
    std::complex<double> k = cvm::studies::bushing_stiffness(m, p, 2 * std::numbers::pi * fi);
    if (sigma > 0) k *= 1.0 + sigma * std::complex<double>(g(rng), g(rng)) / std::sqrt(2.0);
    csv += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", fi, amplitude, std::abs(k),
                       std::arg(k) * 180 / std::numbers::pi);
  }
  return csv;
}

const std::string kHeader = "frequency_hz,amplitude,stiffness,loss_angle_deg\n";

std::vector<StiffnessPoint> read(const std::string& csv) {
  std::istringstream in(csv);
  return cvm::studies::read_stiffness_table(in, "synthetic.csv");
}

void expect_recovered(const std::vector<double>& fitted, const std::vector<double>& truth,
                      double tolerance) {
  ASSERT_EQ(fitted.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR(fitted[i], truth[i], tolerance * std::abs(truth[i])) << "parameter " << i;
}

// k0 = 2e5 N/m, c0 = 150 N s/m, branches with corners k/c at 40 Hz and 3 Hz (fit_bushing orders
// the branches by ascending time constant c/k).
const std::vector<double> kTwoBranches{
    2e5, 150.0, 1.2e5, 1.2e5 / (2 * std::numbers::pi * 40), 8e4, 8e4 / (2 * std::numbers::pi * 3)};

TEST(BushingModel, AnalyticGradientMatchesCentralDifferences) {
  const BushingModel m{2};
  const double w = 2 * std::numbers::pi * 12.0;
  const auto d = cvm::studies::bushing_stiffness_gradient(m, kTwoBranches, w);
  for (const bool imaginary : {false, true}) {
    const auto part = [&](const std::vector<double>& p) {
      const auto k = cvm::studies::bushing_stiffness(m, p, w);
      return imaginary ? k.imag() : k.real();
    };
    const auto fd = cvm::studies::central_difference_gradient(part, kTwoBranches, kTwoBranches);
    for (std::size_t i = 0; i < fd.size(); ++i) {
      const double exact = imaginary ? d[i].imag() : d[i].real();
      const double scale = std::max(std::abs(exact), 1e-12 * std::abs(d[i]));
      EXPECT_NEAR(fd[i], exact, 1e-5 * scale) << (imaginary ? "Im" : "Re") << " parameter " << i;
    }
  }
  // The Kelvin-Voigt limit and the Maxwell branch limits: K(0) = k0, K(inf) = k0 + sum k_i + i w
  // c0.
  const auto k0 = cvm::studies::bushing_stiffness(m, kTwoBranches, 1e-9);
  EXPECT_NEAR(k0.real(), 2e5, 1e-3);
  const auto kinf = cvm::studies::bushing_stiffness(m, kTwoBranches, 1e9);
  EXPECT_NEAR(kinf.real(), 2e5 + 8e4 + 1.2e5, 1e-2);
}

TEST(BushingFit, ObjectiveGradientMatchesCentralDifferences) {
  // Away from the optimum (a noisy table, parameters off by tens of %), in log-parameters.
  const BushingModel m{2};
  const auto rows =
      read(kHeader + table_csv(m, kTwoBranches, frequencies(0.5, 200, 25), 1.0, 0.05, 11));
  std::vector<double> q;
  const double factors[] = {1.3, 0.6, 0.8, 1.5, 1.2, 0.7};
  for (std::size_t i = 0; i < kTwoBranches.size(); ++i)
    q.push_back(std::log(kTwoBranches[i] * factors[i]));
  const auto analytic = cvm::studies::fit_objective_gradient(m, rows, q);
  const auto fd = cvm::studies::central_difference_gradient(
      [&](const std::vector<double>& x) { return cvm::studies::fit_objective(m, rows, x); }, q);
  for (std::size_t i = 0; i < q.size(); ++i)
    EXPECT_NEAR(fd[i], analytic[i], 1e-5 * std::abs(analytic[i])) << "parameter " << i;
  // rms^2 / 2 is the objective.
  std::vector<double> p;
  for (double v : q) p.push_back(std::exp(v));
  EXPECT_NEAR(cvm::studies::fit_objective(m, rows, q),
              0.5 * std::pow(cvm::studies::relative_rms_error(m, p, rows), 2), 1e-14);
}

TEST(BushingFit, KelvinVoigtIsRecoveredFromASyntheticTable) {
  const BushingModel m = cvm::studies::parse_bushing_model("kv");
  const std::vector<double> truth{3.5e5, 420.0};
  const auto fit = cvm::studies::fit_bushing(
      m, read(kHeader + table_csv(m, truth, frequencies(1, 100, 15), 0.5)));
  EXPECT_TRUE(fit.converged) << fit.status;
  expect_recovered(fit.parameters, truth, 1e-6);
  EXPECT_LT(fit.rms_error, 1e-8);
  EXPECT_EQ(fit.amplitude, 0.5);
}

TEST(BushingFit, TwoMaxwellBranchesAreRecoveredFromASyntheticTable) {
  const BushingModel m = cvm::studies::parse_bushing_model("kv+maxwell:2");
  const auto fit = cvm::studies::fit_bushing(
      m, read(kHeader + table_csv(m, kTwoBranches, frequencies(0.5, 200, 40), 1.0)));
  EXPECT_TRUE(fit.converged) << fit.status;
  expect_recovered(fit.parameters, kTwoBranches, 1e-6);
  EXPECT_LT(fit.rms_error, 1e-8);
  EXPECT_GT(fit.starts, 1);
}

TEST(BushingFit, NoisyTableReportsAnRmsErrorAtTheNoiseLevel) {
  const BushingModel m{2};
  const auto rows =
      read(kHeader + table_csv(m, kTwoBranches, frequencies(0.5, 200, 40), 1.0, 0.02, 2026));
  const auto fit = cvm::studies::fit_bushing(m, rows);
  // The generating parameters leave exactly the noise; the least-squares optimum can only be
  // better, by about the 6 fitted degrees of freedom out of 80 values: sqrt(74/80) ~ 0.96.
  const double noise = cvm::studies::relative_rms_error(m, kTwoBranches, rows);
  EXPECT_GT(noise, 0.015);
  EXPECT_LT(noise, 0.025);
  EXPECT_LE(fit.rms_error, noise);
  EXPECT_GT(fit.rms_error, 0.85 * noise);
  for (std::size_t i = 0; i < 2; ++i)  // k0 and c0 stay close to the truth at 2 % noise
    EXPECT_NEAR(fit.parameters[i], kTwoBranches[i], 0.1 * kTwoBranches[i]) << i;
}

TEST(BushingFit, SurplusBranchesOnNoisyDataStillConverge) {
  // Four branches for data from two: the surplus directions are nearly flat; the damped
  // Gauss-Newton Hessian keeps Ipopt converging, and more branches never fit worse.
  const auto rows = read(kHeader + table_csv(BushingModel{2}, kTwoBranches,
                                             frequencies(0.5, 200, 40), 1.0, 0.02, 2026));
  const auto two = cvm::studies::fit_bushing(BushingModel{2}, rows);
  const auto four = cvm::studies::fit_bushing(BushingModel{4}, rows);
  EXPECT_TRUE(two.converged) << two.status;
  EXPECT_TRUE(four.converged) << four.status;
  EXPECT_LE(four.rms_error, two.rms_error * (1 + 1e-6));
}

TEST(BushingFit, TablesWithSeveralAmplitudesAreFittedPerAmplitude) {
  const BushingModel m{1};
  const std::vector<double> small{2e5, 100.0, 1e5, 1e5 / 60.0}, large{1.5e5, 80.0, 6e4, 6e4 / 90.0};
  const auto f = frequencies(1, 100, 12);
  const auto groups = cvm::studies::split_by_amplitude(
      read(kHeader + table_csv(m, large, f, 2.0) + table_csv(m, small, f, 0.1)));
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].front().amplitude, 0.1);
  EXPECT_EQ(groups[0].size(), 12u);
  expect_recovered(cvm::studies::fit_bushing(m, groups[0]).parameters, small, 1e-6);
  expect_recovered(cvm::studies::fit_bushing(m, groups[1]).parameters, large, 1e-6);
}

TEST(BushingFit, WeightsColumnSelectsTheRowsThatCount) {
  // Rows of two different Kelvin-Voigt bushings; weight 0 on the second set leaves the first
  // (weighted least squares, seed 003 Eq. (6)).
  const BushingModel m{};
  const std::vector<double> a{3e5, 200.0}, b{1e5, 900.0};
  const auto f = frequencies(1, 50, 10);
  std::string csv = "frequency_hz,amplitude,stiffness,loss_angle_deg,w\n";
  for (const auto& [p, w] : {std::pair{a, 1.0}, std::pair{b, 0.0}}) {
    std::istringstream lines(table_csv(m, p, f, 1.0));
    for (std::string line; std::getline(lines, line);) csv += line + fmt::format(",{}\n", w);
  }
  std::istringstream in(csv);
  const auto rows = cvm::studies::read_stiffness_table(in, "weighted.csv", "w");
  ASSERT_EQ(rows.size(), 20u);
  expect_recovered(cvm::studies::fit_bushing(m, rows).parameters, a, 1e-6);
}

void expect_table_error(const std::string& csv, const std::string& message) {
  try {
    read(csv);
    ADD_FAILURE() << "no error for:\n" << csv;
  } catch (const cvm::studies::TableError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(BushingTable, MalformedTablesNameFileLineAndColumn) {
  expect_table_error("frequency_hz,amplitude,stiffness\n1,1,1e5\n",
                     "synthetic.csv:1: missing column 'loss_angle_deg'");
  expect_table_error(kHeader + "1,1,1e5,5\n-2,1,1e5,5\n",
                     "synthetic.csv:3: column 'frequency_hz': -2 must be > 0");
  expect_table_error(kHeader + "# comment\n1,1,abc,5\n",
                     "synthetic.csv:3: column 'stiffness': 'abc' is not a finite number");
  expect_table_error(kHeader + "1,1,1e5\n", "synthetic.csv:2: 3 cells but the header has 4");
  expect_table_error(kHeader + "1,1,1e5,95\n",
                     "synthetic.csv:2: column 'loss_angle_deg': 95 must be in (-90, 90)");
  expect_table_error(kHeader, "synthetic.csv: no data rows");
  EXPECT_EQ(read("\xEF\xBB\xBF" + kHeader + "1,1,1e5,5\n").size(), 1u);  // a byte-order mark
  EXPECT_THROW(cvm::studies::fit_bushing(BushingModel{2}, read(kHeader + "1,1,1e5,5\n2,1,1e5,5\n")),
               std::invalid_argument);
  EXPECT_THROW(cvm::studies::parse_bushing_model("kv+maxwell:0"), std::invalid_argument);
  EXPECT_THROW(cvm::studies::parse_bushing_model("maxwell"), std::invalid_argument);
}

}  // namespace CVM_TEST_NS
