// `cvm road synth`: files, their columns, the PSD check and the bad-option exits (docs/road_comfort.md).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "../app/cvm_run_fixture.hpp"
#include "cvm/studies/road_psd.hpp"

namespace CVM_TEST_NS {

using RoadSynth = cvm::test::CvmRunFixture;

std::vector<std::vector<double>> numbers(const std::string& csv, std::string& header) {
  std::istringstream in(csv);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  return rows;
}

TEST_F(RoadSynth, ClassBAt80KmhWritesTheProfileAndAPsdCheckThatAgrees) {
  const auto r = cvm("road synth --class B --length 26214.4 --dx 0.1 --speed 80 --seed 5 -o " + (dir_ / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto profile = numbers(cvm::test::slurp(dir_ / "out" / "road_profile.csv"), header);
  EXPECT_EQ(header, "x_m,z_m");
  ASSERT_EQ(profile.size(), 262144u);
  EXPECT_DOUBLE_EQ(profile[10][0], 1.0);
  const auto check = numbers(cvm::test::slurp(dir_ / "out" / "road_psd_check.csv"), header);
  EXPECT_EQ(header, "spatial_frequency_cpm,class_psd_m3,welch_psd_m3,frequency_hz,class_psd_m2_per_hz,welch_psd_m2_per_hz");
  // Summed over 1-2 Hz and 10-20 Hz (one octave each), the Welch temporal PSD is the class's
  // G_z(f) = G_d(f/V)/V to 10 %; the class column is road_temporal_psd itself.
  const double v = 80.0 / 3.6, gd = *cvm::studies::iso8608_class_mean('B');
  for (const auto& [lo, hi] : {std::pair{1.0, 2.0}, std::pair{10.0, 20.0}}) {
    double est = 0.0, ref = 0.0;
    for (const auto& row : check) {
      if (row[3] < lo || row[3] >= hi) continue;
      EXPECT_NEAR(row[4], cvm::studies::road_temporal_psd(gd, v, row[3]), 1e-6 * row[4]);
      EXPECT_NEAR(row[3], row[0] * v, 1e-6 * row[3]);
      est += row[5];
      ref += row[4];
    }
    EXPECT_NEAR(est / ref, 1.0, 0.10) << lo << "-" << hi << " Hz";
  }
}

TEST_F(RoadSynth, SecondTrackColumns) {
  const auto r = cvm("road synth --class C --length 400 --dx 0.2 --seed 1 --coherence 0.5 -o " + (dir_ / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  EXPECT_EQ(numbers(cvm::test::slurp(dir_ / "out" / "road_profile.csv"), header).size(), 2000u);
  EXPECT_EQ(header, "x_m,z_m,z_right_m");
  numbers(cvm::test::slurp(dir_ / "out" / "road_psd_check.csv"), header);
  EXPECT_EQ(header, "spatial_frequency_cpm,class_psd_m3,welch_psd_m3,welch_psd_right_m3,welch_cross_real_m3");
}

TEST_F(RoadSynth, BadOptionsExit2WithAMessageNamingTheOption) {
  const std::string out = " -o " + (dir_ / "out").string();
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases{
      {"--class Q --length 100 --dx 0.1 --seed 1", "--class 'Q'"},
      {"--length 100 --dx 0.1 --seed 1", "exactly one of --class and --table"},
      {"--class B --table t.csv --length 100 --dx 0.1 --seed 1", "--class excludes --table"},
      {"--class B --length 100 --dx 0.5 --n-max 2 --seed 1", "--n-max 2 cycles/m is above the Nyquist"},
      {"--class B --length -1 --dx 0.1 --seed 1", "--length -1"},
      {"--class B --length 100 --dx 0.1 --seed 1 --coherence 1.5", "--coherence 1.5"},
      {"--class B --length 3 --dx 0.1 --seed 1", "at least 64"},
      {"--table missing.csv --length 100 --dx 0.1 --seed 1", "missing.csv: cannot open"},
      {"--class B --length 100 --dx 0.1", "--seed"},
  };
  for (const Case& c : cases) {
    const auto r = cvm("road synth " + c.args + out);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
  cvm::test::write_text(dir_ / "deck" / "t.csv", "n,psd\n0.05,1e-4\n0.5,1e-6\n");
  const auto r = cvm("road synth --table t.csv --length 500 --dx 0.1 --seed 1 --n-max 1" + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("outside the table"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "road_profile.csv"));
}

}  // namespace CVM_TEST_NS
