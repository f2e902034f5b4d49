#pragma once
// Residual assembly (DESIGN.md pipeline, PHYSICS.md (5)): the residual structure's own elements
// plus every reduced component, whose [u_b; q] rows land on the residual DOFs its boundary
// points are connected to and on the scalar points that carry its modal coordinates.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cvm/bulk_parser/bulk_data.hpp"
#include "cvm/postproc/results.hpp"
#include "cvm/superelements/assembled_model.hpp"
#include "cvm/superelements/dynamic_matrices.hpp"
#include "part_superelements.hpp"
#include "sol108.hpp"

namespace cvm::app {

/// The residual bulk data with the automatic modal scalar points of `parts` added. Returns
/// `deck_bulk` itself when no part needs them, else a copy kept in `storage`.
const bulk::BulkData& residual_bulk(const bulk::BulkData& deck_bulk, const std::vector<PartSuperelement>& parts,
                                    bulk::BulkData& storage);

/// Residual g-set index of each row of a part's reduced matrices; problems go to `errors`.
std::vector<int> component_rows(const se::AssembledModel& residual, const PartSuperelement& part,
                                std::vector<std::string>& errors);

/// Adds every part's reduced K and M into the residual's g-set matrices.
void add_components(se::AssembledModel& residual, const std::vector<PartSuperelement>& parts,
                    std::vector<std::string>& errors);

/// Adds every part's reduced viscous damping B and structural damping K4 into the p-set
/// matrices of the residual (p-set index = g-set index of `residual`; dynamic_matrices.hpp).
void add_component_damping(se::DynamicMatrices& p, const se::AssembledModel& residual,
                           const std::vector<PartSuperelement>& parts, std::vector<std::string>& errors);

/// Per part named by a CENTRIF SE card of `bulk`: its reduced lateral inertia M r_y (the
/// kLateralInertiaLoadId column) as a p-set vector of the residual, for
/// tyre::boundary_speed_terms. A named part whose component lacks the column (an external
/// .cvmse file) is an error in `errors`; ids that are not parts are left to that function.
std::map<int, Eigen::VectorXcd> part_lateral_inertia(const bulk::BulkData& bulk,
                                                     const std::vector<PartSuperelement>& parts,
                                                     const se::AssembledModel& residual, const se::DynamicMatrices& p,
                                                     std::vector<std::string>& errors);

/// The displacements of a part's recovery points for residual mode shapes `phi_g` (residual
/// g-set, one column per row of `table`), PHYSICS.md (6), labelled SUPERELEMENT seid.
postproc::RealEigenvectors part_interior_vectors(const PartSuperelement& part, const se::AssembledModel& residual,
                                                 const postproc::RealModesTable& table, const Eigen::MatrixXd& phi_g);

/// The frequency response at a part's recovery points from the residual p-set responses `u_p`
/// (index = g-set index of `residual`), PHYSICS.md (6) applied to the real and imaginary parts.
/// `keep`, when set, limits the recovery to the points it accepts (the output requests): a part
/// may hold recovery rows for every grid (its own DISPLACEMENT = ALL, for mode shapes) while a
/// frequency response prints a few, and recovering them all costs rows x (b + q) per frequency.
PartFrequencyResponse part_frequency_response(const PartSuperelement& part, const se::AssembledModel& residual,
                                              const std::vector<Eigen::VectorXcd>& u_p,
                                              const std::function<bool(int point)>& keep = {});

}  // namespace cvm::app
