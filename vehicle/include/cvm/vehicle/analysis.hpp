#pragma once
// The analyses a vehicle deck can be written for (`cvm vehicle build --analysis NAME`), and the
// executive and case control of each (docs/vehicle.md "Analyses"). The bulk data is the same for
// every analysis; the [analysis] table of the description sets speeds, frequencies, the excited
// wheel and damping.
#include <string>
#include <vector>

#include "cvm/vehicle/model.hpp"
#include "cvm/vehicle/toml_source.hpp"

namespace cvm::vehicle {

/// modes: SOL 103 real modes. complex: SOL 110 complex modes at `speed_kmh`. campbell: SOL 110
/// over the speed range (SPEED(LIST), VSPEED1). runout: SOL 111 frequency response to the run-out
/// of one wheel at `speed_kmh`; runout_direct: the same by SOL 108 (PARAM,G instead of modal
/// damping). runout_speed: SOL 111 speed-consistent run-out response over the speed range
/// (f = n V / (2 pi R_e), PHYSICS.md (15)). road: SOL 108 random response (PARAM,G) to an ISO 8608 road
/// under every tyre at `speed_kmh` (ROAD card, RANDOM; PHYSICS.md (16)): seat acceleration PSD,
/// RMS and ISO 2631-1 weighted RMS.
const std::vector<std::string>& analysis_names();

/// The settings of [analysis] the dynamic analyses use (SI units as in the deck, speeds km/h).
struct AnalysisSettings {
  std::string name = "modes";
  double f_min = 0.2, f_max = 30.0;  ///< residual real modes of SOL 103 (Hz)
  double basis_max = 60.0;            ///< modal basis of SOL 110/111 (Hz), rigid-body modes included
  double speed_kmh = 80.0;
  double speed_min_kmh = 60.0, speed_max_kmh = 110.0, speed_step_kmh = 2.5;
  double frf_min = 0.1, frf_max = 20.0, frf_step = 0.1;  ///< Hz
  std::string runout_wheel = "front_axle left";
  double runout_mm = 1.0;
  int runout_order = 1;
  double structural_damping = 0.04;  ///< PARAM,G of runout_direct (about 2 % of critical at resonance)
  double modal_damping = 0.02;       ///< fraction of critical of every mode in the modal solutions
  std::string road_class = "B";      ///< ISO 8608 class of the road analysis
  std::string road_tracks = "independent";  ///< left/right tracks: same or independent
  double road_min = 0.5, road_max = 30.0, road_step = 150;  ///< road analysis: FREQ2 first, last (Hz), log intervals
};
AnalysisSettings read_analysis(const Source& analysis, const std::string& name);

/// Executive and case control through BEGIN BULK, and the analysis' own bulk cards (EIGRL of the
/// modal basis, EIGC, FREQ1, VSPEED1, RUNOUT, PARAM,G). `cab_seat`: the FE cab's seat grid (0:
/// none); `superelements`: false writes the unreduced deck (no part subcases).
struct AnalysisDeck {
  std::string case_control;
  std::string bulk;
};
AnalysisDeck analysis_deck(const AnalysisSettings& a, const std::string& title, int cab_seat, bool recover_frame,
                           bool superelements, const std::vector<TyreRef>& tyres);

}  // namespace cvm::vehicle
