#pragma once
// Random response input (docs/random_response.md): Nastran's RANDPS, RANDT1 and TABRND1 (MSC QRG
// field layouts) and the cvm extension ROAD, a road-roughness input of ISO 8608 (PHYSICS.md (16))
// driving the wheels of a vehicle with the wheelbase delay. Case control RANDOM = SID selects
// either the RANDPS cards or the ROAD card of that SID.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cvm/bulk_parser/bulk_data.hpp"
#include "cvm/bulk_parser/card_base.hpp"

namespace cvm::bulk {

/// RANDPS SID J K X Y TID: S_jk(f) = (X + iY) G(f) between the loads of subcases J and K
/// (J = K: auto-spectrum, Y = 0); TID a TABRND1 (0/blank: G = 1).
struct Randps {
  static constexpr std::string_view card_name = "RANDPS";
  int sid = 0;
  int j = 0, k = 0;
  double x = 0.0, y = 0.0;
  int tid = 0;
  CardOrigin origin;
  bool operator==(const Randps&) const = default;
};

/// RANDT1 SID N T0 TMAX: time lags of the autocorrelation (read; not computed by cvm).
struct Randt1 {
  static constexpr std::string_view card_name = "RANDT1";
  int sid = 0;
  int n = 0;
  double t0 = 0.0, tmax = 0.0;
  CardOrigin origin;
  bool operator==(const Randt1&) const = default;
};

/// TABRND1 ID XAXIS YAXIS FLAT / f1 g1 f2 g2 ... ENDT: a PSD against frequency, interpolated on
/// LINEAR or LOG axes (as TABLED1; FLAT = 1 holds the end values outside the table).
struct Tabrnd1 {
  static constexpr std::string_view card_name = "TABRND1";
  int id = 0;
  std::string xaxis = "LINEAR";
  std::string yaxis = "LINEAR";
  std::optional<int> flat;
  std::vector<double> x, y;
  CardOrigin origin;
  bool operator==(const Tabrnd1&) const = default;
};

/// One wheel a ROAD drives: a TYRE id (KIND TYRE) or a road grid (KIND GRID), on track L or R.
struct RoadWheel {
  int id = 0;
  std::string track;  ///< "L" or "R"
  bool operator==(const RoadWheel&) const = default;
};

/// ROAD SID CLASS TABLE V KIND LR TCOH / ID1 TRK1 ID2 TRK2 ... (cvm extension, docs/cards.md
/// "Rolling-vehicle cards"): the road profile of ISO 8608 class CLASS (A-H, geometric mean) or
/// the TABLED1 TABLE of a measured spatial PSD G_d(n); speed V (blank: case control SPEED); KIND
/// TYRE or GRID says what the IDs are; LR SAME, INDEP or COHER (TCOH: TABLED1 gamma(n)) relates
/// the left and right tracks.
struct Road {
  static constexpr std::string_view card_name = "ROAD";
  int sid = 0;
  std::string road_class;  ///< "A".."H" or empty
  int table = 0;           ///< TABLED1 of G_d(n), 0 with a class
  std::optional<double> v;
  std::string kind = "TYRE";
  std::string lr = "SAME";
  int tcoh = 0;
  std::vector<RoadWheel> wheels;
  CardOrigin origin;
  bool operator==(const Road&) const = default;
};

/// The random-response cards of one bulk section, typed. The card registry reads these cards
/// (checking every field: errors name file:line, card and field) and keeps them verbatim in
/// BulkData::unsupported, so this family does not change the BulkData layout (a header every
/// module includes); random_cards re-reads the typed form from there.
struct RandomCards {
  std::vector<Randps> randps;
  std::vector<Randt1> randt1;
  std::vector<Tabrnd1> tabrnd1;
  std::vector<Road> roads;
};
RandomCards random_cards(const BulkData& b);

}  // namespace cvm::bulk
