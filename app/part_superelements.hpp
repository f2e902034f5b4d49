#pragma once
// PART superelements (BEGIN SUPER = n) of a deck: which subcase drives each part (SUPER = n, or a
// case SET holding n), its boundary (SECONCT pairs and, with SEBULK METHOD AUTO or no SEBULK,
// part grids coincident with residual grids and scalar points of the same id), its modal DOFs
// (QSET scalar points, or automatic ones when the part has an EIGRL but no QSET), and its
// Craig-Bampton or Guyan reduction into a ReducedComponent (PHYSICS.md (4)-(6)).
#include <optional>
#include <string>
#include <vector>

#include <filesystem>

#include "cvm/bulk_parser/deck.hpp"
#include "cvm/superelements/reduced_component.hpp"
#include "part_plan.hpp"
#include "sol103.hpp"

namespace cvm::app {

/// A part point and the residual point it is (boundary grids, connected scalar points).
struct PartConnection {
  int part_point = 0;
  int residual_point = 0;
};

/// One reduced part, ready for residual assembly.
struct PartSuperelement {
  int seid = 0;
  const bulk::Subcase* subcase = nullptr;  ///< the subcase that applies to this part
  int subcase_id = 1;                      ///< printed on its pages
  se::ReducedComponent component;
  std::vector<PartConnection> connections;  ///< every boundary point and modal scalar point
  std::vector<int> modal_residual_points;   ///< residual SPOINT of each kept mode
  std::optional<SubcaseModes> fixed_interface;  ///< the fixed-interface eigenvalue table
  std::vector<std::string> notes;
  std::vector<int> recovery_points;  ///< interior points whose displacements are printed
  double seconds = 0.0;
  bool reused = false;             ///< read from the reduction cache (or memory) instead of reduced
  bool from_memory = false;        ///< taken from the in-memory layer (component_memory.hpp)
  bool external = false;           ///< SEBULK EXTERNAL: read from its .cvmse file
  std::filesystem::path cache_file;  ///< the cache entry used or written (empty: no cache)
  /// The part's bulk data and the SPC/MPC sets of its subcase (static interior recovery
  /// reassembles it); bulk is nullptr for SEBULK EXTERNAL superelements.
  const bulk::BulkData* bulk = nullptr;
  std::optional<int> spc_id, mpc_id;
};

struct PartsOutcome {
  std::vector<PartSuperelement> parts;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// First id of the automatic modal scalar points of superelement `seid` (cvm rule: 90,000,000 +
/// 10,000 seid + mode number) used when the part has no QSET.
int automatic_modal_point(int seid, int mode);

/// Reduces every part of the deck, or reads its reduction from the cache in `cache_dir` (empty:
/// no cache) when its content hash is there. Stops at the first part with errors.
/// SEBULK EXTERNAL superelements are read from their .cvmse files (external_superelements.hpp),
/// relative to `deck_dir`. `only`: reduce that part alone (cvm reduce --se n). `memory`: reductions
/// kept in memory for the process (component_memory.hpp), looked up before the cache.
PartsOutcome reduce_parts(const bulk::Deck& deck, StageTimes& times, const std::filesystem::path& cache_dir,
                          const std::filesystem::path& deck_dir, std::optional<int> only = std::nullopt,
                          ComponentMemory* memory = nullptr);

/// The fixed-interface eigenvalue table stored in a component (labelled SUPERELEMENT seid).
SubcaseModes fixed_interface_table(const se::ReducedComponent& component, int subcase_id);

/// One report line per part (how it was obtained), for the run summary and the f06 statistics table.
ComponentReport component_report(const PartSuperelement& part);

/// Subcases of the residual structure: those without SUPER, or whose SUPER selects 0.
std::vector<const bulk::Subcase*> residual_subcases(const bulk::CaseControl& cc);

/// Prints one line per part (how it was obtained) to stdout, for the run summaries.
void print_component_reports(const std::vector<ComponentReport>& components);

/// True when the deck has part superelements or SEBULK EXTERNAL ones.
bool has_superelements(const bulk::Deck& deck);

}  // namespace cvm::app
