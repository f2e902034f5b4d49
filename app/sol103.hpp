#pragma once
// The SOL 103 solution sequence on the residual structure: per subcase, assemble, reduce
// (g -> n -> f -> a), solve the real eigenproblem, recover the requested mode shapes, and the
// grid point weight (PARAM,GRDPNT). Produces values only; app/sol103_f06.cpp prints them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/modal/real_eigen_summary.hpp"
#include "cvm/postproc/results.hpp"
#include "cvm/superelements/real_modes_problem.hpp"
#include "eigenpair_checks.hpp"
#include "extseout.hpp"

namespace cvm::app {

/// Wall-clock seconds per stage, summed over subcases.
struct StageTimes {
  double read = 0.0;
  double assemble = 0.0;
  double reduce = 0.0;
  double eigen = 0.0;
  double output = 0.0;
  double modes_vtu = 0.0;  ///< of `output`: building the SOL 103 <stem>_modes.vtu text
};

/// The results of one subcase.
struct SubcaseModes {
  int subcase = 1;
  std::string method;                 ///< "EIGRL 10"
  int g_size = 0;
  int a_size = 0;
  std::vector<se::AutoSpcReport> autospc;
  std::vector<std::string> notes;     ///< method mapping notes, reduction warnings, no modes in range
  postproc::RealModesTable table;
  std::optional<postproc::RealEigenvectors> vectors;  ///< DISPLACEMENT = ALL or SET n
  std::vector<postproc::RealEigenvectors> interior_vectors;  ///< recovered inside part superelements
  /// The mode shapes of every residual grid and of the grids of parts whose interior is recovered,
  /// as a ParaView .vtu document (mode_shapes_vtu.hpp), the first Sol103Options::vtu_modes modes;
  /// set for the first residual subcase with DISPLACEMENT output (ALL, SET n or PLOT), else empty.
  std::string modes_vtu;
  modal::RealEigenSummary summary;   ///< of the Lanczos run (also when `dense` replaced its modes)
  bool dense = false;                ///< the small a-set was solved densely (see dense_modes.hpp)
  EigenpairChecks checks;            ///< residual, M-orthonormality and Sturm checks (eigenpair_checks.hpp)
};

/// How one part superelement was obtained, for the run summary and the f06 statistics table.
struct ComponentReport {
  int seid = 0;
  std::string method;  ///< CRAIG-BAMPTON or GUYAN
  int g_size = 0, f_size = 0, b_size = 0, o_size = 0, q_size = 0;
  bool reused = false;     ///< read from the reduction cache
  bool external = false;   ///< SEBULK EXTERNAL, read from its .cvmse file
  std::string cache_file;  ///< entry read or written; empty without a cache
  double seconds = 0.0;
};

/// Options of the SOL 103 driver.
class ComponentMemory;

struct Sol103Options {
  std::filesystem::path cache_dir;  ///< reduction cache of part superelements; empty: none
  /// In-memory reductions in front of the cache (component_memory.hpp; `cvm study run`); none
  /// when null.
  ComponentMemory* memory = nullptr;
  std::filesystem::path deck_dir = ".";  ///< folder of the deck (external superelement files)
  /// Mode shapes written to <stem>_modes.vtu (0: all). Issue 8 asks for "the first 20 mode shapes";
  /// the f06, CSV and JSON keep every mode.
  int vtu_modes = 20;
};

/// The whole run: results, or the fatal messages that stopped it.
struct Sol103Outcome {
  std::vector<ComponentReport> components;  ///< part superelements, in SEID order
  std::vector<SubcaseModes> subcases;
  std::optional<postproc::GridPointWeight> weight;
  std::optional<ExtseoutExport> extseout;  ///< EXTSEOUT: the a-set matrices punched, no eigen solution
  std::vector<std::string> errors;  ///< Nastran-like fatal messages; the run produced no results
  std::vector<std::string> warnings;  ///< model-check warnings of the assembly (shell geometry ...)
  std::vector<std::string> user_warnings;  ///< USER WARNING messages printed first in the f06 (set by the caller)
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// The eigenvalue table of `modes` (generalized mass and stiffness included).
postproc::RealModesTable modes_table(int subcase, const modal::RealModes& modes);

/// An eigenvector table entry headed by `row` (mode number, eigenvalue, cycles), no points yet.
inline postproc::RealEigenvector eigenvector_of(const postproc::RealModeRow& row) {
  postproc::RealEigenvector v;
  v.mode = row.mode;
  v.eigenvalue = row.eigenvalue;
  v.cycles = row.cycles;
  return v;
}

/// Runs SOL 103 on a read, cross-referenced deck: part superelements (BEGIN SUPER) are reduced
/// first (part_superelements.hpp), then the residual structure is solved per subcase.
Sol103Outcome run_sol103(const bulk::Deck& deck, StageTimes& times, const Sol103Options& options = {});

/// The message for a singular factorization of K_aa - sigma M_aa, naming the DOF (Nastran's
/// MAXRATIO fatal), e.g. for a mechanism with PARAM,AUTOSPC,NO. `autospc`: PARAM,AUTOSPC was on,
/// so the advice is about mechanisms AUTOSPC cannot see.
std::string singular_factorization_message(const modal::RealEigenSummary& summary,
                                           const se::RealModesProblem& problem,
                                           const se::DofMap& dofs, double max_ratio, bool autospc);

/// True when DISPLACEMENT asks for mode shapes in any form (ALL, a SET, PRINT or PLOT), not NONE:
/// the mode shapes are then also written for ParaView.
bool displacement_requested(const bulk::CaseControl& cc, const bulk::Subcase& subcase);

/// The points to print for `request` = ALL | NONE | SET id (DISPLACEMENT by default; SPCFORCES,
/// OLOAD); empty optional for NONE, PLOT only, or no request.
std::optional<std::vector<int>> requested_points(const bulk::CaseControl& cc,
                                                 const bulk::Subcase& subcase,
                                                 const se::DofMap& dofs,
                                                 std::string_view request = "DISPLACEMENT");

}  // namespace cvm::app
