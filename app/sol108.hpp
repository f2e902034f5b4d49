#pragma once
// SOL 108, direct frequency response. Per subcase: the p-set matrices (dynamic_matrices.hpp),
// the d-set of the SPC/MPC sets (reduce_to_d), the load P(f) of DLOAD = n at each frequency of
// FREQUENCY = n (frequency_loads.hpp), and per frequency the solve
//   [-w^2 M + i w B + K + i K4] u = P,   w = 2 pi f,   (PHYSICS.md (1))
// where K4 already holds G K of PARAM,G and the element GE K_e. One sparse LU per frequency
// (UMFPACK, complex_sparse_lu.hpp); the pattern analysis (ordering) is done once per subcase and
// reused across the sweep.
// Enforced motion (RLOAD TYPE DISP/VELO/ACCE on SPCD DOFs) is solved by partitioning: u_s is
// prescribed, the d-set load becomes P_d - A_ds(w) u_s with A = K + i K4 - w^2 M + i w B, and
// u_p = Phi u_d + Phi_s u_s. SPCFORCES gives q_s = A_sp u_p - P_s on the s-set.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/superelements/dof_map.hpp"
#include "sol103.hpp"

namespace cvm::app {

/// The response inside one part superelement (PHYSICS.md (6)): its recovery points (the
/// DISPLACEMENT request of the part's subcase), recovered from the residual response.
struct PartFrequencyResponse {
  int seid = 0;
  se::DofMap dofs;                  ///< the recovered points of the part
  std::vector<Eigen::VectorXcd> u;  ///< displacement at each frequency, rows of `dofs`
};

struct FrequencyResponseSubcase {
  int subcase = 1;
  int dload = 0;
  int frequency_set = 0;
  std::vector<double> frequencies;        ///< Hz
  /// A speed-consistent response (SOL 111 SPEED(LIST), speed_response.hpp): the forward speed of
  /// each frequency (deck length unit per second); empty otherwise.
  std::vector<double> speeds;
  std::vector<Eigen::VectorXcd> u;        ///< p-set displacement at each frequency
  se::DofMap dofs;                        ///< the p-set
  int d_size = 0;
  int held_dofs = 0;  ///< d-set DOFs without any K, M, B, K4 term, held at zero
  std::vector<int> s_dofs;  ///< p-set index of each constrained DOF (SPC, GRID PS, AUTOSPC)
  bool enforced = false;    ///< the load has enforced motion (TYPE DISP/VELO/ACCE)
  /// With SPCFORCES: the forces of constraint per frequency on the p-set (zero off the s-set).
  std::vector<Eigen::VectorXcd> spc_forces;
  std::vector<PartFrequencyResponse> parts;  ///< part superelements with recovery points
};

struct FrequencyResponseOutcome {
  std::vector<FrequencyResponseSubcase> subcases;
  std::vector<ComponentReport> components;  ///< part superelements, in SEID order
  std::vector<std::string> errors;  ///< deck problems, "file:line: error: ..."; nothing solved then
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// Runs the direct frequency response of every subcase of `deck`. Never throws for deck content.
/// `options`: the reduction cache and deck folder of part superelements (as SOL 103's).
FrequencyResponseOutcome solve_direct_frequency_response(const bulk::Deck& deck, const Sol103Options& options = {});

}  // namespace cvm::app
