#include "sol101.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>

#include "cvm/superelements/assembler.hpp"
#include "cvm/superelements/load_vectors.hpp"
#include "cvm/superelements/static_solution.hpp"
#include "cvm/tyre_boundary/static_springs.hpp"
#include "deck_lookup.hpp"
#include "load_resultants.hpp"
#include "part_plan.hpp"
#include "part_superelements.hpp"
#include "residual_assembly.hpp"
#include "static_element_output.hpp"
#include "static_part_recovery.hpp"
#include "static_requests.hpp"

namespace cvm::app {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Adds each part's reduced load of set `load_set` (a column of T^T P) to the residual load.
void add_part_loads(const se::AssembledModel& residual, const std::vector<PartSuperelement>& parts, int load_set,
                    Eigen::VectorXd& p_g, std::vector<std::string>& errors) {
  for (const PartSuperelement& part : parts) {
    const se::ReducedComponent& c = part.component;
    for (std::size_t j = 0; j < c.load_ids.size(); ++j) {
      if (c.load_ids[j] != load_set) continue;
      const std::vector<int> rows = component_rows(residual, part, errors);
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i] >= 0) p_g(rows[i]) += c.loads(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
  }
}

struct SubcaseInput {
  const bulk::Subcase* sub = nullptr;
  StaticSubcase result;
  se::StaticLoadCase load;
};

}  // namespace

