#pragma once
// ReducedComponent: one superelement after Craig-Bampton (or Guyan) reduction, as stored in a
// .cvmse file and in the reduction cache (DESIGN.md pipeline). Everything a residual run needs to
// assemble the component without its bulk data: the reduced matrices in [u_b; q] order, the
// boundary points with their basic coordinates and displacement frames (to match grids of the
// residual), the modal DOFs, and the recovery rows of the interior points that were requested.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace cvm::se {

/// One boundary or recovered point: id, kind, position in the basic system and the rotation of
/// its displacement frame (columns = CD axes in basic), so a residual can check coincidence.
struct ComponentPoint {
  int id = 0;
  bool scalar = false;  ///< SPOINT (one DOF, component 0)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cd_to_basic = Eigen::Matrix3d::Identity();
  int cd = 0;  ///< id of the displacement coordinate system as written on the GRID
  bool operator==(const ComponentPoint&) const = default;
};

/// A DOF named the Nastran way: point id and component (1-6 for grids, 0 for scalar points).
struct ComponentDof {
  int point = 0;
  int component = 0;
  bool operator==(const ComponentDof&) const = default;
};

/// DOF counts of the component before and after reduction (the f06 statistics table).
struct ComponentStatistics {
  int g_size = 0;  ///< all DOFs of the part
  int f_size = 0;  ///< after MPC/SPC/AUTOSPC
  int b_size = 0;  ///< boundary (exterior) DOFs kept
  int o_size = 0;  ///< interior DOFs condensed
  int q_size = 0;  ///< fixed-interface modes kept
  bool operator==(const ComponentStatistics&) const = default;
};

/// The load id of the column of ReducedComponent::loads that holds T^T M r_y, the reduced inertia
/// of a unit lateral (T2) translation of every grid of the part: the centrifugal terms of all the
/// part's masses (CENTRIF SE, PHYSICS.md (9)) need it, and a grounded part has no rigid lateral
/// motion in its reduced coordinates to rebuild it from.
inline constexpr int kLateralInertiaLoadId = -1;

struct ReducedComponent {
  int seid = 0;
  std::string method;  ///< "CRAIG-BAMPTON" or "GUYAN"
  std::vector<ComponentPoint> boundary_points;  ///< every point holding a boundary DOF
  std::vector<ComponentDof> boundary_dofs;      ///< u_b order
  std::vector<int> modal_points;  ///< SPOINT id carrying each modal coordinate q_i (QSET), may be
                                  ///< empty: the residual then numbers them itself
  Eigen::VectorXd fixed_interface_eigenvalues;  ///< q_size values, ascending (omega^2)
  Eigen::MatrixXd k;   ///< (b+q)^2 reduced stiffness, [u_b; q]
  Eigen::MatrixXd m;   ///< (b+q)^2 reduced mass
  Eigen::MatrixXd b;   ///< (b+q)^2 reduced viscous damping (empty: none)
  Eigen::MatrixXd k4;  ///< (b+q)^2 reduced structural damping (empty: none)
  Eigen::MatrixXd loads;  ///< (b+q) x n_loads reduced load vectors T^T P (empty: none)
  std::vector<int> load_ids;  ///< the load set id of each column of `loads` (kLateralInertiaLoadId: M r_y)

  /// Interior recovery, PHYSICS.md (6), restricted to the requested points:
  /// u_r = recovery_psi u_b + recovery_phi q.
  std::vector<ComponentPoint> recovery_points;
  std::vector<ComponentDof> recovery_dofs;  ///< rows of the recovery matrices
  Eigen::MatrixXd recovery_psi;             ///< rows x b
  Eigen::MatrixXd recovery_phi;             ///< rows x q

  /// The fixed-interface eigenvalue table as printed when the component was reduced: every mode
  /// its method found (also those beyond the q-set), so a reused component prints the same table.
  std::string method_source;  ///< "EIGRL 10"; empty for Guyan reduction
  Eigen::VectorXd table_eigenvalues;
  Eigen::VectorXd table_generalized_mass;
  Eigen::VectorXd table_generalized_stiffness;

  ComponentStatistics statistics;
  std::string content_hash;  ///< hash of the part's bulk data and reduction options (hex)
  std::string cvm_version;

  [[nodiscard]] int boundary_size() const { return static_cast<int>(boundary_dofs.size()); }
  [[nodiscard]] int mode_count() const { return static_cast<int>(fixed_interface_eigenvalues.size()); }
  [[nodiscard]] int size() const { return boundary_size() + mode_count(); }
  bool operator==(const ReducedComponent& o) const;
};

}  // namespace cvm::se
