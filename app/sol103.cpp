#include "sol103.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "cvm/modal/real_eigen_solver.hpp"
#include "cvm/superelements/assembler.hpp"
#include "cvm/superelements/rigid_body_mass.hpp"
#include "cvm/tyre_boundary/static_springs.hpp"
#include "modes_solve.hpp"
#include "deck_lookup.hpp"
#include "part_superelements.hpp"
#include "residual_assembly.hpp"
#include "residual_component_modes.hpp"
#include "eigen_method.hpp"
#include "grid_point_weight.hpp"
#include "mode_shapes_vtu.hpp"
#include "point_type.hpp"

namespace cvm::app {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

postproc::RealModesTable modes_table(int subcase, const modal::RealModes& modes) {
  postproc::RealModesTable t;
  t.subcase = subcase;
  for (Eigen::Index i = 0; i < modes.size(); ++i) {
    postproc::RealModeRow r;
    r.mode = r.extraction_order = static_cast<int>(i) + 1;
    r.eigenvalue = modes.eigenvalues(i);
    r.radians = std::sqrt(std::abs(r.eigenvalue));
    r.cycles = r.radians / (2.0 * std::numbers::pi);
    r.generalized_mass = modes.generalized_mass(i);
    r.generalized_stiffness = modes.generalized_stiffness(i);
    t.rows.push_back(r);
  }
  return t;
}

namespace {

postproc::RealEigenvectors eigenvectors(int subcase, const postproc::RealModesTable& table,
                                        const Eigen::MatrixXd& phi_g, const se::DofMap& dofs,
                                        const std::vector<int>& points) {
  postproc::RealEigenvectors out;
  out.subcase = subcase;
  for (Eigen::Index j = 0; j < phi_g.cols(); ++j) {
    postproc::RealEigenvector v = eigenvector_of(table.rows[static_cast<std::size_t>(j)]);
    for (int id : points) {
      const se::PointDofs* p = dofs.point(id);
      postproc::RealPointValues pv;
      pv.point_id = id;
      pv.type = point_type(p->kind);
      for (int c = 0; c < p->count; ++c) pv.values[static_cast<std::size_t>(c)] = phi_g(p->first + c, j);
      v.points.push_back(pv);
    }
    out.modes.push_back(std::move(v));
  }
  return out;
}

std::optional<postproc::GridPointWeight> weight_of(const bulk::Deck& deck, const se::AssembledModel& model,
                                                   std::vector<std::string>& notes) {
  const bulk::Param* p = param(deck.bulk, "GRDPNT");
  if (!p || !p->integer() || *p->integer() < 0) return std::nullopt;
  int ref = *p->integer();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  if (ref > 0) {
    if (const se::GridPoint* g = model.geometry.grid(ref)) {
      origin = g->position;
    } else {
      notes.push_back(fmt::format("PARAM,GRDPNT,{}: no such grid; the basic origin is used", ref));
      ref = 0;
    }
  }
  return grid_point_weight(se::rigid_body_mass(model, origin), ref);
}

}  // namespace

std::string singular_factorization_message(const modal::RealEigenSummary& summary,
                                           const se::RealModesProblem& problem,
                                           const se::DofMap& dofs, double max_ratio, bool autospc) {
  const int row = summary.singular_dof;
  const std::string dof = row >= 0 && row < static_cast<int>(problem.a_dofs.size())
                              ? dofs.describe(problem.a_dofs[static_cast<std::size_t>(row)])
                              : std::string("an unknown DOF");
  // A massless mechanism makes K - sigma M singular at every shift; when some shift factorized,
  // the singular one merely fell on an eigenvalue.
  const std::string cause =
      factorized_somewhere(summary, max_ratio)
          ? "the shift lies on an eigenvalue (other shifts factorized, so this is not a mechanism); "
            "the eigen solver could not move off it. Narrow the EIGRL range or change ND."
      : autospc
          ? "the model has a mechanism there that AUTOSPC cannot remove, as it couples DOFs of "
            "several grids or of both 3x3 blocks of a grid (a hinge, a pinned bar end, a part joined "
            "to nothing). Check pin flags (PA, PB), connectivity and the SPCs."
          : "the model has a mechanism or a DOF with neither stiffness nor mass there. Constrain "
            "it or use PARAM,AUTOSPC,YES.";
  return fmt::format(
      "USER FATAL MESSAGE 9050 (SEKRRS): RUN TERMINATED DUE TO EXCESSIVE PIVOT RATIOS IN MATRIX "
      "KAA - SIGMA MAA (SIGMA = {:.6E}). {} has a pivot ratio of {:.6E} (MAXRATIO = {:.1E}): {}",
      summary.singular_shift, dof, summary.singular_pivot_ratio, max_ratio, cause);
}

bool displacement_requested(const bulk::CaseControl& cc, const bulk::Subcase& subcase) {
  const bulk::CaseCommand* c = cc.lookup(subcase, "DISPLACEMENT");
  return c && c->value != "NONE";
}

std::optional<std::vector<int>> requested_points(const bulk::CaseControl& cc,
                                                 const bulk::Subcase& subcase,
                                                 const se::DofMap& dofs, std::string_view request) {
  const bulk::CaseCommand* c = cc.lookup(subcase, request);
  if (!c || c->value == "NONE") return std::nullopt;
  const bool plot_only = c->options.find("PLOT") != std::string::npos &&
                         c->options.find("PRINT") == std::string::npos;
  if (plot_only) return std::nullopt;
  const bulk::CaseSet* set = nullptr;
  if (c->value != "ALL") {
    const std::optional<int> id = integer_value(c);
    const auto it = id ? cc.sets.find(*id) : cc.sets.end();
    if (it == cc.sets.end()) return std::nullopt;
    set = &it->second;
  }
  std::vector<int> points;
  for (const se::PointDofs& p : dofs.points())
    if (!set || set->contains(p.id)) points.push_back(p.id);
  return points;
}

namespace {

}  // namespace

Sol103Outcome run_sol103(const bulk::Deck& deck, StageTimes& times, const Sol103Options& options) {
  Sol103Outcome out;
  const bulk::CaseControl& cc = deck.case_control;
  se::ModesReductionOptions reduction;
  if (const bulk::Param* p = param(deck.bulk, "AUTOSPC")) reduction.autospc = p->value1 != "NO";
  if (const bulk::Param* p = param(deck.bulk, "EPZERO"); p && p->real()) reduction.epzero = *p->real();

  bool main_bulk_superelements = !deck.bulk.sesets.empty();
  for (const bulk::Grid& g : deck.bulk.grids) main_bulk_superelements |= g.seid.value_or(0) != 0;
  if (main_bulk_superelements)
    out.warnings.push_back(
        "main-bulk superelements (SESET, GRID field 9) are not reduced yet: their points and elements stay in the "
        "residual structure, so the results are those of the unreduced model (use BEGIN SUPER parts to reduce)");

  // Part superelements first: each is reduced once, its fixed-interface modes printed first.
  PartsOutcome parts;
  std::optional<int> residual_label;
  if (has_superelements(deck)) {
    parts = reduce_parts(deck, times, options.cache_dir, options.deck_dir, std::nullopt, options.memory);
    out.warnings.insert(out.warnings.end(), parts.warnings.begin(), parts.warnings.end());
    out.errors = parts.errors;
    if (!out.ok()) return out;
    for (const PartSuperelement& p : parts.parts) {
      if (p.fixed_interface) out.subcases.push_back(*p.fixed_interface);
      out.components.push_back(component_report(p));
    }
    residual_label = 0;
  }
  bulk::BulkData residual_storage;
  const bulk::BulkData& bulk = residual_bulk(deck.bulk, parts.parts, residual_storage);
  const std::optional<ExtseoutRequest> extseout = extseout_request(cc, out.errors);
  if (extseout && !parts.parts.empty())
    out.errors.push_back(fmt::format("{}: EXTSEOUT in the main case control of a deck with BEGIN SUPER parts is not "
                                     "supported (export a part with `cvm reduce --dmig`)", extseout->where));
  if (!out.ok()) return out;

  bool vtu_written = false;  // only the first subcase with mode shapes gets a .vtu
  for (const bulk::Subcase* sub : residual_subcases(cc)) {
    SubcaseModes r;
    r.subcase = sub->id == 0 ? 1 : sub->id;
    const std::string where = fmt::format("SUBCASE {}", r.subcase);

    auto t0 = Clock::now();
    bulk::DiagnosticSink sink;
    const se::AssemblyOptions ao = se::assembly_options(
        deck, bulk, integer_value(cc.lookup(*sub, "SPC")).value_or(0),
        integer_value(cc.lookup(*sub, "MPC")).value_or(0));
    se::AssembledModel model = se::assemble_model(deck, bulk, ao, sink);
    // TYRE KZ joins K before AUTOSPC and the reduction, as a CELAS2 would (docs/tyre_boundary.md).
    if (!sink.has_errors())
      if (std::string note = tyre::add_static_tyre_springs(deck, bulk, model, sink); !note.empty())
        r.notes.push_back(std::move(note));
    if (!sink.has_errors()) add_components(model, parts.parts, out.errors);
    times.assemble += since(t0);
    for (const bulk::Diagnostic& d : sink.diagnostics()) {
      if (d.severity == bulk::Severity::Error) out.errors.push_back(bulk::format_diagnostic(d));
      // Each subcase assembles the same elements: keep the first subcase's warnings only.
      if (d.severity == bulk::Severity::Warning && out.subcases.empty())
        out.warnings.push_back(bulk::format_diagnostic(d));
    }
    if (!out.ok()) return out;
    r.g_size = model.dofs.size();
    if (!out.weight) out.weight = weight_of(deck, model, r.notes);
    if (extseout) {
      // The whole model is the external superelement: reduce it to the a-set and punch it.
      t0 = Clock::now();
      const se::RealModesProblem problem = se::reduce_for_modes(model, reduction);
      times.reduce += since(t0);
      for (const std::string& e : problem.errors) out.errors.push_back(fmt::format("{}: {}", where, e));
      if (out.ok() && problem.a_dofs.empty())
        out.errors.push_back(fmt::format("{}: EXTSEOUT: the a-set is empty (every DOF is constrained)", where));
      if (!out.ok()) return out;
      out.warnings.insert(out.warnings.end(), problem.warnings.begin(), problem.warnings.end());
      out.extseout = extseout_export(*extseout, model, problem);
      return out;  // MSC stops after the export as well (no modes)
    }

    const std::optional<int> method_id = integer_value(cc.lookup(*sub, "METHOD"));
    if (!method_id) {
      out.errors.push_back(fmt::format("{}: no METHOD = n selects the real eigenvalue method "
                                       "(EIGRL or EIGR) that SOL 103 needs", where));
      return out;
    }
    const EigenMethod method = eigen_method(bulk, *method_id);
    if (!method.options) {
      out.errors.push_back(fmt::format("{}: {}", where, method.error));
      return out;
    }
    r.method = method.source;

    t0 = Clock::now();
    se::RealModesProblem problem;
    if (model.qset.empty()) {
      problem = se::reduce_for_modes(model, reduction);
    } else {
      // QSET on the residual: Craig-Bampton of its o-set (Nastran's dynamic reduction with
      // fixed-interface modes), its modes printed before the system modes.
      std::optional<SubcaseModes> fixed;
      problem = residual_component_modes(model, reduction, method, r.subcase, where, fixed, out.errors);
      if (fixed) {
        fixed->table.superelement = residual_label;
        out.subcases.push_back(std::move(*fixed));
      }
    }
    times.reduce += since(t0);
    for (const std::string& e : problem.errors) out.errors.push_back(fmt::format("{}: {}", where, e));
    if (!out.ok()) return out;
    r.notes.insert(r.notes.end(), problem.warnings.begin(), problem.warnings.end());
    r.autospc = problem.autospc;
    r.a_size = static_cast<int>(problem.a_dofs.size());
    r.notes.insert(r.notes.end(), method.notes.begin(), method.notes.end());
    if (r.a_size == 0) {
      out.errors.push_back(fmt::format("{}: the analysis set is empty (every DOF is constrained)", where));
      return out;
    }

    t0 = Clock::now();
    ModesSolution solution = solve_real_modes(
        problem.k_aa, problem.m_aa, method, where, [&](const modal::RealEigenSummary& summary) {
          return singular_factorization_message(summary, problem, model.dofs, method.options->max_ratio,
                                                reduction.autospc);
        });
    times.eigen += since(t0);
    r.summary = solution.summary;
    r.dense = solution.dense;
    r.checks = solution.checks;
    if (!solution.ok()) {
      out.errors.push_back(solution.error);
      return out;
    }
    r.notes.insert(r.notes.end(), solution.notes.begin(), solution.notes.end());
    const modal::RealModes& result_modes = solution.modes;
    r.table = modes_table(r.subcase, result_modes);
    r.table.superelement = residual_label;
    for (const PartSuperelement& p : parts.parts) {
      // Modal truncation: the component's basis resolves its interior up to about its highest
      // kept fixed-interface mode; residual modes above it carry a truncation error.
      const Eigen::VectorXd& kept = p.component.fixed_interface_eigenvalues;
      const double top_hz = kept.size() > 0 ? std::sqrt(kept.maxCoeff()) / (2.0 * std::numbers::pi) : 0.0;
      int above = 0;
      for (const postproc::RealModeRow& row : r.table.rows) above += row.cycles > top_hz ? 1 : 0;
      if (above > 0)
        r.notes.push_back(fmt::format(
            "SUPERELEMENT {} keeps {} fixed-interface mode(s){}; {} residual mode(s) lie above that and carry "
            "its modal truncation error (keep more modes, e.g. up to 1.5x the highest frequency of interest)",
            p.seid, kept.size(), kept.size() > 0 ? fmt::format(", up to {:.6g} Hz", top_hz) : " (Guyan)",
            above));
    }
    const auto points = requested_points(cc, *sub, model.dofs);
    const bool vtu = !vtu_written && displacement_requested(cc, *sub) && !model.geometry.grids().empty();
    if ((points || vtu || !parts.parts.empty()) && result_modes.size() > 0) {
      const Eigen::MatrixXd phi_g = se::recover_to_g(problem, result_modes.vectors);
      if (points) {
        r.vectors = eigenvectors(r.subcase, r.table, phi_g, model.dofs, *points);
        r.vectors->superelement = residual_label;
      }
      for (const PartSuperelement& p : parts.parts)
        if (!p.recovery_points.empty()) r.interior_vectors.push_back(part_interior_vectors(p, model, r.table, phi_g));
      if (vtu) {
        t0 = Clock::now();
        try {
          const std::vector<ModeShapesPart> meshes = mode_shapes_parts(deck, parts.parts, r.interior_vectors);
          r.modes_vtu = mode_shapes_vtu(bulk, model, r.table, phi_g, meshes, options.vtu_modes);
          vtu_written = true;
        } catch (const std::invalid_argument& e) {  // a non-finite mode shape value
          r.notes.push_back(fmt::format("the mode shapes were not written for ParaView: {}", e.what()));
        }
        times.modes_vtu += since(t0);
        times.output += since(t0);
      }
    }
    out.subcases.push_back(std::move(r));
  }
  return out;
}

}  // namespace cvm::app
