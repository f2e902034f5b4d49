// `cvm run` of random-response decks (docs/random_response.md): the files <stem>_psd.csv,
// <stem>_rms.csv and the f06 PSDF tables of a ROAD deck, the RANDT1 warning, and bad input
// (RANDPS naming a missing subcase or table, ROAD with an unknown class or TYRE id) stopping the
// run with file:line errors and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cvm/studies/iso2631.hpp"
#include "cvm_run_fixture.hpp"

namespace cvm::app {
namespace CVM_TEST_NS {

// One mass on a spring and damper over a road grid (T3): the base-excited SDOF.
const std::string kHead =
    "SOL 108\nCEND\nFREQUENCY = 7\nSPC = 1\nDISPLACEMENT = ALL\nACCELERATION = ALL\n";
const std::string kModel =
    "GRID,1,,0.,0.,0.,,12456\nGRID,2,,0.,0.,1.,,12456\n"
    "CELAS2,1,1.0e5,1,3,2,3\nCDAMP2,2,1.0e3,1,3,2,3\nCMASS2,3,100.,2,3\nSPC1,1,3,1\n"
    "FREQ1,7,1.,1.,9\n";

/// The comma-separated fields of a CSV line (a trailing empty field is dropped).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ls(line);
  for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
  return f;
}

/// "road.bdf:N": the line of the first occurrence of `card` in `text`.
std::string line_of(const std::string& text, const std::string& card) {
  std::istringstream in(text);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (l.rfind(card, 0) == 0) return "road.bdf:" + std::to_string(n) + ":";
  return "not found";
}

class RandomRun : public cvm::test::CvmRunFixture {};

TEST_F(RandomRun, RoadDeckWritesPsdRmsAndF06Tables) {
  const std::string text = kHead + "RANDOM = 4\nBEGIN BULK\n" + kModel +
                           "ROAD,4,B,,20.,GRID\n,1,L\nRANDT1,4,10,0.,1.\nENDDATA\n";
  deck("road.bdf", text);
  const cvm::test::CvmResult r = cvm("run road.bdf --out out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(line_of(text, "RANDT1") + " warning:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("autocorrelation not computed"), std::string::npos) << r.err;
  const std::string psd = cvm::test::slurp(dir_ / "deck" / "out" / "road_psd.csv");
  const std::string rms = cvm::test::slurp(dir_ / "deck" / "out" / "road_rms.csv");
  const std::string f06 = cvm::test::slurp(dir_ / "deck" / "out" / "road.f06");
  EXPECT_EQ(psd.rfind("subcase,grid,component,quantity,frequency_hz,psd,weighting,weighted_psd\n", 0), 0u);
  EXPECT_EQ(rms.rfind("subcase,grid,component,quantity,f_low,f_high,rms,n0,weighting,weighted_rms\n", 0), 0u);
  // The road grid's displacement PSD is the road's G_z = 64e-6 * 0.01 * V / f^2 (road_iso8608.md).
  const double gz2 = 64e-6 * 0.01 * 20.0 / 4.0;
  std::istringstream in(psd);
  std::string line;
  bool found = false;
  while (std::getline(in, line)) {
    if (line.rfind("1,1,3,DISPLACEMENT,2,", 0) != 0) continue;
    found = true;
    const std::vector<std::string> f = fields_of(line);
    ASSERT_GE(f.size(), 6u) << line;
    EXPECT_NEAR(std::stod(f[5]), gz2, 1e-12 * gz2) << line;
  }
  EXPECT_TRUE(found) << psd;
  EXPECT_NE(rms.find("1,2,3,ACCELERATION,1,10,"), std::string::npos) << rms;
  // The mass's vertical acceleration is ISO 2631-1 W_k weighted (seat z): weighted_psd = |W_k|^2 psd
  // row by row, and weighted_rms its trapezoid integral over the 10 frequencies.
  std::vector<double> freq, weighted;
  std::istringstream again(psd);
  while (std::getline(again, line)) {
    if (line.rfind("1,2,3,ACCELERATION,", 0) != 0) continue;
    const std::vector<std::string> f = fields_of(line);
    ASSERT_EQ(f.size(), 8u) << line;
    EXPECT_EQ(f[6], "Wk") << line;
    const double wk = cvm::studies::weighting_magnitude(cvm::studies::Weighting::Wk, std::stod(f[4]));
    EXPECT_NEAR(std::stod(f[7]), wk * wk * std::stod(f[5]), 1e-12 * std::stod(f[5])) << line;
    freq.push_back(std::stod(f[4]));
    weighted.push_back(std::stod(f[7]));
  }
  ASSERT_EQ(freq.size(), 10u);
  double integral = 0.0;
  for (std::size_t i = 1; i < freq.size(); ++i) integral += 0.5 * (weighted[i] + weighted[i - 1]) * (freq[i] - freq[i - 1]);
  std::istringstream rows(rms);
  bool weighted_row = false;
  while (std::getline(rows, line)) {
    if (line.rfind("1,2,3,ACCELERATION,", 0) != 0) continue;
    const std::vector<std::string> f = fields_of(line);
    ASSERT_EQ(f.size(), 10u) << line;
    EXPECT_EQ(f[8], "Wk");
    EXPECT_NEAR(std::stod(f[9]), std::sqrt(integral), 1e-10 * std::sqrt(integral)) << line;
    weighted_row = true;
  }
  EXPECT_TRUE(weighted_row) << rms;
  EXPECT_NE(f06.find("I S O   2 6 3 1 - 1   W E I G H T E D"), std::string::npos);
  EXPECT_NE(f06.find("R A N D O M   R E S P O N S E   ( P S D F )"), std::string::npos);
  EXPECT_NE(f06.find("X Y - O U T P U T   S U M M A R Y   ( A U T O   O R   P S D F )"), std::string::npos);
}

/// The rms column of the row that starts with `key` in an _rms.csv.
double rms_of(const std::string& csv, const std::string& key) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      const std::vector<std::string> f = fields_of(line);
      return f.size() >= 8 ? std::stod(f[6]) : -1.0;
    }
  return -1.0;
}

