#include "complex_modes_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "cvm/superelements/assembler.hpp"
#include "cvm/tyre_boundary/boundary_terms.hpp"
#include "cvm/tyre_boundary/speeds.hpp"
#include "deck_lookup.hpp"
#include "part_superelements.hpp"
#include "point_type.hpp"
#include "residual_assembly.hpp"

namespace cvm::app {

namespace {

/// PARAM,AUTOSPC (default YES), overridden by the case-control AUTOSPC command of the subcase.
bool autospc_of(const bulk::Deck& deck, const bulk::Subcase& sub) {
  bool on = true;
  if (const bulk::Param* p = param(deck.bulk, "AUTOSPC")) on = p->value1 != "NO";
  if (const bulk::CaseCommand* c = deck.case_control.lookup(sub, "AUTOSPC")) on = c->value != "NO";
  return on;
}

/// P = T S of reduce_to_d: column k is the column of T of the k-th d-set DOF.
Eigen::SparseMatrix<se::Complex> p_of_d(const se::DirectMatrices& d) {
  std::vector<Eigen::Triplet<se::Complex>> entries;
  for (std::size_t k = 0; k < d.d_dofs.size(); ++k) {
    const int n = d.mpc.n_of_g[static_cast<std::size_t>(d.d_dofs[k])];
    for (Eigen::SparseMatrix<double>::InnerIterator it(d.mpc.T, n); it; ++it)
      entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(k), it.value());
  }
  Eigen::SparseMatrix<se::Complex> p(d.mpc.T.rows(), static_cast<Eigen::Index>(d.d_dofs.size()));
  p.setFromTriplets(entries.begin(), entries.end());
  return p;
}

}  // namespace

std::vector<const bulk::Subcase*> complex_subcases(const bulk::CaseControl& cc) { return residual_subcases(cc); }

DynamicParts reduce_dynamic_parts(const bulk::Deck& deck, StageTimes& times, const Sol103Options& options,
                                  std::vector<std::string>& errors, std::vector<std::string>& warnings) {
  DynamicParts out;
  if (!has_superelements(deck)) return out;
  out.outcome = reduce_parts(deck, times, options.cache_dir, options.deck_dir, std::nullopt, options.memory);
  warnings.insert(warnings.end(), out.outcome.warnings.begin(), out.outcome.warnings.end());
  errors.insert(errors.end(), out.outcome.errors.begin(), out.outcome.errors.end());
  for (const PartSuperelement& p : out.outcome.parts) out.reports.push_back(component_report(p));
  return out;
}

bool prepare_dynamic_subcase(const bulk::Deck& deck, const bulk::Subcase& sub, int subcase_id,
                             SubcaseComplexModes& r, DynamicSubcase& s, std::vector<std::string>& errors,
                             std::vector<std::string>& warnings, bool first) {
  const bulk::CaseControl& cc = deck.case_control;
  const std::string where = fmt::format("SUBCASE {}", subcase_id);
  r.subcase = subcase_id;
  // The method first: a deck without CMETHOD fails before any assembly.
  const std::optional<int> cmethod = integer_value(cc.lookup(sub, "CMETHOD"));
  if (!cmethod) {
    errors.push_back(fmt::format("{}: no CMETHOD = n selects the complex eigenvalue method (EIGC) that SOL {} needs",
                                 where, deck.executive.sol.value_or(0)));
    return false;
  }
  s.method = complex_method(deck.bulk, *cmethod);
  if (!s.method.options) {
    errors.push_back(fmt::format("{}: {}", where, s.method.error));
    return false;
  }
  r.method = s.method.source;
  r.notes.insert(r.notes.end(), s.method.notes.begin(), s.method.notes.end());
  return assemble_dynamic_subcase(deck, sub, subcase_id, r, s, errors, warnings, first);
}