Sol101Outcome run_sol101(const bulk::Deck& deck, StageTimes& times, const Sol103Options& options) {
  Sol101Outcome out;
  const bulk::CaseControl& cc = deck.case_control;
  se::StaticOptions static_options;
  if (const bulk::Param* p = param(deck.bulk, "AUTOSPC")) static_options.reduction.autospc = p->value1 != "NO";
  if (const bulk::Param* p = param(deck.bulk, "EPZERO"); p && p->real()) static_options.reduction.epzero = *p->real();
  if (const bulk::Param* p = param(deck.bulk, "MAXRATIO"); p && p->real()) static_options.max_ratio = *p->real();

  PartsOutcome parts;
  if (has_superelements(deck)) {
    parts = reduce_parts(deck, times, options.cache_dir, options.deck_dir, std::nullopt, options.memory);
    out.warnings.insert(out.warnings.end(), parts.warnings.begin(), parts.warnings.end());
    out.errors = parts.errors;
    if (!out.ok()) return out;
    for (const PartSuperelement& p : parts.parts) {
      if (p.fixed_interface) out.fixed_interface.push_back(*p.fixed_interface);
      out.components.push_back(component_report(p));
    }
  }
  const std::optional<int> residual_label = parts.parts.empty() ? std::nullopt : std::optional<int>(0);
  bulk::BulkData residual_storage;
  const bulk::BulkData& bulk = residual_bulk(deck.bulk, parts.parts, residual_storage);

  // Subcases with the same SPC and MPC sets share the assembly and the factorization of K_ff.
  std::map<std::pair<int, int>, std::vector<const bulk::Subcase*>> groups;
  for (const bulk::Subcase* sub : residual_subcases(cc))
    groups[{integer_value(cc.lookup(*sub, "SPC")).value_or(0), integer_value(cc.lookup(*sub, "MPC")).value_or(0)}]
        .push_back(sub);

  for (const auto& [constraint_sets, subs] : groups) {
    auto t0 = Clock::now();
    bulk::DiagnosticSink sink;
    const se::AssemblyOptions ao = se::assembly_options(deck, bulk, constraint_sets.first, constraint_sets.second);
    auto model = std::make_shared<se::AssembledModel>(se::assemble_model(deck, bulk, ao, sink));
    // TYRE KZ joins K before AUTOSPC and the solve, as a CELAS2 would (docs/tyre_boundary.md).
    const std::string tyre_note = sink.has_errors() ? std::string() : tyre::add_static_tyre_springs(deck, bulk, *model, sink);
    times.assemble += since(t0);
    for (const bulk::Diagnostic& d : sink.diagnostics()) {
      if (d.severity == bulk::Severity::Error) out.errors.push_back(bulk::format_diagnostic(d));
      if (d.severity == bulk::Severity::Warning && out.subcases.empty()) out.warnings.push_back(bulk::format_diagnostic(d));
    }
    if (!out.ok()) return out;

    std::vector<SubcaseInput> inputs;
    for (const bulk::Subcase* sub : subs) {
      SubcaseInput in;
      in.sub = sub;
      in.result.subcase = sub->id == 0 ? 1 : sub->id;
      in.result.g_size = model->dofs.size();
      in.result.load_set = integer_value(cc.lookup(*sub, "LOAD")).value_or(0);
      in.load.p_g = Eigen::VectorXd::Zero(model->dofs.size());
      const std::string where = fmt::format("SUBCASE {}", in.result.subcase);
      if (!tyre_note.empty()) in.result.notes.push_back(tyre_note);
      if (in.result.load_set > 0) {
        se::LoadVectorResult lv = se::assemble_load_vector(deck, bulk, *model, in.result.load_set);
        for (const std::string& e : lv.errors) out.errors.push_back(e);
        in.load.p_g = std::move(lv.p);
        in.load.enforced = std::move(lv.enforced);
        add_part_loads(*model, parts.parts, in.result.load_set, in.load.p_g, out.errors);
      } else {
        in.result.notes.push_back(fmt::format("{} selects no LOAD: the applied load is zero", where));
      }
      inputs.push_back(std::move(in));
    }
    if (!out.ok()) return out;
    // The parts join after the residual's loads are formed: a GRAV of the main bulk data acts on the
    // residual's own mass only (each part's GRAV is in its own section, reduced into T^T P).
    t0 = Clock::now();
    add_components(*model, parts.parts, out.errors);
    times.assemble += since(t0);
    if (!out.ok()) return out;

    t0 = Clock::now();
    std::vector<se::StaticLoadCase> loads;
    for (const SubcaseInput& in : inputs) loads.push_back(in.load);
    const se::StaticSolution solution = se::solve_static(*model, loads, static_options);
    times.eigen += since(t0);  // the solve stage
    for (const std::string& e : solution.errors) out.errors.push_back(e);
    if (!out.ok()) return out;

    for (std::size_t l = 0; l < inputs.size(); ++l) {
      SubcaseInput& in = inputs[l];
      StaticSubcase& r = in.result;
      const auto col = static_cast<Eigen::Index>(l);
      r.f_size = static_cast<int>(solution.f_dofs.size());
      r.autospc = solution.autospc;
      r.residual = solution.residuals.empty() ? 0.0 : solution.residuals[l];
      r.epsilon = solution.epsilons.empty() ? 0.0 : solution.epsilons[l];
      StaticResults& res = r.residual_results;
      res.superelement = residual_label;
      res.model = model;
      res.bulk = &bulk;
      res.u_g = solution.u_g.col(col);
      res.spc_g = solution.spc_forces.col(col);
      res.p_g = in.load.p_g;
      res.s_dofs = solution.s_dofs;
      fill_static_requests(cc, *in.sub, res);
      recover_static_elements(deck, res);
      r.print_spc_resultant = cc.lookup(*in.sub, "SPCFORCES") != nullptr;
      for (const PartSuperelement& part : parts.parts) {
        std::optional<StaticResults> interior =
            recover_part_static(deck, part, *model, res.u_g, r.load_set, static_options, out.errors);
        if (!out.ok()) return out;
        if (!interior) {
          r.notes.push_back(fmt::format("SUPERELEMENT {} is external (no bulk data): its interior is not recovered",
                                        part.seid));
          continue;
        }
        fill_static_requests(cc, *in.sub, *interior);
        recover_static_elements(deck, *interior);
        r.part_results.push_back(std::move(*interior));
      }
      out.subcases.push_back(std::move(r));
    }
  }
  std::stable_sort(out.subcases.begin(), out.subcases.end(),
                   [](const StaticSubcase& a, const StaticSubcase& b) { return a.subcase < b.subcase; });
  return out;
}

}  // namespace cvm::app
