// `cvm study run` (app/study_run.hpp) on small decks with closed-form answers: the field
// override changes the response as the closed form says, a part-superelement study reduces each
// part once, and failing variants (singular model, unknown address) fail alone.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <complex>
#include <fstream>
#include <numbers>
#include <sstream>

#include "../app/cantilever_parts_decks.hpp"
#include "cvm/studies/iso2631.hpp"
#include "study_override.hpp"
#include "study_run.hpp"

namespace CVM_TEST_NS {

namespace fs = std::filesystem;

struct StudyFiles {
  fs::path dir;
  explicit StudyFiles(const std::string& name) : dir(fs::temp_directory_path() / ("cvm_study_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~StudyFiles() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

struct Ran {
  cvm::app::StudyRunOutcome outcome;
  std::string log, progress;
};

Ran run(const fs::path& study, const fs::path& out) {
  cvm::app::StudyRunOptions o;
  o.study = study;
  o.out = out;
  o.no_cache = true;
  std::ostringstream log, progress;
  Ran r{cvm::app::run_study(o, log, progress), log.str(), progress.str()};
  return r;
}

/// A 1-DOF spring (CELAS2 10, k) on grid 1 T1 with force F = 5: u = F / k. AUTOSPC off, so
/// k = 0 leaves the model singular.
const char* kSpringDeck =
    "SOL 101\nCEND\nSPC = 1\nLOAD = 1\nDISPLACEMENT = ALL\nBEGIN BULK\nPARAM,AUTOSPC,NO\nGRID,1,,0.,0.,0.\n"
    "SPC1,1,23456,1\nCELAS2,10,1000.,1,1\nCONM2,20,1,,2.0\nFORCE,1,1,,5.0,1.,0.,0.\nENDDATA\n";

std::string spring_study(const std::string& address, const std::string& values) {
  return "[study]\nname = \"spring\"\nbase = \"spring.bdf\"\n[[parameter]]\nname = \"k\"\n" + address +
         "\nvalues = " + values + "\n[sampling]\nmethod = \"list\"\n[[response]]\nname = \"u\"\n"
         "type = \"static_deflection\"\ngrid = 1\ncomponent = 1\n";
}

TEST(StudyRun, SpringStiffnessOverrideGivesTheClosedFormDeflection) {
  StudyFiles f("spring");
  f.write("spring.bdf", kSpringDeck);
  for (const char* address : {"card = \"CELAS2\"\nid = 10\nfield = \"K\"", "card = \"CELAS2\"\nid = 10\nfield = 3"}) {
    const fs::path study = f.write("study.toml", spring_study(address, "[250.0, 1000.0, 4000.0]"));
    const Ran r = run(study, f.dir / "out");
    ASSERT_EQ(r.outcome.exit_code, cvm::app::kStudyOk) << r.log << r.progress;
    ASSERT_EQ(r.outcome.table.rows.size(), 3u);
    for (const auto& row : r.outcome.table.rows) {
      ASSERT_TRUE(row.ok) << row.error;
      EXPECT_NEAR(row.responses[0], 5.0 / row.parameters[0], 1e-12 * 5.0 / row.parameters[0]) << address;
    }
    EXPECT_TRUE(fs::exists(f.dir / "out" / "spring_study.csv"));
    EXPECT_TRUE(fs::exists(f.dir / "out" / "spring_study.h5"));
  }
}

TEST(StudyRun, SingularVariantFailsAloneWithItsValues) {
  StudyFiles f("singular");
  f.write("spring.bdf", kSpringDeck);
  const fs::path study = f.write("study.toml", spring_study("card = \"CELAS2\"\nid = 10\nfield = \"K\"", "[500.0, 0.0, 2000.0]"));
  const Ran r = run(study, f.dir);
  EXPECT_EQ(r.outcome.exit_code, cvm::app::kStudyVariantsFailed);
  const auto& rows = r.outcome.table.rows;
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].ok);
  EXPECT_FALSE(rows[1].ok);
  EXPECT_TRUE(rows[2].ok);
  EXPECT_NEAR(rows[2].responses[0], 5.0 / 2000.0, 1e-15);
  EXPECT_TRUE(std::isnan(rows[1].responses[0]));
  EXPECT_NE(rows[1].error.find("GRID 1 T1"), std::string::npos) << rows[1].error;
  EXPECT_NE(r.log.find("variant 1 (k = 0) failed"), std::string::npos) << r.log;
  std::ifstream csv(f.dir / "spring_study.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_NE(text.str().find("1,0,nan,failed,\""), std::string::npos) << text.str();
}

TEST(StudyRun, UnknownAddressFailsEachVariantNamingCardIdAndField) {
  StudyFiles f("address");
  f.write("spring.bdf", kSpringDeck);
  const fs::path study = f.write("study.toml", spring_study("card = \"CELAS2\"\nid = 11\nfield = \"K\"", "[1.0, 2.0]"));
  const Ran r = run(study, f.dir);
  EXPECT_EQ(r.outcome.exit_code, cvm::app::kStudyVariantsFailed);
  ASSERT_EQ(r.outcome.table.rows.size(), 2u);
  for (const auto& row : r.outcome.table.rows) {
    EXPECT_FALSE(row.ok);
    EXPECT_NE(row.error.find("CELAS2 11 K"), std::string::npos) << row.error;
  }
  const fs::path bad_field = f.write("study.toml", spring_study("card = \"CELAS2\"\nid = 10\nfield = \"B\"", "[1.0]"));
  const Ran r2 = run(bad_field, f.dir);
  ASSERT_EQ(r2.outcome.table.rows.size(), 1u);
  EXPECT_NE(r2.outcome.table.rows[0].error.find("has no field B"), std::string::npos) << r2.outcome.table.rows[0].error;
}

/// The cantilever of cantilever_parts_decks.hpp in SOL 101 with a unit T2 force and a grounded
/// spring k (CELAS2 500) at the residual grid 11 (x = 10): u = F / (3 E I / L^3 + k), L = 10,
/// E = 2.9e7, I = 0.01 (Euler-Bernoulli beams are exact at the nodes for end loads).
TEST(StudyRun, PartSuperelementStudyReducesEachPartOnce) {
  StudyFiles f("parts");
  std::string deck = cvm::app::parts_deck(4, 4);
  deck.replace(deck.find("SOL 103"), 7, "SOL 101");
  deck.replace(deck.find("  METHOD = 1\nBEGIN BULK\n"), 24, "  LOAD = 1\nBEGIN BULK\nFORCE,1,11,,1.,0.,1.,0.\nCELAS2,500,100.,11,2\n");
  f.write("parts.bdf", deck);
  const fs::path study = f.write(
      "study.toml",
      "[study]\nname = \"parts\"\nbase = \"parts.bdf\"\n[[parameter]]\nname = \"k\"\ncard = \"CELAS2\"\nid = 500\n"
      "field = \"K\"\nvalues = [0.0, 100.0, 870.0, 5000.0]\n[sampling]\nmethod = \"list\"\n[[response]]\nname = \"u11\"\n"
      "type = \"static_deflection\"\ngrid = 11\ncomponent = 2\n");
  const Ran r = run(study, f.dir);
  ASSERT_EQ(r.outcome.exit_code, cvm::app::kStudyOk) << r.log << r.progress;
  const double k_beam = 3 * 2.9e7 * 0.01 / 1000.0;
  for (const auto& row : r.outcome.table.rows)
    EXPECT_NEAR(row.responses[0], 1.0 / (k_beam + row.parameters[0]), 1e-9 / k_beam) << row.parameters[0];
  // Each part obtained once, then taken from memory by the 3 other variants.
  for (int seid : {1, 2}) {
    const std::string reduced = "SUPERELEMENT " + std::to_string(seid) + ": reduced in";
    const auto first = r.log.find(reduced);
    EXPECT_NE(first, std::string::npos) << r.log;
    EXPECT_EQ(r.log.find(reduced, first + 1), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("SUPERELEMENT " + std::to_string(seid) + ": reused from memory"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("by 3 variant(s)"), std::string::npos) << r.log;
  }
}

/// A 1-DOF SOL 111 deck (k, m = 2, PARAM,G, unit RLOAD1 of 5 N at 0.5, 1, 2, 3 Hz): one mode, so
/// the modal response is exact, u(f) = F / |k (1 + i G) - w^2 m|. The study varies G (PARAM)
/// and k (CELAS2) on a grid; the peak of u in [0.9, 1.1] Hz and the trapezoidal RMS of w^2 u over
/// [0.5, 2] Hz are computed here from the closed form.
TEST(StudyRun, FrfResponsesFollowTheClosedFormOverParamAndSpring) {
  StudyFiles f("frf");
  f.write("frf.bdf",
          "SOL 111\nCEND\nSPC = 1\nMETHOD = 1\nFREQUENCY = 2\nDLOAD = 3\nDISPLACEMENT = ALL\nBEGIN BULK\n"
          "PARAM,G,0.02\nGRID,1,,0.,0.,0.\nSPC1,1,23456,1\nCELAS2,10,1000.,1,1\nCONM2,20,1,,2.0\nEIGRL,1,,,1\n"
          "FREQ,2,0.5,1.0,2.0,3.0\nRLOAD1,3,4,,,5\nDAREA,4,1,1,5.0\nTABLED1,5\n,0.,1.,100.,1.,ENDT\nENDDATA\n");
  const fs::path study = f.write(
      "study.toml",
      "[study]\nname = \"frf\"\nbase = \"frf.bdf\"\n[[parameter]]\nname = \"G\"\ncard = \"PARAM\"\nvalues = [0.01, 0.1]\n"
      "[[parameter]]\nname = \"k\"\ncard = \"CELAS2\"\nid = 10\nfield = \"K\"\nvalues = [500.0, 2000.0]\n"
      "[[response]]\nname = \"u_peak\"\ntype = \"frf_peak\"\nquantity = \"displacement\"\ngrid = 1\ncomponent = 1\n"
      "band = [0.9, 1.1]\n[[response]]\nname = \"a_rms\"\ntype = \"frf_rms\"\nquantity = \"acceleration\"\ngrid = 1\n"
      "component = 1\nband = [0.5, 2.0]\n");
  const Ran r = run(study, f.dir);
  ASSERT_EQ(r.outcome.exit_code, cvm::app::kStudyOk) << r.log << r.progress;
  ASSERT_EQ(r.outcome.table.rows.size(), 4u);
  for (const auto& row : r.outcome.table.rows) {
    const double g = row.parameters[0], k = row.parameters[1];
    auto u = [&](double hz) {
      const double w = 2 * std::numbers::pi * hz;
      return 5.0 / std::abs(std::complex<double>(k - w * w * 2.0, g * k));
    };
    auto a2 = [&](double hz) { return std::pow(std::pow(2 * std::numbers::pi * hz, 2) * u(hz), 2); };
    const double rms = std::sqrt((0.5 * (a2(0.5) + a2(1.0)) * 0.5 + 0.5 * (a2(1.0) + a2(2.0)) * 1.0) / 1.5);
    EXPECT_NEAR(row.responses[0], u(1.0), 1e-12 * u(1.0)) << g << " " << k;
    EXPECT_NEAR(row.responses[1], rms, 1e-12 * rms) << g << " " << k;
  }
  // The 3 Hz frequency is outside both bands and is not solved.
  EXPECT_NE(r.log.find("3 of its 4 frequencies"), std::string::npos) << r.log;
}

// A mass m on a spring k and damper c over an enforced road grid (ROAD, class B, V = 20 m/s):
// the mass acceleration per road displacement is H = -w^2 (k + i w c) / (k - w^2 m + i w c), the
// road PSD G_z(f) = G_d(n0) n0^2 V / f^2 (road_iso8608.md), so the study's road_rms is the
// trapezoid sqrt(sum |H|^2 G_z df) on the deck's frequency list and road_weighted_rms the same
// with |W_k(f)|^2 (ISO 2631-1 vertical; the weighting itself is checked in iso2631_test.cpp).
TEST(StudyRun, RoadRmsResponsesFollowTheClosedFormOverTheSpring) {
  StudyFiles f("road");
  f.write("road.bdf",
          "SOL 108\nCEND\nFREQUENCY = 7\nSPC = 1\nACCELERATION = ALL\nRANDOM = 4\nBEGIN BULK\n"
          "GRID,1,,0.,0.,0.,,12456\nGRID,2,,0.,0.,1.,,12456\nCELAS2,1,1.0e5,1,3,2,3\nCDAMP2,2,1.0e3,1,3,2,3\n"
          "CMASS2,3,100.,2,3\nSPC1,1,3,1\nFREQ1,7,0.5,0.05,590\nROAD,4,B,,20.,GRID\n,1,L\nENDDATA\n");
  const fs::path study = f.write(
      "study.toml",
      "[study]\nname = \"road\"\nbase = \"road.bdf\"\n[[parameter]]\nname = \"k\"\ncard = \"CELAS2\"\nid = 1\n"
      "field = \"K\"\nvalues = [5.0e4, 2.0e5]\n[sampling]\nmethod = \"list\"\n[[response]]\nname = \"a_rms\"\n"
      "type = \"road_rms\"\ngrid = 2\ncomponent = 3\n[[response]]\nname = \"a_w\"\ntype = \"road_weighted_rms\"\n"
      "grid = 2\ncomponent = 3\n");
  const Ran r = run(study, f.dir);
  ASSERT_EQ(r.outcome.exit_code, cvm::app::kStudyOk) << r.log << r.progress;
  ASSERT_EQ(r.outcome.table.rows.size(), 2u);
  for (const auto& row : r.outcome.table.rows) {
    ASSERT_TRUE(row.ok) << row.error;
    const double k = row.parameters[0], c = 1.0e3, m = 100.0, v = 20.0;
    double plain = 0.0, weighted = 0.0, f_prev = 0.0, s_prev = 0.0, sw_prev = 0.0;
    for (int i = 0; i <= 590; ++i) {
      const double hz = 0.5 + 0.05 * i, w = 2 * std::numbers::pi * hz;
      const std::complex<double> z(k, w * c);
      const double h = w * w * std::abs(z / (z - w * w * m));
      const double s_out = h * h * 64e-6 * 0.01 * v / (hz * hz);
      const double wk = cvm::studies::weighting_magnitude(cvm::studies::Weighting::Wk, hz);
      if (i > 0) {
        plain += 0.5 * (s_out + s_prev) * (hz - f_prev);
        weighted += 0.5 * (wk * wk * s_out + sw_prev) * (hz - f_prev);
      }
      f_prev = hz, s_prev = s_out, sw_prev = wk * wk * s_out;
    }
    EXPECT_NEAR(row.responses[0], std::sqrt(plain), 1e-8 * std::sqrt(plain)) << k;
    EXPECT_NEAR(row.responses[1], std::sqrt(weighted), 1e-8 * std::sqrt(weighted)) << k;
  }
}

TEST(StudyOverride, NamedAndNumberedFieldsAndSpeed) {
  cvm::bulk::ReadResult read = cvm::bulk::read_deck_text(
      "t.bdf", "SOL 110\nCEND\nSUBCASE 1\n  SPEED = 80 KMH\nBEGIN BULK\nPBUSH,501,K,1.,2.,3.,4.,5.,6.\n,,B,0.,0.,7.\nENDDATA\n", ".");
  ASSERT_FALSE(read.diagnostics.has_errors());
  cvm::bulk::Deck& deck = read.deck;
  cvm::studies::Parameter p;
  p.name = "k3";
  p.card = "PBUSH";
  p.id = 501;
  p.field = "K3";
  EXPECT_EQ(cvm::app::apply_override(deck, p, 33.0), "");
  p.field = "B3";
  EXPECT_EQ(cvm::app::apply_override(deck, p, 77.0), "");
  // Field 4 of the first line (PBUSH PID "K" K1 K2: K2).
  p.field.clear();
  p.field_number = 5;
  EXPECT_EQ(cvm::app::apply_override(deck, p, 22.0), "");
  const cvm::bulk::Pbush& b = deck.bulk.pbushes.at(0);
  EXPECT_DOUBLE_EQ((*b.k)[2], 33.0);
  EXPECT_DOUBLE_EQ((*b.k)[1], 22.0);
  EXPECT_DOUBLE_EQ((*b.b)[2], 77.0);
  p.field_number.reset();
  p.field = "K9";
  EXPECT_NE(cvm::app::apply_override(deck, p, 1.0).find("PBUSH has no field K9"), std::string::npos);
  cvm::studies::Parameter v;
  v.name = "v";
  v.kind = cvm::studies::ParameterKind::Speed;
  v.speed_unit = "m/s";
  v.speed_scale = 3.6;
  EXPECT_EQ(cvm::app::apply_override(deck, v, 25.0), "");
  EXPECT_EQ(deck.case_control.subcases.at(0).find("SPEED")->value, "90 KMH");
}

}  // namespace CVM_TEST_NS
