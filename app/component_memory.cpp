#include "component_memory.hpp"

#include <algorithm>

namespace cvm::app {

void ComponentMemory::trim(se::ReducedComponent& c) const {
  if (!keep_recovery_points) return;
  const std::vector<int>& keep = *keep_recovery_points;
  auto kept = [&](int point) { return std::find(keep.begin(), keep.end(), point) != keep.end(); };
  std::vector<Eigen::Index> rows;
  std::vector<se::ComponentDof> dofs;
  for (std::size_t r = 0; r < c.recovery_dofs.size(); ++r)
    if (kept(c.recovery_dofs[r].point)) {
      rows.push_back(static_cast<Eigen::Index>(r));
      dofs.push_back(c.recovery_dofs[r]);
    }
  std::vector<se::ComponentPoint> points;
  for (const se::ComponentPoint& p : c.recovery_points)
    if (kept(p.id)) points.push_back(p);
  auto cut = [&](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
    for (std::size_t i = 0; i < rows.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = m.row(rows[i]);
    return out;
  };
  if (c.recovery_psi.rows() == static_cast<Eigen::Index>(c.recovery_dofs.size())) c.recovery_psi = cut(c.recovery_psi);
  if (c.recovery_phi.rows() == static_cast<Eigen::Index>(c.recovery_dofs.size())) c.recovery_phi = cut(c.recovery_phi);
  c.recovery_dofs = std::move(dofs);
  c.recovery_points = std::move(points);
}

RememberedComponent* ComponentMemory::find(int seid, const std::string& options_text, const bulk::BulkData& bulk) {
  for (const auto& e : entries_)
    if (e->seid == seid && e->options_text == options_text && e->bulk == bulk) {
      ++e->uses;
      return e.get();
    }
  return nullptr;
}

RememberedComponent& ComponentMemory::add(RememberedComponent entry) {
  entries_.push_back(std::make_unique<RememberedComponent>(std::move(entry)));
  return *entries_.back();
}

}  // namespace cvm::app