bool assemble_dynamic_subcase(const bulk::Deck& deck, const bulk::Subcase& sub, int subcase_id,
                              SubcaseComplexModes& r, DynamicSubcase& s, std::vector<std::string>& errors,
                              std::vector<std::string>& warnings, bool first) {
  const bulk::CaseControl& cc = deck.case_control;
  const std::string where = fmt::format("SUBCASE {}", subcase_id);
  r.subcase = subcase_id;
  if (has_superelements(deck) && !s.parts) {
    // The parts would otherwise be left out silently.
    errors.push_back(fmt::format("SOL {} does not support part superelements (BEGIN SUPER) in this run yet",
                                 deck.executive.sol.value_or(0)));
    return false;
  }
  bulk::DiagnosticSink sink;
  // The residual bulk data: the deck's, with the modal scalar points of the parts; then the
  // rolling-vehicle cards' (TYRE, CENTRIF) slip-angle EPOINTs, so the DofMap numbers them; the
  // speed terms join the p-set matrices below.
  static const std::vector<PartSuperelement> no_parts;
  const std::vector<PartSuperelement>& parts = s.parts ? *s.parts : no_parts;
  // The slip points first: their generated ids come from the deck's own points (as `cvm expand`
  // numbers them), not from the parts' automatic modal points.
  const bool rolling = tyre::has_boundary_cards(deck.bulk);
  const bulk::BulkData with_slip = rolling ? tyre::with_slip_points(deck.bulk) : bulk::BulkData{};
  bulk::BulkData residual_storage;
  const bulk::BulkData& bulk = residual_bulk(rolling ? with_slip : deck.bulk, parts, residual_storage);
  const se::AssemblyOptions ao =
      se::assembly_options(deck, bulk, integer_value(cc.lookup(sub, "SPC")).value_or(0),
                           integer_value(cc.lookup(sub, "MPC")).value_or(0));
  s.model = se::assemble_model(deck, bulk, ao, sink);
  if (!sink.has_errors() && !parts.empty()) {
    // The reduced parts' K and M join the g-set before the dynamic matrices are formed (so
    // AUTOSPC and the real modes of SOL 110/111 see them), their B and K4 the p-set after.
    add_components(s.model, parts, errors);
    if (!errors.empty()) return false;
  }
  if (!sink.has_errors()) {
    const se::DynamicSelection sel = se::dynamic_selection(cc, sub, sink);
    if (!sink.has_errors()) s.p = se::assemble_dynamic_matrices(deck, bulk, s.model, sel, sink);
    if (!sink.has_errors() && !parts.empty()) add_component_damping(s.p, s.model, parts, errors);
    if (!errors.empty()) return false;
  }
  if (!sink.has_errors()) {
    s.speeds = tyre::subcase_speeds(deck, sub, sink);
    if (rolling && !sink.has_errors()) {
      const tyre::PartLateralInertia inertia = part_lateral_inertia(deck.bulk, parts, s.model, s.p, errors);
      if (!errors.empty()) return false;
      s.speed_terms = tyre::boundary_speed_terms(deck, bulk, s.p, sink, &inertia);
      if (s.speeds.empty())
        errors.push_back(fmt::format("{}: TYRE/CENTRIF cards need a forward speed: SPEED = v in case control", where));
      else if (s.speeds.size() == 1 && !sink.has_errors())
        tyre::add_speed_terms(s.p, *s.speed_terms, s.speeds.front());
      else if (s.speeds.size() > 1 && s.speed_sweep && !sink.has_errors()) {
        // The constant part joins the structure now, so AUTOSPC, the d-set and SOL 110's real
        // modes see the vertical tyre springs; the sweep evaluates the V and 1/V parts per speed.
        se::SpeedTerms constant;
        constant.K.constant = s.speed_terms->K.constant;
        constant.B.constant = s.speed_terms->B.constant;
        constant.M.constant = s.speed_terms->M.constant;
        tyre::add_speed_terms(s.p, constant, s.speeds.front());
      } else if (s.speeds.size() > 1)  // only the sweep driver consumes a list: never solve without the terms
        errors.push_back(fmt::format("{}: SPEED(LIST) selects {} speeds; this solution runs one speed (SPEED = v)",
                                     where, s.speeds.size()));
    }
  }
  for (const bulk::Diagnostic& d : sink.diagnostics()) {
    if (d.severity == bulk::Severity::Error) errors.push_back(bulk::format_diagnostic(d));
    if (d.severity == bulk::Severity::Warning && first) warnings.push_back(bulk::format_diagnostic(d));
  }
  if (!errors.empty()) return false;
  s.d = se::reduce_to_d(s.p, s.model, autospc_of(deck, sub));
  for (const std::string& e : s.d.errors) errors.push_back(fmt::format("{}: {}", where, e));
  if (!errors.empty()) return false;
  if (s.d.d_dofs.empty()) {
    errors.push_back(fmt::format("{}: the d-set is empty (every DOF is constrained)", where));
    return false;
  }
  s.p_of_d = p_of_d(s.d);
  r.g_size = s.p.dofs.size();
  r.d_size = static_cast<int>(s.d.d_dofs.size());
  return true;
}

postproc::ComplexEigenSummary complex_summary_table(int subcase, const modal::ComplexModes& modes) {
  postproc::ComplexEigenSummary t;
  t.subcase = subcase;
  const Eigen::VectorXd f = modes.frequencies_hz();
  const Eigen::VectorXd g = modes.damping_coefficients();
  for (Eigen::Index j = 0; j < modes.size(); ++j) {
    postproc::ComplexRoot root;
    root.root = static_cast<int>(j) + 1;
    root.extraction_order = modes.extraction_order.size() > j ? modes.extraction_order(j) : root.root;
    root.real = modes.eigenvalues(j).real();
    root.imag = modes.eigenvalues(j).imag();
    root.frequency = f(j);
    root.damping = g(j);
    t.roots.push_back(root);
  }
  return t;
}

postproc::ComplexEigenvectors complex_eigenvectors(int subcase, const modal::ComplexModes& modes,
                                                   const Eigen::MatrixXcd& x_p, const se::DofMap& dofs,
                                                   const std::vector<int>& points) {
  postproc::ComplexEigenvectors out;
  out.subcase = subcase;
  for (Eigen::Index j = 0; j < x_p.cols(); ++j) {
    postproc::ComplexEigenvector v;
    v.root = static_cast<int>(j) + 1;
    v.eigenvalue = modes.eigenvalues(j);
    for (int id : points) {
      const se::PointDofs* p = dofs.point(id);
      postproc::ComplexPointValues pv;
      pv.point_id = id;
      pv.type = point_type(p->kind);
      for (int c = 0; c < p->count; ++c) pv.values[static_cast<std::size_t>(c)] = x_p(p->first + c, j);
      v.points.push_back(pv);
    }
    out.roots.push_back(std::move(v));
  }
  return out;
}

std::string complex_status_error(const std::string& where, const modal::ComplexEigenSummary& summary) {
  using modal::ComplexEigenStatus;
  if (summary.status == ComplexEigenStatus::Converged || summary.status == ComplexEigenStatus::NoRootsInRegion ||
      summary.status == ComplexEigenStatus::LargeResidual)
    return {};
  return fmt::format("{}: the complex eigen solution failed ({}): {}", where, modal::to_string(summary.status),
                     summary.message.empty() ? summary.brief_report() : summary.message);
}

}  // namespace cvm::app
