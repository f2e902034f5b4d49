// The cards of `cvm fit` read back through cvm's own deck reader: PBUSH and TABLED1 hold the
// fitted model (PBUSHT is kept as an unsupported card by the reader, so only its presence).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/studies/bushing_output.hpp"

namespace CVM_TEST_NS {

using cvm::studies::StiffnessPoint;

cvm::studies::FitReport report(const cvm::studies::BushingModel& m, const std::vector<double>& p) {
  cvm::studies::FitReport r;
  r.table = "mount.csv";
  r.model = m;
  std::vector<StiffnessPoint> rows;
  for (const double f : {2.0, 8.0, 50.0}) rows.push_back({f, 1.0, 1e5, 10.0, 1.0, 0});
  r.groups = {rows};
  cvm::studies::BushingFit fit;
  fit.model = m;
  fit.parameters = p;
  fit.amplitude = 1.0;
  fit.status = "Solve_Succeeded";
  r.fits = {fit};
  return r;
}

cvm::bulk::ReadResult read_back(const cvm::studies::FitReport& r,
                                const cvm::studies::FitCardOptions& o) {
  std::ostringstream bdf;
  cvm::studies::write_fit_bdf(bdf, r, o);
  return cvm::bulk::read_deck_text("fit.bdf", bdf.str(), ".");
}

TEST(FitCards, KelvinVoigtPbushAndTablesHoldK0AndC0) {
  cvm::studies::FitCardOptions o;
  o.property_id = 7;
  o.component = 3;
  o.table_id = 50;
  const auto read = read_back(report({}, {3.5e5, 420.0}), o);
  ASSERT_FALSE(read.diagnostics.has_errors());
  const auto& pbush = cvm::bulk::table<cvm::bulk::Pbush>(read.deck.bulk);
  ASSERT_EQ(pbush.size(), 1u);
  EXPECT_EQ(pbush[0].id, 7);
  ASSERT_TRUE(pbush[0].k && pbush[0].b);
  EXPECT_NEAR((*pbush[0].k)[2], 3.5e5, 1e-9 * 3.5e5);  // direction 3; K* = k0 + i w c0 at any f
  EXPECT_NEAR((*pbush[0].b)[2], 420.0, 1e-9 * 420.0);
  EXPECT_EQ((*pbush[0].k)[0], 0.0);
  const auto& tables = cvm::bulk::table<cvm::bulk::Tabled1>(read.deck.bulk);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].id, 50);
  EXPECT_EQ(tables[1].id, 51);
  EXPECT_EQ(tables[0].x.size(), 41u);
  EXPECT_NEAR(tables[0].x.front(), 2.0, 1e-12);
  EXPECT_NEAR(tables[0].x.back(), 50.0, 1e-9);
  for (double y : tables[0].y) EXPECT_NEAR(y, 3.5e5, 1e-9 * 3.5e5);
  for (double y : tables[1].y) EXPECT_NEAR(y, 420.0, 1e-9 * 420.0);
  EXPECT_EQ(read.deck.bulk.unsupported.size(), 1u);  // the PBUSHT
}

TEST(FitCards, MaxwellTablesAreTheComplexStiffnessAtEachFrequency) {
  const cvm::studies::BushingModel m{1};
  const std::vector<double> p{2e5, 100.0, 1e5, 1e5 / (2 * std::numbers::pi * 10)};
  cvm::studies::FitCardOptions o;  // reference: sqrt(2 * 50) = 10 Hz, the branch corner
  const auto read = read_back(report(m, p), o);
  ASSERT_FALSE(read.diagnostics.has_errors());
  const auto& pbush = cvm::bulk::table<cvm::bulk::Pbush>(read.deck.bulk);
  ASSERT_EQ(pbush.size(), 1u);
  // At the corner w = k1/c1 the branch gives k1 (i)/(1 + i) = k1 (1 + i)/2.
  EXPECT_NEAR((*pbush[0].k)[0], 2e5 + 0.5e5, 1e-6);
  const double w = 2 * std::numbers::pi * 10;
  EXPECT_NEAR((*pbush[0].b)[0], 100.0 + 0.5e5 / w, 1e-9);
  const auto& tables = cvm::bulk::table<cvm::bulk::Tabled1>(read.deck.bulk);
  ASSERT_EQ(tables.size(), 2u);
  for (std::size_t i = 0; i < tables[0].x.size(); ++i) {
    const double wi = 2 * std::numbers::pi * tables[0].x[i];
    const auto k = cvm::studies::bushing_stiffness(m, p, wi);
    EXPECT_NEAR(tables[0].y[i], k.real(), 1e-10 * std::abs(k));
    EXPECT_NEAR(tables[1].y[i], k.imag() / wi, 1e-10 * std::abs(k) / wi);
  }
}

}  // namespace CVM_TEST_NS
