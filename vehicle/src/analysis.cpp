#include "cvm/vehicle/analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cvm/vehicle/build.hpp"
#include "cvm/vehicle/card_text.hpp"

namespace cvm::vehicle {

namespace {

// Case-control and bulk ids of the analysis cards.
constexpr int kBasisMethod = 2, kComplexMethod = 3, kFrequencies = 4, kRunout = 5, kSpeeds = 6, kDamping = 7,
              kRoad = 8;
constexpr int kWheelSet = 22;

std::string solution_of(const std::string& name) {
  if (name == "modes") return "103";
  if (name == "complex" || name == "campbell") return "110";
  if (name == "runout_direct" || name == "road") return "108";
  return "111";
}

std::string subtitle_of(const AnalysisSettings& a) {
  if (a.name == "modes") return "REAL MODES OF THE COMPLETE VEHICLE";
  if (a.name == "complex") return fmt::format("COMPLEX MODES AT {:g} KM/H", a.speed_kmh);
  if (a.name == "campbell") return fmt::format("COMPLEX MODES {:g} TO {:g} KM/H", a.speed_min_kmh, a.speed_max_kmh);
  if (a.name == "runout") return fmt::format("RUN-OUT FREQUENCY RESPONSE AT {:g} KM/H", a.speed_kmh);
  if (a.name == "runout_direct") return fmt::format("RUN-OUT DIRECT FREQUENCY RESPONSE AT {:g} KM/H", a.speed_kmh);
  if (a.name == "road")
    return fmt::format("ISO 8608 CLASS {} ROAD AT {:g} KM/H, {} TRACKS", a.road_class, a.speed_kmh,
                       a.road_tracks == "same" ? "IDENTICAL" : "INDEPENDENT");
  return fmt::format("SPEED-CONSISTENT RUN-OUT RESPONSE {:g} TO {:g} KM/H", a.speed_min_kmh, a.speed_max_kmh);
}

const TyreRef& excited_tyre(const AnalysisSettings& a, const std::vector<TyreRef>& tyres) {
  for (const TyreRef& t : tyres)
    if (t.role + " " + t.side == a.runout_wheel) return t;
  std::string known;
  for (const TyreRef& t : tyres) known += (known.empty() ? "" : ", ") + ("'" + t.role + " " + t.side + "'");
  throw VehicleError(fmt::format("[analysis] runout_wheel = '{}' is not a wheel of this vehicle ({}; tyre_cards = "
                                 "true is needed)", a.runout_wheel, known.empty() ? "no TYRE cards" : known));
}

}  // namespace

const std::vector<std::string>& analysis_names() {
  static const std::vector<std::string> names{"modes",         "complex",      "campbell", "runout",
                                              "runout_direct", "runout_speed", "road"};
  return names;
}

AnalysisSettings read_analysis(const Source& s, const std::string& name) {
  AnalysisSettings a;
  a.name = name;
  a.f_max = s.positive_or("max_frequency", a.f_max);
  a.f_min = s.number_or("min_frequency", a.f_min);
  a.basis_max = s.positive_or("basis_max_frequency", a.basis_max);
  a.speed_kmh = s.positive_or("speed_kmh", a.speed_kmh);
  const std::array<double, 3> range = s.vec3_or("speed_range_kmh", {a.speed_min_kmh, a.speed_max_kmh, a.speed_step_kmh});
  a.speed_min_kmh = range[0], a.speed_max_kmh = range[1], a.speed_step_kmh = range[2];
  if (!(a.speed_min_kmh > 0 && a.speed_max_kmh >= a.speed_min_kmh && a.speed_step_kmh > 0))
    s.fail("speed_range_kmh", "needs [first, last, step] with 0 < first <= last and step > 0");
  const std::array<double, 3> frf = s.vec3_or("frf_hz", {a.frf_min, a.frf_max, a.frf_step});
  a.frf_min = frf[0], a.frf_max = frf[1], a.frf_step = frf[2];
  if (!(a.frf_min > 0 && a.frf_max > a.frf_min && a.frf_step > 0))
    s.fail("frf_hz", "needs [first, last, step] in Hz with 0 < first < last and step > 0 (the vehicle is free in x: "
                     "0 Hz has no response)");
  a.runout_wheel = s.text_or("runout_wheel", a.runout_wheel);
  a.runout_mm = s.positive_or("runout_mm", a.runout_mm);
  a.runout_order = s.integer_or("runout_order", a.runout_order, 1);
  a.road_class = s.text_or("road_class", a.road_class);
  if (a.road_class.size() != 1 || a.road_class[0] < 'A' || a.road_class[0] > 'H')
    s.fail("road_class", "must be an ISO 8608 class letter A to H");
  a.road_tracks = s.text_or("road_tracks", a.road_tracks);
  if (a.road_tracks != "same" && a.road_tracks != "independent")
    s.fail("road_tracks", "must be \"same\" (one profile under both tracks) or \"independent\"");
  const std::array<double, 3> road = s.vec3_or("road_hz", {a.road_min, a.road_max, a.road_step});
  a.road_min = road[0], a.road_max = road[1], a.road_step = road[2];
  if (!(a.road_min > 0 && a.road_max > a.road_min && a.road_step >= 1 && a.road_step == std::floor(a.road_step)))
    s.fail("road_hz", "needs [first, last, intervals]: Hz with 0 < first < last and a whole number >= 1 of "
                      "logarithmic intervals (FREQ2)");
  a.structural_damping = s.number_or("structural_damping", a.structural_damping);
  if (a.structural_damping < 0) s.fail("structural_damping", "must be >= 0");
  a.modal_damping = s.number_or("modal_damping", a.modal_damping);
  if (a.modal_damping < 0 || a.modal_damping >= 1) s.fail("modal_damping", "must be a fraction of critical in [0, 1)");
  return a;
}

AnalysisDeck analysis_deck(const AnalysisSettings& a, const std::string& title, int cab_seat, bool recover_frame,
                           bool superelements, const std::vector<TyreRef>& tyres) {
  AnalysisDeck out;
  const bool modes = a.name == "modes", dynamic = !modes;
  const bool frf = a.name == "runout" || a.name == "runout_direct" || a.name == "runout_speed";
  // The road analysis is direct: its ROAD inputs enforce the tyres' road grids (SPCD, RLOAD1 TYPE
  // DISP), which SOL 108 solves and SOL 111 does not.
  const bool direct = a.name == "runout_direct" || a.name == "road";
  const bool modal = dynamic && !direct;
  std::string& s = out.case_control;
  s = fmt::format("SOL {}\nCEND\nTITLE = {}\nSUBTITLE = {}\nECHO = NONE\nSPC = 1\n", solution_of(a.name),
                  title.substr(0, 64), subtitle_of(a));
  if (superelements) {
    s += fmt::format("SUBCASE 1\n  LABEL = FRAME REDUCTION\n  SUPER = {}\n  METHOD = {}\n", kFrameSeid, kFrameSeid * 10);
    // The same part subcases in every analysis: their requests are part of the reduction's
    // content hash, so every analysis reuses the cached frame and cab.
    if (recover_frame) s += "  DISPLACEMENT = ALL\n";
    if (cab_seat > 0)
      // Every cab grid is recovered (the mode-shape VTU draws the cab; the residual requests
      // choose what the frequency responses print: the seat).
      s += fmt::format("SUBCASE {0}\n  LABEL = CAB REDUCTION\n  SUPER = {0}\n  METHOD = {1}\n  DISPLACEMENT = ALL\n",
                       kCabSeid, kCabSeid * 10);
    s += "SUBCASE 10\n  LABEL = VEHICLE\n  SET 99 = 0\n  SUPER = 99\n";
  } else {
    s += "SUBCASE 10\n  LABEL = VEHICLE (UNREDUCED)\n";
  }
  // Real modes: METHOD 1 (f_min .. f_max, the elastic modes). Dynamic analyses project on the
  // modal basis METHOD 2 (rigid-body modes included: the tyres hold y and yaw only through the
  // slip states, which are not in the real modes).
  s += fmt::format("  METHOD = {}\n", modes ? 1 : kBasisMethod);
  if (a.name == "complex" || a.name == "campbell") s += fmt::format("  CMETHOD = {}\n", kComplexMethod);
  const bool road = a.name == "road";
  if (a.name == "complex" || a.name == "runout" || a.name == "runout_direct" || road)
    s += fmt::format("  SPEED = {:g} KMH\n", a.speed_kmh);
  if (modal && a.modal_damping > 0) s += fmt::format("  SDAMPING = {}\n", kDamping);
  if (a.name == "campbell" || a.name == "runout_speed") s += fmt::format("  SPEED(LIST) = {}\n", kSpeeds);
  if (frf) {
    const TyreRef& t = excited_tyre(a, tyres);
    if (a.name != "runout_speed") s += fmt::format("  FREQUENCY = {}\n", kFrequencies);
    // The excited wheel centre and the seat (inside the cab superelement, recovered through the
    // cab subcase's DISPLACEMENT set; a residual grid in the unreduced deck).
    s += fmt::format("  DLOAD = {}\n  SET {} = {}", kRunout, kWheelSet, t.wheel_centre);
    s += cab_seat > 0 ? fmt::format(", {}\n", cab_seat) : "\n";
    s += fmt::format("  DISPLACEMENT(PHASE) = {0}\n  ACCELERATION(PHASE,PRINT,PUNCH) = {0}\n", kWheelSet);
  } else if (road) {
    // The road under every tyre (one unit-input subcase per wheel, docs/random_response.md); the
    // seat's acceleration PSD (a residual grid in the unreduced deck).
    if (tyres.empty())
      throw VehicleError("--analysis road needs TYRE cards (tyre_cards = true): the road drives the tyres");
    s += fmt::format("  FREQUENCY = {}\n  RANDOM = {}\n", kFrequencies, kRoad);
    if (cab_seat > 0) s += fmt::format("  SET {0} = {1}\n  ACCELERATION = {0}\n", kWheelSet, cab_seat);
    else s += "  ACCELERATION = ALL\n";
  } else {
    s += "  DISPLACEMENT = ALL\n";
  }
  s += "BEGIN BULK\n";

  std::string& b = out.bulk;
  b += "PARAM,GRDPNT,0\n";
  append_card(b, "EIGRL", {1, a.f_min, a.f_max});
  // Damping of the structure: viscous modal damping (SDAMPING, TABDMP1 CRIT) in the modal
  // solutions, so complex roots stay in conjugate pairs; PARAM,G in the direct FRF only (K (1 + i G)
  // in a complex eigen solution damps one root of each pair and undamps its mirror).
  if (direct && a.structural_damping > 0) append_card(b, "PARAM", {"G", a.structural_damping});
  if (modal && a.modal_damping > 0)
    append_card(b, "TABDMP1", {kDamping, "CRIT", Field(), Field(), Field(), Field(), Field(), Field(), 0.0,
                               a.modal_damping, 1000.0, a.modal_damping, "ENDT"});
  if (dynamic) {
    append_card(b, "EIGRL", {kBasisMethod, Field(), a.basis_max});
    // Complex roots: the dense Hessenberg method on the h-set, every root (ND blank).
    if (a.name == "complex" || a.name == "campbell") append_card(b, "EIGC", {kComplexMethod, "HESS", "MAX"});
  }
  if (a.name == "campbell" || a.name == "runout_speed") {
    const int n = static_cast<int>(std::floor((a.speed_max_kmh - a.speed_min_kmh) / a.speed_step_kmh + 1e-9));
    append_card(b, "VSPEED1", {kSpeeds, "KMH", a.speed_min_kmh, a.speed_step_kmh, n});
  }
  if (a.name == "runout" || a.name == "runout_direct") {
    const int n = static_cast<int>(std::lround((a.frf_max - a.frf_min) / a.frf_step));
    append_card(b, "FREQ1", {kFrequencies, a.frf_min, a.frf_step, n});
  }
  if (road) {
    // Logarithmic spacing (FREQ2): a constant fraction of the frequency, so the lightly damped
    // 1 Hz cab modes get as many points per half-power band as the 10 Hz axle modes.
    append_card(b, "FREQ2", {kFrequencies, a.road_min, a.road_max, static_cast<int>(a.road_step)});
    // ROAD SID CLASS TABLE V KIND LR TCOH, then (TYRE id, track) pairs; V blank: the SPEED.
    std::vector<Field> fields{kRoad, a.road_class, Field(), Field(), "TYRE", a.road_tracks == "same" ? "SAME" : "INDEP",
                              Field(), Field()};
    for (const TyreRef& t : tyres) {
      fields.emplace_back(t.tid);
      fields.emplace_back(t.side == "right" ? "R" : "L");
    }
    append_card(b, "ROAD", fields);
  }
  if (frf) {
    // RUNOUT SID TID ORDER E PHASE RE (RE blank: the tyre's loaded radius), E in m.
    const TyreRef& t = excited_tyre(a, tyres);
    append_card(b, "RUNOUT", {kRunout, t.tid, a.runout_order, a.runout_mm * 1e-3, 0.0});
  }
  return out;
}

}  // namespace cvm::vehicle
