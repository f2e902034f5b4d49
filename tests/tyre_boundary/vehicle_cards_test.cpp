// The TYRE/CENTRIF/VSPEED/VSPEED1 cards: field layout, range errors with file:line and field,
// writing back, generated slip points, and the speeds of a subcase (units, lists).
#include <gtest/gtest.h>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/tyre_boundary/boundary_terms.hpp"
#include "cvm/tyre_boundary/speeds.hpp"

namespace cvm::test {
namespace CVM_TEST_NS {

bulk::ReadResult read(const std::string& case_control, const std::string& bulk_data) {
  return bulk::read_deck_text("cards.bdf", "SOL 107\nCEND\n" + case_control + "BEGIN BULK\n" + bulk_data + "ENDDATA\n", ".");
}

std::string messages(const bulk::ReadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics.diagnostics()) s += bulk::format_diagnostic(d) + "\n";
  return s;
}

const char* kGrids = "GRID,1,,0.,0.,0.\nGRID,2,,0.,0.,0.\nGRID,3,,0.,0.,0.\nGRID,40,,0.,0.,0.\n";

TEST(VehicleCards, TyreFieldsInTheirPositions) {
  const auto r = read("", std::string(kGrids) +
                              "TYRE    7       1       2       40      3       1.5+5   5.+3    .6\n"
                              "        .1      20.     1.+6    1.+3    .5      18.     1.-6    900\n");
  ASSERT_FALSE(r.diagnostics.has_errors()) << messages(r);
  ASSERT_EQ(r.deck.bulk.tyres.size(), 1u);
  const bulk::Tyre& t = r.deck.bulk.tyres[0];
  EXPECT_EQ(t.tid, 7);
  EXPECT_EQ(t.gw, 1);
  EXPECT_EQ(t.gc, 2);
  EXPECT_EQ(t.groad.value_or(0), 40);
  EXPECT_EQ(t.gref, 3);
  EXPECT_EQ(t.ca, 1.5e5);
  EXPECT_EQ(t.cm, 5e3);
  EXPECT_EQ(t.s, 0.6);
  EXPECT_EQ(t.a, 0.1);
  EXPECT_EQ(t.k, 20.0);
  EXPECT_EQ(t.kz, 1e6);
  EXPECT_EQ(t.cz, 1e3);
  EXPECT_EQ(t.r.value_or(0), 0.5);
  EXPECT_EQ(t.iw, 18.0);
  EXPECT_EQ(t.ma.value_or(0), 1e-6);
  EXPECT_EQ(t.epid.value_or(0), 900);
  // Written back and read again: the same card.
  std::string text;
  bulk::write_card(text, t, bulk::FieldFormat::Small);
  const auto again = read("", std::string(kGrids) + text);
  ASSERT_FALSE(again.diagnostics.has_errors()) << messages(again) << text;
  EXPECT_EQ(again.deck.bulk.tyres.at(0), t);
}

TEST(VehicleCards, RangeErrorsNameFileLineAndField) {
  // The line is that of the field (line 9 for a continuation field).
  const struct {
    std::string card, expect, line = "cards.bdf:8:";
  } cases[] = {
      {"TYRE,1,1,2,,3,-1.,0.,0.6\n,0.1\n", "field 6 (CA): must be >= 0"},
      {"TYRE,1,1,2,,3,1.,0.,0.6\n,0.1,,,,,18.\n", "field 13 (R): a loaded radius is required", "cards.bdf:9:"},
      {"TYRE,1,1,2,,3,1.,0.,0.\n,0.\n", "field 15 (MA)", "cards.bdf:9:"},
      {"TYRE,1,1,2,,2,1.,0.,0.6\n", "field 5 (GREF)"},
      {"VSPEED,1,KPH,10.\n", "field 2 (UNIT)"},
      {"VSPEED,1,,10.,-5.\n", "field 4 (V): speeds must be > 0"},
      {"VSPEED1,1,,10.,5.,-1\n", "field 5 (N)"},
      {"CENTRIF,1,3\n", "at least one mass grid"},
      {"CENTRIF,1,3,SE\n", "CENTRIF SE needs at least one superelement id"},
      {"CENTRIF,1,3,SE,2,THRU,1\n", "a THRU range must run upwards"},
  };
  for (const auto& c : cases) {
    const auto r = read("", std::string(kGrids) + c.card);
    const std::string m = messages(r);
    EXPECT_TRUE(r.diagnostics.has_errors()) << c.card;
    EXPECT_NE(m.find(c.line), std::string::npos) << m;
    EXPECT_NE(m.find(c.expect), std::string::npos) << m;
  }
}

TEST(VehicleCards, CentrifSuperelementFormReadsAndWritesBack) {
  const auto r = read("", std::string(kGrids) + "CENTRIF,4,3,SE,1,THRU,3,7\n");
  ASSERT_FALSE(r.diagnostics.has_errors()) << messages(r);
  const bulk::Centrif& c = r.deck.bulk.centrifs.at(0);
  EXPECT_TRUE(c.ranges.empty());
  ASSERT_EQ(c.superelements.size(), 2u);
  EXPECT_EQ(c.superelements[0].first, 1);
  EXPECT_EQ(c.superelements[0].last, 3);
  EXPECT_EQ(c.superelements[1].first, 7);
  std::string text;
  bulk::write_card(text, c, bulk::FieldFormat::Small);
  EXPECT_NE(text.find("SE"), std::string::npos) << text;
  const auto again = read("", std::string(kGrids) + text);
  ASSERT_FALSE(again.diagnostics.has_errors()) << messages(again) << text;
  EXPECT_EQ(again.deck.bulk.centrifs.at(0), c);
}

TEST(VehicleCards, SlipPointsGeneratedAboveLargestPointInTidOrder) {
  const auto r = read("", std::string(kGrids) + "SPOINT,55\nTYRE,9,1,2,,3,1.,0.,0.6\nTYRE,4,1,2,,3,1.,0.,0.6\n"
                                                "TYRE,6,1,2,,3,1.,0.,0.6\n,,,,,,,,70\n");
  ASSERT_FALSE(r.diagnostics.has_errors()) << messages(r);
  // Largest point 70 (an EPID); then TID 4 -> 71, TID 9 -> 72.
  EXPECT_EQ(tyre::slip_point_ids(r.deck.bulk), (std::vector<int>{72, 71, 70}));
  const bulk::BulkData b = tyre::with_slip_points(r.deck.bulk);
  ASSERT_EQ(b.epoints.size(), 1u);
  EXPECT_EQ(b.epoints[0].ids, (std::vector<int>{72, 71, 70}));
}

TEST(VehicleCards, SubcaseSpeedsUnitsAndLists) {
  const auto speeds = [](const std::string& cc, const std::string& bulk_data) {
    const auto r = read(cc, bulk_data);
    EXPECT_FALSE(r.diagnostics.has_errors()) << messages(r);
    return tyre::subcase_speeds(r.deck, *r.deck.case_control.effective_subcases().front());
  };
  EXPECT_EQ(speeds("SPEED = 20\n", ""), (std::vector<double>{20.0}));
  EXPECT_NEAR(speeds("SPEED = 72 KMH\n", "").at(0), 20.0, 1e-12);
  EXPECT_NEAR(speeds("SPEED = 72KMH\n", "PARAM,CVMLUNIT,MM\n").at(0), 20000.0, 1e-9);
  EXPECT_NEAR(speeds("SPEED = 45 MPH\n", "").at(0), 45 * 1609.344 / 3600, 1e-12);
  EXPECT_TRUE(speeds("", "").empty());
  const std::vector<double> list =
      speeds("SUBCASE 1\nSPEED(LIST) = 5\n", "VSPEED,5,,10.,20.\nVSPEED1,5,KMH,36.,36.,2\nVSPEED,6,,99.\n");
  ASSERT_EQ(list.size(), 5u);
  const double expect[] = {10, 20, 10, 20, 30};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(list[k], expect[k], 1e-12) << k;

  for (const char* bad : {"SPEED = FAST\n", "SPEED = 20 KNOTS\n", "SPEED(LIST) = 3\n", "SPEED = -5.\n"}) {
    const auto r = read(bad, "");
    EXPECT_THROW(tyre::subcase_speeds(r.deck, *r.deck.case_control.effective_subcases().front()),
                 std::invalid_argument)
        << bad;
  }
}

}  // namespace
}  // namespace cvm::test
