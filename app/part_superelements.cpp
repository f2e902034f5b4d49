#include "part_superelements.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

#include "component_recovery.hpp"
#include "component_reduction.hpp"
#include "deck_lookup.hpp"
#include "cvm/superelements/assembler.hpp"
#include "cvm/superelements/component_cache.hpp"
#include "cvm/superelements/content_hash.hpp"
#include "component_memory.hpp"
#include "cvm/superelements/load_vectors.hpp"
#include "eigen_method.hpp"
#include "external_superelements.hpp"

namespace cvm::app {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<int> dofs_of_point(const se::DofMap& dofs, int point) {
  std::vector<int> out;
  if (const se::PointDofs* p = dofs.point(point))
    for (int c = 0; c < p->count; ++c) out.push_back(p->first + c);
  return out;
}

se::ComponentPoint component_point(const se::AssembledModel& model, int id) {
  se::ComponentPoint p;
  p.id = id;
  const se::PointDofs* dofs = model.dofs.point(id);
  p.scalar = dofs && dofs->kind != se::PointKind::Grid;
  if (const se::GridPoint* g = model.geometry.grid(id)) {
    p.position = g->position;
    p.cd_to_basic = g->frame;
    p.cd = g->cd;
  }
  return p;
}

se::ComponentDof component_dof(const se::DofMap& dofs, int g) {
  const auto [point, component] = dofs.locate(g);
  return {point ? point->id : 0, point && point->kind == se::PointKind::Grid ? component : 0};
}

/// SEQSET/SEQSET1 (or SEBSET/SEBSET1) DOFs of `seid` given in the main bulk data.
template <class Pairs, class Lists>
std::vector<int> se_set_dofs(const std::vector<Pairs>& pairs, const std::vector<Lists>& lists, int seid,
                             const se::DofMap& dofs) {
  std::vector<int> out;
  auto add = [&](int point, const bulk::Components& c) {
    const se::PointDofs* p = dofs.point(point);
    if (!p) return;
    if (p->kind != se::PointKind::Grid) {
      out.push_back(p->first);
      return;
    }
    for (int k = 1; k <= 6; ++k)
      if (c.has(k)) out.push_back(p->first + k - 1);
  };
  for (const Pairs& s : pairs)
    if (s.seid == seid)
      for (const bulk::PointDofs& pd : s.points) add(pd.point, pd.c);
  for (const Lists& s : lists)
    if (s.seid == seid)
      for (int id : bulk::expand_ranges(s.points))
        if (dofs.point(id)) add(id, s.c);
  return out;
}

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

int automatic_modal_point(int seid, int mode) { return 90'000'000 + 10'000 * seid + mode; }

namespace {

/// Every load set id of the part's bulk data (simple load cards and LOAD combinations).
std::vector<int> load_set_ids(const bulk::BulkData& b) {
  std::vector<int> ids;
  for (const auto& c : b.loads) ids.push_back(c.sid);
  for (const auto& c : b.forces) ids.push_back(c.sid);
  for (const auto& c : b.moments) ids.push_back(c.sid);
  for (const auto& c : b.force1s) ids.push_back(c.sid);
  for (const auto& c : b.moment1s) ids.push_back(c.sid);
  for (const auto& c : b.gravs) ids.push_back(c.sid);
  for (const auto& c : b.pload4s) ids.push_back(c.sid);
  sort_unique(ids);
  return ids;
}

/// The reduced load vectors T^T P of every load set of the part (columns of c.loads), PHYSICS.md
/// (5): P_g -> P_n = T_mpc^T P_g -> the f-set -> [P_b + Psi^T P_o; Phi^T P_o].
bool add_reduced_loads(const bulk::Deck& deck, const bulk::BulkData& part_bulk, const se::AssembledModel& model,
                       const se::FSetProblem& f, const ComponentReduction& r, se::ReducedComponent& c,
                       std::vector<std::string>& errors, const std::string& where) {
  const std::vector<int> ids = load_set_ids(part_bulk);
  c.loads.resize(c.size(), static_cast<Eigen::Index>(ids.size() + 1));
  const auto add_column = [&](const Eigen::VectorXd& p_g, int id) {
    const Eigen::VectorXd p_n = f.mpc.T.transpose() * p_g;
    Eigen::VectorXd p_f(static_cast<Eigen::Index>(f.f_dofs.size()));
    for (std::size_t i = 0; i < f.f_dofs.size(); ++i)
      p_f(static_cast<Eigen::Index>(i)) = p_n(f.mpc.n_of_g[static_cast<std::size_t>(f.f_dofs[i])]);
    c.loads.col(static_cast<Eigen::Index>(c.load_ids.size())) = project_load_on_component(p_f, r);
    c.load_ids.push_back(id);
  };
  for (int id : ids) {
    const se::LoadVectorResult lv = se::assemble_load_vector(deck, part_bulk, model, id);
    for (const std::string& e : lv.errors) errors.push_back(fmt::format("{}: {}", where, e));
    if (!lv.ok()) return false;
    add_column(lv.p, id);
  }
  // The inertia of a unit T2 translation of every grid (CENTRIF SE): M r_y as a load pattern.
  Eigen::VectorXd r_y = Eigen::VectorXd::Zero(model.dofs.size());
  for (const se::PointDofs& p : model.dofs.points())
    if (p.kind == se::PointKind::Grid) r_y(p.first + 1) = 1.0;
  add_column(model.M * r_y, se::kLateralInertiaLoadId);
  return true;
}

/// Assembles and reduces the part of `plan` into a ReducedComponent; errors go to `out.errors`.
std::optional<se::ReducedComponent> reduce_part(const bulk::Deck& deck, const PartPlan& plan, PartsOutcome& out,
                                                std::vector<std::string>& notes, std::optional<SubcaseModes>& table) {
  const int seid = plan.seid;
  const bulk::BulkData& part_bulk = *plan.bulk;
  const std::string where = fmt::format("SUPERELEMENT {}", seid);
  bulk::DiagnosticSink sink;
  const se::AssemblyOptions ao =
      se::assembly_options(deck, part_bulk, plan.spc_id.value_or(0), plan.mpc_id.value_or(0));
  const se::AssembledModel model = se::assemble_model(deck, part_bulk, ao, sink);
  for (const bulk::Diagnostic& d : sink.diagnostics()) {
    if (d.severity == bulk::Severity::Error) out.errors.push_back(bulk::format_diagnostic(d));
    if (d.severity == bulk::Severity::Warning) out.warnings.push_back(bulk::format_diagnostic(d));
  }
  if (!out.ok()) return std::nullopt;

  // Held q-set: QSET in the part, SEQSET in the main bulk.
  std::vector<int> q_g = model.qset;
  for (int g : se_set_dofs(deck.bulk.seqsets, deck.bulk.seqset1s, seid, model.dofs)) q_g.push_back(g);
  sort_unique(q_g);
  for (int g : q_g)
    if (model.dofs.locate(g).first->kind == se::PointKind::Grid) {
      out.errors.push_back(fmt::format("{}: QSET {} is a grid DOF; cvm carries modal coordinates on scalar "
                                       "points (SPOINT) only", where, model.dofs.describe(g)));
      return std::nullopt;
    }
  std::set<int> q_points;
  for (int g : q_g) q_points.insert(model.dofs.locate(g).first->id);

  // Boundary: every DOF of the connected points that are not modal scalar points.
  std::vector<int> b_g;
  std::set<int> boundary_points;
  for (const auto& [p, r] : plan.to_residual) {
    if (!model.dofs.point(p)) {
      out.errors.push_back(fmt::format("{}: SECONCT names point {} that is not defined in the part", where, p));
      return std::nullopt;
    }
    if (q_points.count(p)) continue;
    boundary_points.insert(p);
    for (int g : dofs_of_point(model.dofs, p)) b_g.push_back(g);
  }
  std::vector<int> extra_b = model.aset;
  for (int g : se_set_dofs(deck.bulk.sebsets, deck.bulk.sebset1s, seid, model.dofs)) extra_b.push_back(g);
  for (int g : extra_b) {
    const int p = model.dofs.locate(g).first->id;
    if (!plan.to_residual.count(p)) {
      out.errors.push_back(fmt::format("{}: {} is in the boundary (ASET/BSET/SEBSET) but point {} is not "
                                       "connected to the residual (no SECONCT pair or coincident residual grid)",
                                       where, model.dofs.describe(g), p));
      return std::nullopt;
    }
  }
  sort_unique(b_g);

  // Method: the part subcase's METHOD, looked up in the part's own bulk data.
  std::optional<EigenMethod> method;
  if (plan.method_id) {
    EigenMethod m = eigen_method(part_bulk, *plan.method_id);
    if (m.options) method = std::move(m);
  }
  if (!q_g.empty() && !method) {
    out.errors.push_back(fmt::format("{}: the part has a QSET ({} modal DOFs) but its subcase selects no "
                                     "EIGRL/EIGR of the part's bulk data (METHOD = n in the SUPER = {} subcase)",
                                     where, q_g.size(), seid));
    return std::nullopt;
  }

  se::ModesReductionOptions reduction;
  if (const bulk::Param* p = part_param(deck, part_bulk, "AUTOSPC")) reduction.autospc = p->value1 != "NO";
  if (const bulk::Param* p = part_param(deck, part_bulk, "EPZERO"); p && p->real()) reduction.epzero = *p->real();
  const se::FSetProblem f = se::reduce_to_f(model, reduction, q_g, b_g);
  for (const std::string& e : f.errors) out.errors.push_back(fmt::format("{}: {}", where, e));
  if (!out.ok()) return std::nullopt;

  ComponentReductionRequest request;
  request.boundary_g = b_g;
  request.modal_g = q_g;
  request.method = method;
  request.automatic_modes = q_g.empty() && method.has_value();
  request.where = where;
  ComponentReduction r = reduce_component(f, model.dofs, request);
  if (!r.ok()) {
    out.errors.push_back(r.error);
    return std::nullopt;
  }
  notes = r.notes;
  if (r.fixed_interface) notes.insert(notes.end(), r.fixed_interface->notes.begin(), r.fixed_interface->notes.end());

  se::ReducedComponent c;
  c.seid = seid;
  c.method = r.kept > 0 ? "CRAIG-BAMPTON" : "GUYAN";
  for (int p : boundary_points) c.boundary_points.push_back(component_point(model, p));
  for (int g : r.boundary_g) c.boundary_dofs.push_back(component_dof(model.dofs, g));
  if (!request.automatic_modes)
    for (int g : r.modal_g) c.modal_points.push_back(model.dofs.locate(g).first->id);
  c.fixed_interface_eigenvalues = r.cb.eigenvalues;
  c.k = r.cb.k_r;
  c.m = r.cb.m_r;
  if (!add_reduced_loads(deck, part_bulk, model, f, r, c, out.errors, where)) return std::nullopt;
  if (f.b_ff.nonZeros() > 0) c.b = project_on_component(f.b_ff, r);
  if (f.k4_ff.nonZeros() > 0) c.k4 = project_on_component(f.k4_ff, r);
  c.statistics = {model.dofs.size(), static_cast<int>(f.f_dofs.size()), static_cast<int>(r.boundary_g.size()),
                  static_cast<int>(r.cb.recovery.o_of_f.size()), r.kept};
  c.cvm_version = CVM_VERSION;
  if (r.fixed_interface) {
    const modal::RealModes& modes = r.fixed_interface->modes;
    c.method_source = method->source;
    c.table_eigenvalues = modes.eigenvalues;
    c.table_generalized_mass = modes.generalized_mass;
    c.table_generalized_stiffness = modes.generalized_stiffness;
  }
  if (!plan.recovery_points.empty()) add_recovery_rows(c, model, f, r, plan.recovery_points);
  if (r.fixed_interface) {
    table = fixed_interface_table(c, plan.subcase_id);
    table->a_size = c.statistics.o_size;
    table->autospc = f.autospc;
    table->summary = r.fixed_interface->summary;
    table->dense = r.fixed_interface->dense;
    table->checks = r.fixed_interface->checks;
  }
  return c;
}

/// The component of `plan`: from the cache when its content hash is there, else reduced (and
/// stored). Fills `part.component`, `reused` and the cache notes.
bool obtain_component_uncached(const bulk::Deck& deck, const PartPlan& plan, const std::filesystem::path& cache_dir,
                               PartSuperelement& part, PartsOutcome& out) {
  std::optional<SubcaseModes> fresh_table;
  const std::string hash = se::component_content_hash(*plan.bulk, plan.options_text);
  std::optional<se::ComponentCache> cache;
  if (!cache_dir.empty()) cache.emplace(cache_dir);
  if (cache) {
    se::CacheLookup hit = cache->lookup(hash, plan.seid);
    part.cache_file = hit.path;
    if (hit.status == se::CacheLookupStatus::Hit) {
      part.component = std::move(hit.component);
      part.reused = true;
      return true;
    }
    if (hit.status == se::CacheLookupStatus::Corrupt)
      part.notes.push_back(fmt::format("SUPERELEMENT {}: the cached reduction could not be used ({}); it is "
                                       "reduced again and the entry replaced", plan.seid, hit.message));
  }
  std::vector<std::string> notes;
  std::optional<se::ReducedComponent> c = reduce_part(deck, plan, out, notes, fresh_table);
  part.fixed_interface = std::move(fresh_table);
  if (!c) return false;
  part.notes.insert(part.notes.end(), notes.begin(), notes.end());
  c->content_hash = hash;
  part.component = std::move(*c);
  if (cache) {
    const se::CacheStore stored = cache->store(part.component);
    if (!stored.ok)
      out.warnings.push_back(fmt::format("SUPERELEMENT {}: the reduction was not cached: {}", plan.seid, stored.message));
  }
  return true;
}

/// obtain_component_uncached behind the in-memory layer: a part whose content is in `memory` is
/// copied from there (no hash, no file read); one obtained otherwise is remembered.
bool obtain_component(const bulk::Deck& deck, const PartPlan& plan, const std::filesystem::path& cache_dir,
                      PartSuperelement& part, PartsOutcome& out, ComponentMemory* memory) {
  if (!memory) return obtain_component_uncached(deck, plan, cache_dir, part, out);
  if (const RememberedComponent* e = memory->find(plan.seid, plan.options_text, *plan.bulk)) {
    part.component = e->component;
    part.fixed_interface = e->fixed_interface;
    part.notes = e->notes;
    part.cache_file = e->cache_file;
    part.reused = part.from_memory = true;
    return true;
  }
  const auto t0 = Clock::now();
  if (!obtain_component_uncached(deck, plan, cache_dir, part, out)) return false;
  RememberedComponent e;
  e.seid = plan.seid;
  e.options_text = plan.options_text;
  e.bulk = *plan.bulk;
  e.component = std::move(part.component);
  e.fixed_interface = part.fixed_interface;
  e.notes = part.notes;
  e.cache_file = part.cache_file;
  e.from_disk = part.reused;
  memory->trim(e.component);
  part.component = e.component;  // the first variant sees what the others will
  e.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  memory->add(std::move(e));
  return true;
}

}  // namespace

/// The fixed-interface table of a component, as printed when it was reduced.
SubcaseModes fixed_interface_table(const se::ReducedComponent& c, int subcase_id) {
  SubcaseModes t;
  t.subcase = subcase_id;
  t.method = c.method_source;
  t.g_size = c.statistics.g_size;
  t.a_size = c.statistics.o_size;
  modal::RealModes modes;
  modes.eigenvalues = c.table_eigenvalues;
  modes.generalized_mass = c.table_generalized_mass;
  modes.generalized_stiffness = c.table_generalized_stiffness;
  t.table = modes_table(subcase_id, modes);
  t.table.superelement = c.seid;
  t.table.note = "BEFORE AUGMENTATION OF RESIDUAL VECTORS";
  return t;
}

ComponentReport component_report(const PartSuperelement& p) {
  const se::ComponentStatistics& st = p.component.statistics;
  return {p.seid, p.component.method, st.g_size, st.f_size, st.b_size, st.o_size, st.q_size,
          p.reused, p.external, p.cache_file.string(), p.seconds};
}

/// Subcases of the residual structure: those without SUPER, or whose SUPER selects 0.
std::vector<const bulk::Subcase*> residual_subcases(const bulk::CaseControl& cc) {
  std::vector<const bulk::Subcase*> out;
  for (const bulk::Subcase* s : cc.effective_subcases())
    if (!has_super_command(*s) || subcase_applies_to(cc, *s, 0)) out.push_back(s);
  return out;
}

void print_component_reports(const std::vector<ComponentReport>& components) {
  for (const ComponentReport& c : components)
    std::cout << fmt::format("  SUPERELEMENT {}: {}, g-set {} -> f-set {} -> {} boundary + {} modal DOFs "
                             "({} interior DOFs condensed); {}\n",
                             c.seid, c.method, c.g_size, c.f_size, c.b_size, c.q_size, c.o_size,
                             c.external ? fmt::format("external, read from {}", c.cache_file)
                             : c.reused ? fmt::format("reused from the cache ({})", c.cache_file)
                                      : fmt::format("reduced in {:.3f} s{}", c.seconds,
                                                    c.cache_file.empty() ? "" : ", cached as " + c.cache_file));
}

bool has_superelements(const bulk::Deck& deck) {
  if (!deck.parts.empty()) return true;
  for (const bulk::Sebulk& s : deck.bulk.sebulks)
    if (s.type == "EXTERNAL") return true;
  return false;
}

PartsOutcome reduce_parts(const bulk::Deck& deck, StageTimes& times, const std::filesystem::path& cache_dir,
                          const std::filesystem::path& deck_dir, std::optional<int> only, ComponentMemory* memory) {
  PartsOutcome out;
  const auto t0 = Clock::now();
  bulk::DiagnosticSink sink;
  const se::ModelGeometry residual = se::ModelGeometry::build(deck, deck.bulk, sink);
  for (const auto& [seid, bulk] : deck.parts) {
    if (only && seid != *only) continue;
    const auto part_start = Clock::now();
    const std::optional<PartPlan> plan = plan_part(deck, seid, bulk, residual, out.errors);
    if (!plan) break;
    PartSuperelement part;
    part.seid = seid;
    part.subcase = plan->subcase;
    part.subcase_id = plan->subcase_id;
    part.bulk = plan->bulk;
    part.spc_id = plan->spc_id;
    part.mpc_id = plan->mpc_id;
    if (!obtain_component(deck, *plan, cache_dir, part, out, memory)) break;
    const se::ReducedComponent& c = part.component;
    for (const se::ComponentPoint& p : c.boundary_points) part.connections.push_back({p.id, plan->to_residual.at(p.id)});
    for (int i = 0; i < c.mode_count(); ++i) {
      if (c.modal_points.empty()) {
        part.modal_residual_points.push_back(automatic_modal_point(seid, i + 1));
        continue;
      }
      const int p = c.modal_points[static_cast<std::size_t>(i)];
      const auto it = plan->to_residual.find(p);
      part.modal_residual_points.push_back(it != plan->to_residual.end() ? it->second : p);
      part.connections.push_back({p, part.modal_residual_points.back()});
    }
    for (const se::ComponentPoint& p : c.recovery_points) part.recovery_points.push_back(p.id);
    if (!part.fixed_interface && c.table_eigenvalues.size() > 0) part.fixed_interface = fixed_interface_table(c, part.subcase_id);
    if (part.fixed_interface) part.fixed_interface->notes = part.notes;
    part.seconds = std::chrono::duration<double>(Clock::now() - part_start).count();
    out.parts.push_back(std::move(part));
  }
  if (out.ok() && !only) add_external_superelements(deck, deck_dir, residual, out);
  std::sort(out.parts.begin(), out.parts.end(), [](const auto& a, const auto& b) { return a.seid < b.seid; });
  times.reduce += std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace cvm::app
