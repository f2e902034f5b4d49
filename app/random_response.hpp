#pragma once
// Random response on a frequency response (SOL 108/111), PHYSICS.md (16), docs/random_response.md.
// Inputs: case control RANDOM = SID selecting either Nastran's RANDPS cards (S_jk(f) = (X + iY)
// G(f), G a TABRND1, between the loads of subcases J and K) or the cvm ROAD card (an ISO 8608 road
// under the wheels of a vehicle at speed V0, S_jk = G_z(f) e^{-i w (tau_j - tau_k)} gamma_jk(f)).
// A ROAD subcase is expanded before the solve into one subcase per wheel with a unit road
// displacement (enforced on the road grid, or the equivalent tyre force (KZ + i w CZ) when the
// road end is ground, quarter_car.md "Equivalence"); those subcases carry the case-control marker
// CVMROADINPUT = "<subcase> <wheel index>" so the plan can be rebuilt from the expanded deck.
// Output: S_out(f) = sum_jk H_j S_jk conj(H_k) per requested point/component, RMS = sqrt(trapezoid
// integral of S_out df) and the zero-crossing rate N0 = sqrt(int f^2 S df / int S df).
#include <Eigen/Dense>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "cvm/bulk_parser/deck.hpp"
#include "dynamic_tables.hpp"
#include "output_files.hpp"
#include "sol103.hpp"
#include "sol108.hpp"

namespace cvm::app {

/// The cross-spectral matrix of the inputs of one random group at a frequency.
struct RandomGroup {
  int random_sid = 0;
  int subcase = 0;                 ///< the subcase the results are labelled with
  std::vector<int> inputs;         ///< subcase id of each input j
  bool road = false;
  // RANDPS form: S_jk = sum (X + iY) G(f) over the cards; lower triangle = conjugate.
  struct Term {
    std::size_t j = 0, k = 0;
    std::complex<double> xy;
    std::optional<DynamicTable> g;  ///< nullopt: G = 1
  };
  std::vector<Term> terms;
  // ROAD form.
  double gd_n0 = 0.0;                   ///< ISO 8608 class mean G_d(n0) in m^3 (studies/road_psd.hpp), 0 with a table
  double metres = 1.0;                  ///< metres per deck length unit (PARAM,CVMLUNIT)
  std::optional<DynamicTable> profile;  ///< measured G_d(n), deck units
  double speed = 0.0;                   ///< deck length unit per second
  std::vector<double> tau;              ///< delay of each input (s)
  std::vector<char> track;              ///< 'L' / 'R'
  std::string lr = "SAME";
  std::optional<DynamicTable> coherence;

  /// The road's temporal displacement PSD G_z(f) = G_d(f/V)/V (deck length^2 per Hz).
  double road_psd(double f) const;
  Eigen::MatrixXcd matrix(double f) const;
};

struct RandomPlan {
  bulk::Deck deck;  ///< with `expanded`: the deck to solve (ROAD subcases expanded); else empty
  bool expanded = false;
  std::vector<RandomGroup> groups;
  std::vector<std::string> errors;    ///< "file:line: error: ..."
  std::vector<std::string> warnings;  ///< "file:line: warning: ..."
};

/// Reads the RANDOM selections of `deck`; expands ROAD subcases (unless already expanded).
RandomPlan plan_random_response(const bulk::Deck& deck);

/// One response PSD curve.
struct RandomCurve {
  int subcase = 0, point = 0, component = 0;
  std::string quantity;  ///< DISPLACEMENT, VELOCITY, ACCELERATION
  std::vector<double> f, psd;
  double rms = 0.0, n0 = 0.0;
};

/// The PSD curves of every group for the DISPLACEMENT/VELOCITY/ACCELERATION requests of its
/// subcase (components whose PSD is zero at every frequency are left out). Throws std::runtime_error when an input subcase is missing or its frequencies differ.
std::vector<RandomCurve> random_response_curves(const bulk::Deck& deck, const RandomPlan& plan,
                                                const FrequencyResponseOutcome& outcome);

/// Adds <stem>_psd.csv and <stem>_rms.csv to `files` and returns the f06 tables (empty text and
/// no files when the deck has no RANDOM).
std::string add_random_response_files(const bulk::Deck& deck, const FrequencyResponseOutcome& outcome,
                                      const std::string& stem, OutputFiles& files);

/// `cvm run` of SOL 108/111 with the random plan: errors stop the run before the solve.
int run_frequency_response_command(const std::string& deck_path, const std::string& out_dir, const bulk::Deck& deck,
                                   int sol, const Sol103Options& options);

}  // namespace cvm::app
