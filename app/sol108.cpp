// solve_direct_frequency_response: see sol108.hpp.
#include "sol108.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "cvm/superelements/assembler.hpp"
#include "cvm/superelements/dynamic_matrices.hpp"
#include "complex_modes_run.hpp"
#include "complex_sparse_lu.hpp"
#include "deck_lookup.hpp"
#include "frequency_loads.hpp"
#include "residual_assembly.hpp"
#include "sol108_output.hpp"
#include "speed_response.hpp"

namespace cvm::app {
namespace {

using Complex = std::complex<double>;
using Sparse = Eigen::SparseMatrix<Complex>;

std::string where(const bulk::SourceLocation& l) {
  if (l.file.empty()) return "";
  return l.line > 0 ? fmt::format("{}:{}: ", l.file, l.line) : l.file + ": ";
}

/// The MPC columns T (p x |dofs|) of the n-set DOFs `dofs` (p-set indices): u_p = Phi u_d for the
/// d-set (as reduce_to_d builds A_dd), u_p += Phi_s u_s for the prescribed s-set values.
Sparse projection(const se::DirectMatrices& d, const std::vector<int>& dofs) {
  const Eigen::SparseMatrix<double>& t = d.mpc.T;
  std::vector<Eigen::Triplet<Complex>> entries;
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    const int n = d.mpc.n_of_g[static_cast<std::size_t>(dofs[k])];
    if (n < 0) continue;  // an SPC on an MPC-dependent DOF: already an error of reduce_to_d
    for (Eigen::SparseMatrix<double>::InnerIterator it(t, n); it; ++it)
      entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(k), it.value());
  }
  Sparse phi(t.rows(), static_cast<Eigen::Index>(dofs.size()));
  phi.setFromTriplets(entries.begin(), entries.end());
  return phi;
}

bool requested(const bulk::CaseControl& cc, const bulk::Subcase& sub, const char* name) {
  const bulk::CaseCommand* c = cc.lookup(sub, name);
  return c && c->value != "NONE";
}

