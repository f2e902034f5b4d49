#include "residual_assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "component_recovery.hpp"

namespace cvm::app {

const bulk::BulkData& residual_bulk(const bulk::BulkData& deck_bulk, const std::vector<PartSuperelement>& parts,
                                    bulk::BulkData& storage) {
  bulk::Spoint automatic;
  for (const PartSuperelement& p : parts)
    if (p.component.modal_points.empty())
      automatic.ids.insert(automatic.ids.end(), p.modal_residual_points.begin(), p.modal_residual_points.end());
  if (automatic.ids.empty()) return deck_bulk;
  storage = deck_bulk;
  storage.spoints.push_back(std::move(automatic));
  return storage;
}

std::vector<int> component_rows(const se::AssembledModel& residual, const PartSuperelement& part,
                                std::vector<std::string>& errors) {
  const se::ReducedComponent& c = part.component;
  std::map<int, int> to_residual;
  for (const PartConnection& k : part.connections) to_residual[k.part_point] = k.residual_point;
  std::map<int, const se::ComponentPoint*> points;
  for (const se::ComponentPoint& p : c.boundary_points) points[p.id] = &p;
  std::vector<int> rows;
  const std::string where = fmt::format("SUPERELEMENT {}", c.seid);
  for (const se::ComponentDof& d : c.boundary_dofs) {
    const int r = to_residual.at(d.point);
    const int g = residual.dofs.dof(r, d.component);
    if (g < 0) {
      errors.push_back(fmt::format("{}: boundary point {} component {} is connected to residual point {}, "
                                   "which has no such DOF", where, d.point, d.component, r));
      return {};
    }
    // The component's DOFs are in its grid's CD frame; the residual grid must displace alike.
    const se::GridPoint* rg = residual.geometry.grid(r);
    const se::ComponentPoint* cp = points.at(d.point);
    if (rg && !cp->scalar && (rg->frame - cp->cd_to_basic).cwiseAbs().maxCoeff() > 1e-9) {
      errors.push_back(fmt::format("{}: boundary grid {} (CD {}) and residual grid {} (CD {}) displace in "
                                   "different directions; give both the same CD system",
                                   where, d.point, cp->cd, r, rg->cd));
      return {};
    }
    rows.push_back(g);
  }
  for (int p : part.modal_residual_points) {
    const int g = residual.dofs.dof(p, 0);
    const se::PointDofs* pd = residual.dofs.point(p);
    if (g < 0 || !pd || pd->kind == se::PointKind::Grid) {
      errors.push_back(fmt::format("{}: modal coordinate point {} is not a scalar point (SPOINT) of the "
                                   "residual; declare it there or connect it with SECONCT", where, p));
      return {};
    }
    rows.push_back(g);
  }
  return rows;
}

void add_components(se::AssembledModel& residual, const std::vector<PartSuperelement>& parts,
                    std::vector<std::string>& errors) {
  std::vector<Eigen::Triplet<double>> k, m;
  for (const PartSuperelement& part : parts) {
    const std::vector<int> rows = component_rows(residual, part, errors);
    if (!errors.empty()) return;
    const se::ReducedComponent& c = part.component;
    for (Eigen::Index j = 0; j < c.k.cols(); ++j)
      for (Eigen::Index i = 0; i < c.k.rows(); ++i) {
        const int r = rows[static_cast<std::size_t>(i)], s = rows[static_cast<std::size_t>(j)];
        if (c.k(i, j) != 0.0) k.emplace_back(r, s, c.k(i, j));
        if (c.m(i, j) != 0.0) m.emplace_back(r, s, c.m(i, j));
      }
  }
  const auto n = static_cast<Eigen::Index>(residual.dofs.size());
  Eigen::SparseMatrix<double> dk(n, n), dm(n, n);
  dk.setFromTriplets(k.begin(), k.end());
  dm.setFromTriplets(m.begin(), m.end());
  residual.K = residual.K + dk;
  residual.M = residual.M + dm;
}

void add_component_damping(se::DynamicMatrices& p, const se::AssembledModel& residual,
                           const std::vector<PartSuperelement>& parts, std::vector<std::string>& errors) {
  std::vector<Eigen::Triplet<se::Complex>> b, k4;
  for (const PartSuperelement& part : parts) {
    const se::ReducedComponent& c = part.component;
    if (c.b.size() == 0 && c.k4.size() == 0) continue;
    const std::vector<int> rows = component_rows(residual, part, errors);
    if (!errors.empty()) return;
    const auto add = [&](const Eigen::MatrixXd& a, std::vector<Eigen::Triplet<se::Complex>>& out) {
      for (Eigen::Index j = 0; j < a.cols(); ++j)
        for (Eigen::Index i = 0; i < a.rows(); ++i)
          if (a(i, j) != 0.0)
            out.emplace_back(rows[static_cast<std::size_t>(i)], rows[static_cast<std::size_t>(j)], a(i, j));
    };
    if (c.b.size() != 0) add(c.b, b);
    if (c.k4.size() != 0) add(c.k4, k4);
  }
  const auto n = static_cast<Eigen::Index>(p.dofs.size());
  se::ComplexSparse db(n, n), dk4(n, n);
  db.setFromTriplets(b.begin(), b.end());
  dk4.setFromTriplets(k4.begin(), k4.end());
  p.B = p.B + db;
  p.K4 = p.K4 + dk4;
}

std::map<int, Eigen::VectorXcd> part_lateral_inertia(const bulk::BulkData& bulk,
                                                     const std::vector<PartSuperelement>& parts,
                                                     const se::AssembledModel& residual, const se::DynamicMatrices& p,
                                                     std::vector<std::string>& errors) {
  std::map<int, Eigen::VectorXcd> out;
  const auto named = [&](int seid) {
    for (const bulk::Centrif& c : bulk.centrifs)
      for (const bulk::IdRange& r : c.superelements)
        if (seid >= r.first && seid <= r.last) return true;
    return false;
  };
  for (const PartSuperelement& part : parts) {
    if (!named(part.seid)) continue;
    const se::ReducedComponent& c = part.component;
    const auto column = std::find(c.load_ids.begin(), c.load_ids.end(), se::kLateralInertiaLoadId);
    if (column == c.load_ids.end()) {
      errors.push_back(fmt::format("CENTRIF SE {}: the reduced superelement has no lateral inertia vector (a .cvmse "
                                   "file written without it); reduce the part with this cvm version",
                                   part.seid));
      continue;
    }
    const std::vector<int> rows = component_rows(residual, part, errors);
    if (!errors.empty()) return out;
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(p.dofs.size()));
    const Eigen::Index j = column - c.load_ids.begin();
    for (std::size_t i = 0; i < rows.size(); ++i) f(rows[i]) += c.loads(static_cast<Eigen::Index>(i), j);
    out.emplace(part.seid, std::move(f));
  }
  return out;
}

