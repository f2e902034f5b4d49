// `cvm fit` end to end (issue 9 acceptance 3): synthetic tables written here from chosen
// parameters, malformed tables rejected with file:line, files only under -o.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "../app/cvm_run_fixture.hpp"
#include "cvm/studies/bushing_model.hpp"

namespace CVM_TEST_NS {

using Fit = cvm::test::CvmRunFixture;

// Rows "f,amplitude,|K|,loss angle" of a kv+maxwell:1 bushing at 16 log-spaced 1..100 Hz points.
// With noise > 0, each K* is multiplied by 1 + noise (g1 + i g2)/sqrt 2 (seeded normal g).
std::string rows(const std::vector<double>& p, double amplitude, double noise = 0) {
  const cvm::studies::BushingModel m{1};
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::string csv;
  for (int i = 0; i < 16; ++i) {
    const double f = std::pow(100.0, i / 15.0);
    auto k = cvm::studies::bushing_stiffness(m, p, 2 * std::numbers::pi * f);
    if (noise > 0) k *= 1.0 + noise * std::complex<double>(g(rng), g(rng)) / std::sqrt(2.0);
    csv += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", f, amplitude, std::abs(k),
                       std::arg(k) * 180 / std::numbers::pi);
  }
  return csv;
}

const std::string kHeader = "frequency_hz,amplitude,stiffness,loss_angle_deg\n";

TEST_F(Fit, RecoversOneParameterSetPerAmplitude) {
  const std::vector<double> small{2e5, 100.0, 1e5, 1e5 / 60.0}, large{1.5e5, 80.0, 6e4, 6e4 / 90.0};
  deck("mount.csv", kHeader + rows(small, 0.1) + rows(large, 1.0));
  const auto r = cvm("fit mount.csv --model kv+maxwell:1 -o ../fit --pid 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 amplitudes: one parameter set each"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(cvm::test::slurp(dir_ / "fit" / "mount_fit.json"));
  ASSERT_EQ(j["fits"].size(), 2u);
  const std::vector<double>* truth[] = {&small, &large};
  for (std::size_t a = 0; a < 2; ++a) {
    const auto& f = j["fits"][a];
    EXPECT_EQ(f["ipopt_status"], "Solve_Succeeded");
    EXPECT_EQ(f["property_id"], 20 + static_cast<int>(a));
    const std::vector<double> got{f["k0"], f["c0"], f["maxwell"][0]["k"], f["maxwell"][0]["c"]};
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_NEAR(got[i], (*truth[a])[i], 1e-6 * (*truth[a])[i]) << a << " " << i;
    EXPECT_LT(f["rms_error"].get<double>(), 1e-8);
  }
  const std::string bdf = cvm::test::slurp(dir_ / "fit" / "mount_fit.bdf");
  EXPECT_NE(bdf.find("PBUSH*  20"), std::string::npos);
  EXPECT_NE(bdf.find("PBUSHT* 21"), std::string::npos);
  EXPECT_NE(cvm::test::slurp(dir_ / "fit" / "mount_fit.csv").find("model_stiffness"),
            std::string::npos);
  // Nothing is written next to the table.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_ / "deck")) ++files;
  EXPECT_EQ(files, 1u);
}

TEST_F(Fit, NoisyTableReportsItsRmsError) {
  deck("noisy.csv", kHeader + rows({2e5, 100.0, 1e5, 1e5 / 60.0}, 0.5, 0.02));
  const auto r = cvm("fit noisy.csv --model kv+maxwell:1 -o ../fit");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rms error "), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(cvm::test::slurp(dir_ / "fit" / "noisy_fit.json"));
  const double rms = j["fits"][0]["rms_error"];
  // 2 % complex noise on 32 values, 4 parameters fitted: about 0.02 sqrt(28/32) = 0.019.
  EXPECT_GT(rms, 0.012);
  EXPECT_LT(rms, 0.026);
}

TEST_F(Fit, MalformedTablesExitNonZeroNamingFileAndLine) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"frequency_hz,amplitude,stiffness\n1,1,1e5\n", "bad.csv:1: missing column 'loss_angle_deg'"},
      {kHeader + "1,1,1e5,5\n-3,1,1e5,5\n", "bad.csv:3: column 'frequency_hz': -3 must be > 0"},
      {kHeader + "1,1,1e5,5\n2,1,1e5,five\n",
       "bad.csv:3: column 'loss_angle_deg': 'five' is not a finite number"},
  };
  for (const auto& [csv, message] : cases) {
    deck("bad.csv", csv);
    const auto r = cvm("fit bad.csv --model kv -o ../out");
    EXPECT_EQ(r.exit_code, 1) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "bad_fit.json"));
  }
  deck("ok.csv", kHeader + rows({2e5, 100.0, 1e5, 1e3}, 1.0));
  const auto unknown = cvm("fit ok.csv --model maxwell:2 -o ../out");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("unknown bushing model 'maxwell:2'"), std::string::npos)
      << unknown.err;
  const auto weights = cvm("fit ok.csv --model kv --weights w -o ../out");
  EXPECT_EQ(weights.exit_code, 1);
  EXPECT_NE(weights.err.find("ok.csv:1: missing column 'w'"), std::string::npos) << weights.err;
}

}  // namespace CVM_TEST_NS
