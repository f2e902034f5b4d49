// RANDPS, RANDT1, TABRND1 and ROAD (cards/random.hpp): typed fields through random_cards, field
// errors at file:line with the card and field, cross-reference errors, and the cards written back
// verbatim (they are kept in the bulk data's verbatim list, not counted as unsupported).
#include <gtest/gtest.h>

#include "cvm/bulk_parser/cards/random.hpp"
#include "cvm/bulk_parser/cross_reference.hpp"
#include "cvm/bulk_parser/deck.hpp"
#include "cvm/bulk_parser/deck_summary.hpp"

namespace cvm::bulk {
namespace CVM_TEST_NS {

ReadResult read(const std::string& bulk_data) {
  ReadResult r = read_deck_text("rand.bdf", "SOL 108\nCEND\nBEGIN BULK\nGRID,1,,0.,0.,0.\n" + bulk_data + "ENDDATA\n", ".");
  if (!r.diagnostics.has_errors()) cross_reference_deck(r.deck, r.diagnostics);
  return r;
}

std::string messages(const ReadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics.diagnostics()) s += format_diagnostic(d) + "\n";
  return s;
}

TEST(RandomCards, FieldsReadBack) {
  const auto r = read("RANDPS,5,1,2,0.5,-0.25,7\nRANDT1,5,10,0.,2.\nTABRND1,7,LOG,LOG\n,1.,0.1,10.,0.001,ENDT\n"
                      "TABLED1,8\n,0.,1.,10.,1.,ENDT\nROAD,9,,8,22.5,GRID,COHER,8\n,1,L,1,R\n");
  ASSERT_FALSE(r.diagnostics.has_errors()) << messages(r);
  EXPECT_EQ(r.diagnostics.warning_count(), 0u) << messages(r);
  const RandomCards c = random_cards(r.deck.bulk);
  ASSERT_EQ(c.randps.size(), 1u);
  EXPECT_EQ(c.randps[0].j, 1);
  EXPECT_EQ(c.randps[0].k, 2);
  EXPECT_EQ(c.randps[0].x, 0.5);
  EXPECT_EQ(c.randps[0].y, -0.25);
  EXPECT_EQ(c.randps[0].tid, 7);
  ASSERT_EQ(c.randt1.size(), 1u);
  EXPECT_EQ(c.randt1[0].n, 10);
  ASSERT_EQ(c.tabrnd1.size(), 1u);
  EXPECT_EQ(c.tabrnd1[0].xaxis, "LOG");
  EXPECT_EQ(c.tabrnd1[0].y, (std::vector<double>{0.1, 0.001}));
  ASSERT_EQ(c.roads.size(), 1u);
  const Road& road = c.roads[0];
  EXPECT_EQ(road.table, 8);
  EXPECT_EQ(road.v.value_or(0.0), 22.5);
  EXPECT_EQ(road.kind, "GRID");
  EXPECT_EQ(road.lr, "COHER");
  EXPECT_EQ(road.tcoh, 8);
  ASSERT_EQ(road.wheels.size(), 2u);
  EXPECT_EQ(road.wheels[1].track, "R");
  EXPECT_EQ(summarize(r.deck, r.diagnostics).unsupported, 0u);
  const std::string written = write_deck(r.deck, FieldFormat::Small);
  EXPECT_NE(written.find("RANDPS,5,1,2,0.5,-0.25,7"), std::string::npos) << written;
  EXPECT_NE(written.find("ROAD,9,,8,22.5,GRID,COHER,8"), std::string::npos) << written;
}

TEST(RandomCards, FieldErrorsNameTheLineAndField) {
  const std::pair<std::string, std::string> cases[] = {
      {"RANDPS,5,2,1,1.,0.\n", "rand.bdf:5: error: RANDPS 5 field 3 (K): must be >= J"},
      {"RANDPS,5,1,1,1.,0.5\n", "rand.bdf:5: error: RANDPS 5 field 4 (X): an auto-spectrum"},
      {"RANDT1,5,0,0.,1.\n", "rand.bdf:5: error: RANDT1 5 field 2 (N): must be > 0"},
      {"TABRND1,7,LOG\n,0.,1.,2.,1.,ENDT\n", "(f): frequencies must be >= 0 (> 0 on a LOG axis)"},
      {"ROAD,9,Q,,20.,GRID\n,1,L\n", "rand.bdf:5: error: ROAD 9 field 2 (CLASS): 'Q' is not an ISO 8608 class"},
      {"ROAD,9,B,3,20.,GRID\n,1,L\n", "(TABLE): give exactly one of CLASS"},
      {"ROAD,9,B,,20.,GRID\n,1,X\n", "(TRACK): 'X' is not L or R"},
      {"ROAD,9,B,,20.,GRID,COHER\n,1,L\n", "(TCOH): LR = COHER needs TCOH"},
      {"ROAD,9,B\n", "at least one wheel"},
  };
  for (const auto& [text, message] : cases) {
    const auto r = read(text);
    EXPECT_TRUE(r.diagnostics.has_errors()) << text;
    EXPECT_NE(messages(r).find(message), std::string::npos) << text << "\n" << messages(r);
  }
}

TEST(RandomCards, CrossReferenceErrors) {
  const std::pair<std::string, std::string> cases[] = {
      {"RANDPS,5,1,1,1.,0.,77\n", "77"},
      {"ROAD,9,B,,20.,TYRE\n,3,L\n", "rand.bdf:5: error: ROAD 9 field 9 (ID): TYRE 3 is not defined"},
      {"ROAD,9,B,,20.,GRID\n,2,L\n", "GRID 2"},
      {"ROAD,9,,44,20.,GRID\n,1,L\n", "44"},
  };
  for (const auto& [text, message] : cases) {
    const auto r = read(text);
    EXPECT_TRUE(r.diagnostics.has_errors()) << text;
    EXPECT_NE(messages(r).find(message), std::string::npos) << text << "\n" << messages(r);
  }
}

}  // namespace CVM_TEST_NS
}  // namespace cvm::bulk