postproc::RealEigenvectors part_interior_vectors(const PartSuperelement& part, const se::AssembledModel& residual,
                                                 const postproc::RealModesTable& table, const Eigen::MatrixXd& phi_g) {
  const se::ReducedComponent& c = part.component;
  std::vector<std::string> errors;
  const std::vector<int> rows = component_rows(residual, part, errors);
  postproc::RealEigenvectors out;
  out.superelement = c.seid;
  out.subcase = part.subcase_id;
  if (!errors.empty()) return out;  // assembly reported them already
  Eigen::MatrixXd u_bq(static_cast<Eigen::Index>(rows.size()), phi_g.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) u_bq.row(static_cast<Eigen::Index>(i)) = phi_g.row(rows[i]);
  const Eigen::Index nb = c.boundary_size();
  const Eigen::MatrixXd u = recover_component(c, u_bq.topRows(nb), u_bq.bottomRows(u_bq.rows() - nb));
  for (Eigen::Index j = 0; j < phi_g.cols(); ++j) {
    postproc::RealEigenvector v = eigenvector_of(table.rows[static_cast<std::size_t>(j)]);
    std::size_t r = 0;
    for (const se::ComponentPoint& p : c.recovery_points) {
      postproc::RealPointValues pv;
      pv.point_id = p.id;
      pv.type = p.scalar ? postproc::PointType::Scalar : postproc::PointType::Grid;
      const int count = p.scalar ? 1 : 6;
      for (int k = 0; k < count; ++k, ++r) pv.values[static_cast<std::size_t>(k)] = u(static_cast<Eigen::Index>(r), j);
      v.points.push_back(pv);
    }
    out.modes.push_back(std::move(v));
  }
  return out;
}

PartFrequencyResponse part_frequency_response(const PartSuperelement& part, const se::AssembledModel& residual,
                                              const std::vector<Eigen::VectorXcd>& u_p,
                                              const std::function<bool(int point)>& keep) {
  const se::ReducedComponent& c = part.component;
  PartFrequencyResponse out;
  out.seid = c.seid;
  std::vector<int> grids, scalars;
  for (const se::ComponentPoint& p : c.recovery_points)
    if (!keep || keep(p.id)) (p.scalar ? scalars : grids).push_back(p.id);
  out.dofs = se::DofMap(grids, scalars, {});
  std::vector<std::string> errors;
  const std::vector<int> rows = component_rows(residual, part, errors);
  if (!errors.empty() || c.recovery_dofs.empty()) return out;  // assembly reported them already
  // The recovery rows of the kept points and where each lands in out.dofs.
  std::vector<Eigen::Index> kept_rows;
  std::vector<int> targets;
  for (std::size_t r = 0; r < c.recovery_dofs.size(); ++r)
    if (const int k = out.dofs.dof(c.recovery_dofs[r].point, c.recovery_dofs[r].component); k >= 0) {
      kept_rows.push_back(static_cast<Eigen::Index>(r));
      targets.push_back(k);
    }
  const auto n_rows = static_cast<Eigen::Index>(rows.size());
  const auto n_freq = static_cast<Eigen::Index>(u_p.size());
  Eigen::MatrixXcd u_bq(n_rows, n_freq);
  for (Eigen::Index j = 0; j < n_freq; ++j)
    for (Eigen::Index i = 0; i < n_rows; ++i) u_bq(i, j) = u_p[static_cast<std::size_t>(j)](rows[static_cast<std::size_t>(i)]);
  const Eigen::Index nb = c.boundary_size();
  // PHYSICS.md (6) on the kept rows; recovery is real and linear, so it applies to the real and
  // imaginary parts alike.
  const Eigen::MatrixXd psi = c.recovery_psi(kept_rows, Eigen::all);
  const Eigen::MatrixXd phi = c.recovery_phi(kept_rows, Eigen::all);
  const auto recover = [&](const Eigen::MatrixXd& x) -> Eigen::MatrixXd {
    Eigen::MatrixXd u = psi * x.topRows(nb);
    if (phi.cols() > 0) u += phi * x.bottomRows(x.rows() - nb);
    return u;
  };
  const Eigen::MatrixXd re = recover(u_bq.real()), im = recover(u_bq.imag());
  for (Eigen::Index j = 0; j < n_freq; ++j) {
    Eigen::VectorXcd u = Eigen::VectorXcd::Zero(out.dofs.size());
    for (std::size_t r = 0; r < targets.size(); ++r)
      u(targets[r]) = {re(static_cast<Eigen::Index>(r), j), im(static_cast<Eigen::Index>(r), j)};
    out.u.push_back(std::move(u));
  }
  return out;
}

}  // namespace cvm::app
