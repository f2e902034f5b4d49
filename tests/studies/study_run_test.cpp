// `cvm study run` (app/study_run.hpp) on small decks with closed-form answers: the field
// override changes the response as the closed form says, a part-superelement study reduces each
// part once, and failing variants (singular model, unknown address) fail alone.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../app/cantilever_parts_decks.hpp"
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

}  // namespace CVM_TEST_NS
