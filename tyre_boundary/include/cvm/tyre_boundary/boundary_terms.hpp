#pragma once
#include <map>
// The rolling-vehicle boundary terms of PHYSICS.md (9)-(13) as p-set SpeedTerms: one slip-angle
// extra point per TYRE (straight-tangent lateral tyre, (10)-(11)), the vertical point contact
// (12), the wheel gyroscopics (13) and the CENTRIF centrifugal terms (9). docs/tyre_boundary.md
// gives every entry with its sign.
#include <vector>

#include "cvm/bulk_parser/bulk_data.hpp"
#include "cvm/bulk_parser/deck.hpp"
#include "cvm/bulk_parser/diagnostics.hpp"
#include "cvm/superelements/dynamic_matrices.hpp"
#include "cvm/superelements/speed_terms.hpp"

namespace cvm::tyre {

/// Angular frequency (rad/s) the default slip mass is sized for (docs/tyre_boundary.md):
/// MA = 1e-4 (S + A) / (V w_max), the bound of the PHYSICS.md (10) note at every speed.
inline constexpr double kDefaultMaxOmega = 2.0 * 3.14159265358979323846 * 200.0;
inline constexpr double kDefaultSlipMassFactor = 1e-4;

/// True when `bulk` holds TYRE or CENTRIF cards (the terms need a speed).
bool has_boundary_cards(const bulk::BulkData& bulk);

/// The slip-angle extra point of each TYRE, in card order: EPID when given, else generated as
/// the largest point id of `bulk` (GRID, SPOINT, EPOINT, any EPID) plus 1, 2, ... in TID order.
/// Pass the deck's own bulk data, not with_slip_points' result (its EPOINTs raise the ids).
std::vector<int> slip_point_ids(const bulk::BulkData& bulk);

/// `bulk` plus one EPOINT card holding the slip points that no EPOINT declares yet, so that the
/// DofMap numbers them (call before the model is assembled).
bulk::BulkData with_slip_points(const bulk::BulkData& bulk);

/// The terms of every TYRE and CENTRIF of `bulk` = with_slip_points(deck.bulk) on the p-set of
/// `p` assembled from it; the slip points are slip_point_ids(deck.bulk). The centrifugal terms
/// use the structural mass p.M - p.M_direct. Problems (a slip point that is not an extra point, a grid missing from the p-set) go to
/// `sink` at the card.
///
/// `part_inertia` holds, per part superelement id, the p-set vector of that part's reduced M r_y
/// (its mass moving laterally as one, ReducedComponent's kLateralInertiaLoadId column mapped onto
/// the residual) for CENTRIF SE; a CENTRIF SE naming an id not in it is an error at the card.
using PartLateralInertia = std::map<int, Eigen::VectorXcd>;
se::SpeedTerms boundary_speed_terms(const bulk::Deck& deck, const bulk::BulkData& bulk,
                                    const se::DynamicMatrices& p, bulk::DiagnosticSink& sink,
                                    const PartLateralInertia* part_inertia = nullptr);

}  // namespace cvm::tyre

namespace cvm::tyre {

/// Adds `terms` at `speed` to the p-set matrices K, B, M of `p`. Entries on a slip-angle (extra
/// point) row or column also join K_direct/B_direct/M_direct, the p-set-only part that SOL 110
/// projects on its modes (PHYSICS.md (7)); the rest act between grids (the symmetric vertical
/// tyre spring, gyroscopic, centrifugal and yaw-damping B terms) and stay structural, so the real
/// modal basis includes the tyre's vertical stiffness. DOFs with a diagonal term are kept out of
/// AUTOSPC exactly as a K2PP/B2PP/M2PP diagonal is (so `cvm expand` gives the same d-set); a
/// wheel yaw that only the tyre's off-diagonal terms support needs PARAM,AUTOSPC,NO.
void add_speed_terms(se::DynamicMatrices& p, const se::SpeedTerms& terms, double speed);

}  // namespace cvm::tyre
