// Bad [analysis] values of the dynamic analyses (vehicle/src/analysis.cpp) name the key, and
// `cvm vehicle build --analysis` accepts only the analyses it knows.
#include <gtest/gtest.h>

#include <sstream>

#include <string>

#include "cvm/vehicle/analysis.hpp"
#include "cvm/vehicle/build.hpp"
#include "cvm/vehicle/description.hpp"
#include "vehicle_test_support.hpp"

namespace cvm::vehicle::test {
namespace CVM_TEST_NS {

class AnalysisErrors : public TruckCopy {
 protected:
  /// The message of building a variant of truck.toml with `analysis_table` for `analysis`.
  std::string error_of(const std::string& analysis_table, const std::string& analysis) {
    const fs::path v = truck() / "bad_analysis.toml";
    write_text(v, "base = \"truck.toml\"\n[analysis]\n" + analysis_table);
    BuildOptions o;
    o.analysis = analysis;
    try {
      build_vehicle(load_description(v), o);
    } catch (const VehicleError& e) {
      return e.what();
    }
    ADD_FAILURE() << analysis_table << " built without an error";
    return {};
  }
};

TEST_F(AnalysisErrors, FrequencyListMustStartAboveZero) {
  const std::string e = error_of("frf_hz = [0.0, 20.0, 0.1]\n", "runout");
  EXPECT_NE(e.find("bad_analysis.toml:3: analysis.frf_hz: needs [first, last, step] in Hz with 0 < first < last"),
            std::string::npos)
      << e;
}

TEST_F(AnalysisErrors, SpeedRangeNeedsAPositiveStep) {
  const std::string e = error_of("speed_range_kmh = [60.0, 110.0, 0.0]\n", "campbell");
  EXPECT_NE(e.find("analysis.speed_range_kmh: needs [first, last, step] with 0 < first <= last and step > 0"),
            std::string::npos)
      << e;
}

TEST_F(AnalysisErrors, UnknownRunoutWheelListsTheWheels) {
  const std::string e = error_of("runout_wheel = \"front_axle middle\"\n", "runout");
  EXPECT_NE(e.find("runout_wheel = 'front_axle middle' is not a wheel of this vehicle ('front_axle left', "
                   "'front_axle right', 'rear_axle left', 'rear_axle right'"),
            std::string::npos)
      << e;
}

TEST_F(AnalysisErrors, ModalDampingMustBeAFractionOfCritical) {
  const std::string e = error_of("modal_damping = 1.5\n", "complex");
  EXPECT_NE(e.find("analysis.modal_damping: must be a fraction of critical in [0, 1)"), std::string::npos) << e;
}

TEST_F(AnalysisErrors, RoadClassAndTracksAreChecked) {
  EXPECT_NE(error_of("road_class = \"K\"\n", "road").find("analysis.road_class: must be an ISO 8608 class letter A to H"),
            std::string::npos);
  EXPECT_NE(error_of("road_tracks = \"coherent\"\n", "road").find("analysis.road_tracks: must be \"same\""),
            std::string::npos);
  EXPECT_NE(error_of("road_hz = [0.5, 30.0, 0.1]\n", "road").find("analysis.road_hz: needs [first, last, intervals]"),
            std::string::npos);
}

TEST_F(AnalysisErrors, RoadAnalysisDrivesEveryTyre) {
  BuildOptions o;
  o.analysis = "road";
  const BuiltVehicle v = build_vehicle(load_description(truck() / "truck.toml"), o);
  EXPECT_NE(v.deck.find("RANDOM = 8"), std::string::npos);
  EXPECT_NE(v.deck.find("SPEED = 80 KMH"), std::string::npos);
  const std::size_t road = v.deck.find("\nROAD");
  ASSERT_NE(road, std::string::npos);
  // The card and its continuation lines (any field format), then its whitespace-separated fields.
  std::string card = v.deck.substr(road + 1, v.deck.find('\n', road + 1) - road - 1);
  for (std::size_t at = v.deck.find('\n', road + 1); at != std::string::npos;) {
    const std::size_t end = v.deck.find('\n', at + 1);
    const std::string line = v.deck.substr(at + 1, end - at - 1);
    if (line.empty() || (line[0] != ' ' && line[0] != '+' && line[0] != '*' && line[0] != ',')) break;
    card += "\n" + line;
    at = end;
  }
  std::istringstream fields(card);
  int left = 0, right = 0;
  bool indep = false;
  for (std::string f; fields >> f;) {
    left += f == "L";
    right += f == "R";
    indep = indep || f == "INDEP";
  }
  EXPECT_TRUE(indep) << card;
  EXPECT_EQ(left, 2) << card;
  EXPECT_EQ(right, 2) << card;
}

TEST_F(AnalysisErrors, EveryAnalysisBuildsWithTheDefaults) {
  for (const std::string& a : analysis_names()) {
    BuildOptions o;
    o.analysis = a;
    const BuiltVehicle v = build_vehicle(load_description(truck() / "truck.toml"), o);
    EXPECT_NE(v.deck.find("BEGIN BULK"), std::string::npos) << a;
  }
}

}  // namespace CVM_TEST_NS
}  // namespace cvm::vehicle::test