// The quarter car of quarter_car.md on class B at 80 km/h two ways: SOL 111 with the tyre as a
// TYRE card on ground (the road input is the force KZ Z_r, a RUNOUT of E = 1) and SOL 108 with
// the tyre as a CELAS2 to an enforced road grid: the same body-acceleration RMS.
TEST_F(RandomRun, TyreOnGroundEqualsEnforcedRoadGrid) {
  const std::string common = "FREQUENCY = 7\nSPC = 1\nSPEED = 80 KMH\nRANDOM = 10\nACCELERATION = ALL\nBEGIN BULK\n"
                             "GRID,2,,0.,0.,1.,,12456\nGRID,3,,0.,0.,2.,,12456\nCELAS2,2,3.0e5,2,3,3,3\n"
                             "CDAMP2,3,1.2e4,2,3,3,3\nCMASS2,4,350.,2,3\nCMASS2,5,3200.,3,3\nFREQ1,7,0.5,0.025,1180\n";
  deck("tyre.bdf", "SOL 111\nCEND\nMETHOD = 1\n" + common +
                       "GRID,4,,0.,0.,0.,,123456\nGRID,5,,0.,0.,0.,,123456\nEIGRL,1,,,10\n"
                       "TYRE,1,2,4,,5,0.,0.,1.,+\n+,0.,0.,8.5e5,0.,,0.,1.e-4\nROAD,10,B,,,TYRE\n,1,L\nENDDATA\n");
  deck("grid.bdf", "SOL 108\nCEND\n" + common +
                       "GRID,1,,0.,0.,0.,,12456\nCELAS2,1,8.5e5,1,3,2,3\nSPC1,1,3,1\nROAD,10,B,,,GRID\n,1,L\nENDDATA\n");
  const cvm::test::CvmResult a = cvm("run tyre.bdf --out out"), b = cvm("run grid.bdf --out out");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const double ra = rms_of(cvm::test::slurp(dir_ / "deck" / "out" / "tyre_rms.csv"), "1,3,3,ACCELERATION,");
  const double rb = rms_of(cvm::test::slurp(dir_ / "deck" / "out" / "grid_rms.csv"), "1,3,3,ACCELERATION,");
  ASSERT_GT(rb, 0.1);
  EXPECT_NEAR(ra, rb, 1e-10 * rb);
}

struct BadCase {
  const char* name;
  std::string bulk, case_control, card, message;
};

TEST_F(RandomRun, BadInputNamesTheLine) {
  const BadCase cases[] = {
      {"missing subcase", "SPCD,9,1,3,1.\nRLOAD1,40,9,,,1.,,DISP\nRANDPS,4,1,9,1.,0.\n",
       "SUBCASE 1\n  DLOAD = 40\n  RANDOM = 4\n", "RANDPS", "subcase 9 is not in the case control"},
      {"missing table", "SPCD,9,1,3,1.\nRLOAD1,40,9,,,1.,,DISP\nRANDPS,4,1,1,1.,0.,77\n",
       "SUBCASE 1\n  DLOAD = 40\n  RANDOM = 4\n", "RANDPS", "77"},
      {"unknown class", "ROAD,4,K,,20.,GRID\n,1,L\n", "RANDOM = 4\n", "ROAD", "is not an ISO 8608 class A to H"},
      {"unknown tyre", "ROAD,4,B,,20.,TYRE\n,5,L\n", "RANDOM = 4\n", "ROAD", "TYRE 5 is not defined"},
      {"no random card", "", "RANDOM = 4\n", "RANDOM", "no RANDPS or ROAD card has SID 4"},
  };
  for (const BadCase& c : cases) {
    const std::string text = kHead + c.case_control + "BEGIN BULK\n" + kModel + c.bulk + "ENDDATA\n";
    deck("road.bdf", text);
    std::filesystem::remove_all(dir_ / "deck" / "out");
    const cvm::test::CvmResult r = cvm("run road.bdf --out out");
    EXPECT_EQ(r.exit_code, 1) << c.name << "\n" << r.err;
    const std::string where = c.card == "RANDOM" ? "road.bdf:" : line_of(text, c.card);
    EXPECT_NE(r.err.find(where), std::string::npos) << c.name << ": " << where << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "deck" / "out" / "road_psd.csv")) << c.name;
  }
}

}  // namespace CVM_TEST_NS
}  // namespace cvm::app