/// One subcase: errors go to `errors` (and nothing is solved), else the sweep fills `out`.
void solve_subcase(const bulk::Deck& deck, const bulk::Subcase& sub, FrequencyResponseSubcase& out,
                   std::vector<std::string>& errors, const std::vector<PartSuperelement>* parts) {
  const bulk::CaseControl& cc = deck.case_control;
  const bulk::BulkData& bulk = deck.bulk;
  const std::size_t first_error = errors.size();
  out.subcase = sub.id == 0 ? 1 : sub.id;
  const bulk::CaseCommand* dload = cc.lookup(sub, "DLOAD");
  const bulk::CaseCommand* freq = cc.lookup(sub, "FREQUENCY");
  if (!freq) freq = cc.lookup(sub, "FREQ");
  if (!integer_value(dload)) errors.push_back(fmt::format("{}error: SUBCASE {}: SOL 108 needs DLOAD = n",
                                                          where(sub.where), out.subcase));
  if (!integer_value(freq)) errors.push_back(fmt::format("{}error: SUBCASE {}: SOL 108 needs FREQUENCY = n",
                                                         where(sub.where), out.subcase));
  if (errors.size() > first_error) return;
  out.dload = *integer_value(dload);
  out.frequency_set = *integer_value(freq);
  if (const std::string e = wheel_excitation_speed_error(deck, sub, out.dload); !e.empty()) {
    errors.push_back(e);  // a RUNOUT/UNBAL needs the forward speed (SPEED = v)
    return;
  }

  // Assembly, dynamic matrices (with the TYRE/CENTRIF terms at SPEED and the reduced parts) and
  // the d-set, as the complex eigenvalue solutions do.
  SubcaseComplexModes sizes;
  DynamicSubcase s;
  s.parts = parts;
  std::vector<std::string> warnings;
  if (!assemble_dynamic_subcase(deck, sub, out.subcase, sizes, s, errors, warnings, true)) return;
  const se::AssembledModel& model = s.model;
  const se::DynamicMatrices& p = s.p;
  const se::DirectMatrices& d = s.d;

  const FrequencyList list = frequency_list(deck, bulk, out.frequency_set);
  errors.insert(errors.end(), list.errors.begin(), list.errors.end());
  const FrequencyLoadResult load = build_frequency_load(deck, bulk, model, p.dofs, out.dload,
                                                        integer_value(cc.lookup(sub, "LOADSET")), true);
  errors.insert(errors.end(), load.errors.begin(), load.errors.end());
  if (errors.size() > first_error) return;

  for (double f : list.f)
    if (!load.load.enforced_defined_at(f))
      errors.push_back(fmt::format("error: SUBCASE {}: FREQUENCY = {} includes 0 Hz, where an enforced velocity "
                                   "or acceleration (RLOAD TYPE VELO/ACCE) has no displacement; start above 0 Hz",
                                   out.subcase, out.frequency_set));
  if (errors.size() > first_error) return;

  out.dofs = p.dofs;
  out.frequencies = list.f;
  out.d_size = static_cast<int>(d.d_dofs.size());
  out.s_dofs = d.s_dofs;
  out.enforced = load.load.has_enforced();
  const bool spc_forces = requested(cc, sub, "SPCFORCES");
  const Sparse phi = projection(d, d.d_dofs);
  const Sparse phi_t = phi.transpose();
  const Sparse phi_s = projection(d, d.s_dofs);
  const Sparse stiffness = d.K + Complex(0.0, 1.0) * d.K4;
  // The p-set dynamic stiffness A_pp(w) is needed for the coupling of prescribed s-set motion
  // into the d-set, -(K_ds + i w B_ds - w^2 M_ds) u_s, and for the SPC forces q_s = A_sp u_p - P_s.
  const bool need_pset = out.enforced || spc_forces;
  const Sparse stiffness_p = need_pset ? Sparse(p.K + Complex(0.0, 1.0) * p.K4) : Sparse();
  // A d-set DOF with no term at all in K, M, B or K4 (a grid rotation that only solids touch,
  // under PARAM,AUTOSPC,NO) has an undetermined response. Like AUTOSPC, hold it at zero: a unit
  // diagonal in A with zero load, so u = 0 there, as Nastran prints it. A load on such a DOF
  // cannot be carried: that is an error below.
  Sparse pattern = d.K + d.M + d.B + d.K4;
  std::vector<int> null_dofs;
  for (int k = 0; k < pattern.outerSize(); ++k) {
    bool any = false;
    for (Sparse::InnerIterator it(pattern, k); it; ++it) any = any || std::abs(it.value()) > 0.0;
    if (!any) null_dofs.push_back(k);
  }
  Sparse hold(out.d_size, out.d_size);
  for (int k : null_dofs) hold.insert(k, k) = 1.0;
  out.held_dofs = static_cast<int>(null_dofs.size());
  const KeepFreedMemory keep_factor_memory;  // the factor is reallocated at every frequency
  ComplexSparseLu lu;  // one symbolic analysis (the union pattern of K, M, B, K4), a numeric LU per frequency
  Eigen::VectorXcd u_d;
  const auto dof_list = [&](const std::vector<int>& columns) {
    std::string names;
    for (std::size_t k = 0; k < columns.size() && k < 10; ++k)
      names += (k ? ", " : "") + p.dofs.describe(d.d_dofs[static_cast<std::size_t>(columns[k])]);
    return names + (columns.size() > 10 ? ", ..." : "");
  };
  for (double f : list.f) {
    const double w = 2.0 * std::numbers::pi * f;
    Sparse a = stiffness - (w * w) * d.M + Complex(0.0, w) * d.B + hold;
    a.makeCompressed();
    const ComplexSparseLu::Status status = lu.factorize(a);
    if (status != ComplexSparseLu::Status::Ok) {
      // Name the DOFs whose column is all zero at this frequency (e.g. a free mass at 0 Hz), else
      // the columns where the LU met an exact zero pivot (a mechanism, an undamped mode at f).
      std::vector<int> empty;
      for (int k = 0; k < a.outerSize(); ++k) {
        bool any = false;
        for (Sparse::InnerIterator it(a, k); it; ++it) any = any || it.value() != Complex(0.0, 0.0);
        if (!any) empty.push_back(k);
      }
      std::string why;
      if (status == ComplexSparseLu::Status::Failed)
        why = lu.message();
      else if (!empty.empty())
        why = fmt::format("{} DOF(s) have an all-zero column there: {}; constrain them or use PARAM,AUTOSPC,YES",
                          empty.size(), dof_list(empty));
      else if (!lu.zero_pivots().empty())
        why = fmt::format("a zero pivot at {}: an unconstrained undamped mode there, or a mechanism",
                          dof_list(lu.zero_pivots()));
      else
        why = "an unconstrained undamped mode there, or a mechanism";
      errors.push_back(fmt::format("error: SUBCASE {}: the dynamic stiffness is {} at {} Hz ({}); no results were "
                                   "computed",
                                   out.subcase, status == ComplexSparseLu::Status::Failed ? "not factorized" : "singular",
                                   f, why));
      out.u.clear();
      return;
    }
    const Eigen::VectorXcd p_p = load.load.at(f);
    Sparse a_p;
    if (need_pset) a_p = stiffness_p - (w * w) * p.M + Complex(0.0, w) * p.B;
    // u_known = Phi_s u_s: the p-set motion of the prescribed s-set values (u_s = 0 without SPCD).
    Eigen::VectorXcd u_known = Eigen::VectorXcd::Zero(p.dofs.size());
    if (out.enforced) {
      const Eigen::VectorXcd y = load.load.enforced_displacement(f);
      Eigen::VectorXcd u_s(static_cast<Eigen::Index>(d.s_dofs.size()));
      for (std::size_t k = 0; k < d.s_dofs.size(); ++k) u_s[static_cast<Eigen::Index>(k)] = y[d.s_dofs[k]];
      u_known = phi_s * u_s;
    }
    const Eigen::VectorXcd p_d = out.enforced ? Eigen::VectorXcd(phi_t * (p_p - a_p * u_known))
                                              : Eigen::VectorXcd(phi_t * p_p);
    for (int k : null_dofs)
      if (std::abs(p_d[k]) > 0.0) {
        errors.push_back(fmt::format("error: SUBCASE {}: {} is loaded at {} Hz but has no stiffness, mass or "
                                     "damping", out.subcase, p.dofs.describe(d.d_dofs[k]), f));
        out.u.clear();
        return;
      }
    lu.solve(p_d, u_d);
    out.u.push_back(phi * u_d + u_known);
    if (spc_forces) {
      // q_s = Phi_s^T (A_pp u_p - P): the force the constraint applies to hold each s-set DOF.
      const Eigen::VectorXcd q_s = phi_s.transpose() * (a_p * out.u.back() - p_p);
      Eigen::VectorXcd q = Eigen::VectorXcd::Zero(p.dofs.size());
      for (std::size_t k = 0; k < d.s_dofs.size(); ++k) q[d.s_dofs[k]] = q_s[static_cast<Eigen::Index>(k)];
      out.spc_forces.push_back(std::move(q));
    }
  }
  if (parts)
    for (const PartSuperelement& part : *parts)
      if (!part.component.recovery_dofs.empty())
        out.parts.push_back(part_frequency_response(
            part, model, out.u, [&](int point) { return response_point_requested(cc, sub, point); }));
}

}  // namespace

FrequencyResponseOutcome solve_direct_frequency_response(const bulk::Deck& deck, const Sol103Options& options) {
  FrequencyResponseOutcome outcome;
  StageTimes times;
  std::vector<std::string> warnings;  // the parts' warnings were printed by the check already
  const DynamicParts parts = reduce_dynamic_parts(deck, times, options, outcome.errors, warnings);
  if (!outcome.ok()) return outcome;
  outcome.components = parts.reports;
  for (const bulk::Subcase* sub : residual_subcases(deck.case_control)) {
    FrequencyResponseSubcase s;
    solve_subcase(deck, *sub, s, outcome.errors, parts.parts());
    outcome.subcases.push_back(std::move(s));
  }
  if (!outcome.ok()) outcome.subcases.clear();
  return outcome;
}

}  // namespace cvm::app
