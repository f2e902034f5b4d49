// frequency_response_files / run_direct_frequency_response: see sol108_output.hpp.
#include "sol108_output.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <numbers>
#include <set>
#include <sstream>

#include "cvm/postproc/complex_vector_table.hpp"
#include "cvm/postproc/f06_writer.hpp"
#include "cvm/postproc/nastran_hdf5.hpp"
#include "cvm/postproc/nastran_number_format.hpp"
#include "cvm/postproc/punch_writer.hpp"
#include "f06_pages.hpp"
#include "part_superelements.hpp"
#include "point_type.hpp"
#include "random_response.hpp"

namespace cvm::app {
namespace {

using Complex = std::complex<double>;

/// The values of `quantity` at every selected point of `dofs` (responses `u`): u times 1, i w or
/// -w^2, or the SPC forces at the points that have a constrained DOF (as SOL 101 prints them).
postproc::ComplexVectors vectors(const bulk::CaseControl& cc, const bulk::CaseCommand& c,
                                 const FrequencyResponseSubcase& s, postproc::VectorQuantity quantity,
                                 const se::DofMap& dofs, const std::vector<Eigen::VectorXcd>& u) {
  postproc::ComplexVectors v;
  v.quantity = quantity;
  v.subcase = s.subcase;
  const bool spc = quantity == postproc::VectorQuantity::SpcForce;
  std::set<int> constrained;
  for (int g : s.s_dofs) constrained.insert(s.dofs.locate(g).first->id);
  for (std::size_t i = 0; i < s.frequencies.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * s.frequencies[i];
    const Complex factor = quantity == postproc::VectorQuantity::Velocity       ? Complex(0.0, w)
                           : quantity == postproc::VectorQuantity::Acceleration ? Complex(-w * w, 0.0)
                                                                                : Complex(1.0, 0.0);
    const Eigen::VectorXcd& x = spc ? s.spc_forces[i] : u[i];
    postproc::ComplexVectorsAtFrequency at{s.frequencies[i], {}};
    if (i < s.speeds.size()) v.labels.push_back("SPEED = " + postproc::format_e(s.speeds[i]));
    for (const se::PointDofs& p : dofs.points()) {
      if (!request_selects(cc, c, p.id) || (spc && !constrained.count(p.id))) continue;
      postproc::ComplexPointValues pv;
      pv.point_id = p.id;
      pv.type = point_type(p.kind);
      for (int k = 0; k < p.count && k < 6; ++k) pv.values[static_cast<std::size_t>(k)] = factor * x[p.first + k];
      at.points.push_back(pv);
    }
    v.frequencies.push_back(std::move(at));
  }
  return v;
}

/// The residual's vectors.
postproc::ComplexVectors vectors(const bulk::CaseControl& cc, const bulk::CaseCommand& c,
                                 const FrequencyResponseSubcase& s, postproc::VectorQuantity quantity) {
  return vectors(cc, c, s, quantity, s.dofs, s.u);
}

/// The vectors inside part `r` at the recovered points (the part's subcase chose them) that the
/// residual request `c` selects.
postproc::ComplexVectors part_vectors(const bulk::CaseControl& cc, const bulk::CaseCommand& c,
                                      const FrequencyResponseSubcase& s, const PartFrequencyResponse& r,
                                      postproc::VectorQuantity quantity) {
  postproc::ComplexVectors v = vectors(cc, c, s, quantity, r.dofs, r.u);
  v.superelement = r.seid;
  return v;
}

/// The part's response restricted to the requested points.
PartFrequencyResponse requested_part(const bulk::CaseControl& cc, const FrequencyResponseSubcase& s,
                                     const PartFrequencyResponse& r) {
  std::vector<int> grids, scalars;
  for (const se::PointDofs& p : r.dofs.points())
    if (response_point_requested(cc, subcase_named(cc, s.subcase), p.id)) (p.kind == se::PointKind::Grid ? grids : scalars).push_back(p.id);
  PartFrequencyResponse out;
  out.seid = r.seid;
  out.dofs = se::DofMap(grids, scalars, {});
  for (const Eigen::VectorXcd& u : r.u) {
    Eigen::VectorXcd x(out.dofs.size());
    for (const se::PointDofs& p : out.dofs.points())
      for (int k = 0; k < p.count; ++k) x(p.first + k) = u(r.dofs.point(p.id)->first + k);
    out.u.push_back(std::move(x));
  }
  return out;
}

/// The residual points the CSV and .h5 hold: those the subcase's requests select, or every
/// point when it has none (the files then still show the whole response).
std::vector<const se::PointDofs*> requested_residual(const bulk::CaseControl& cc, const FrequencyResponseSubcase& s) {
  const bulk::Subcase& sub = subcase_named(cc, s.subcase);
  const bool any = has_response_request(cc, sub);
  std::vector<const se::PointDofs*> points;
  for (const se::PointDofs& p : s.dofs.points())
    if (!any || response_point_requested(cc, sub, p.id)) points.push_back(&p);
  return points;
}

std::vector<const se::PointDofs*> all_points(const se::DofMap& dofs) {
  std::vector<const se::PointDofs*> points;
  for (const se::PointDofs& p : dofs.points()) points.push_back(&p);
  return points;
}

/// The CSV rows of `points` of one set (the residual's, or a part's recovered ones).
void csv_rows(std::string& out, const FrequencyResponseSubcase& s, const std::vector<const se::PointDofs*>& points,
              const std::vector<Eigen::VectorXcd>& u) {
  for (std::size_t i = 0; i < s.frequencies.size(); ++i)
    for (const se::PointDofs* pp : points)
      for (int k = 0; k < pp->count; ++k) {
        const se::PointDofs& p = *pp;
        const Complex z = u[i][p.first + k];
        const auto [mag, phase] = postproc::complex_parts(z, postproc::ComplexForm::MagnitudePhase);
        out += fmt::format("{},{:.9e},{},{},{:.9e},{:.9e},{:.9e},{:.6f}\n", s.subcase, s.frequencies[i], p.id,
                           p.kind == se::PointKind::Grid ? k + 1 : 0, z.real(), z.imag(), mag, phase);
      }
}

/// Residual points first, then each part's recovered points that a residual request selects
/// (part grid ids are unique in a vehicle deck; a part point that repeats a residual id shows twice).
std::string csv(const bulk::CaseControl& cc, const FrequencyResponseOutcome& outcome) {
  std::string out = "subcase,frequency,point,component,real,imag,magnitude,phase_deg\n";
  for (const FrequencyResponseSubcase& s : outcome.subcases) {
    csv_rows(out, s, requested_residual(cc, s), s.u);
    for (const PartFrequencyResponse& r : s.parts) {
      const PartFrequencyResponse kept = requested_part(cc, s, r);
      csv_rows(out, s, all_points(kept.dofs), kept.u);
    }
  }
  return out;
}

}  // namespace

bool has_response_request(const bulk::CaseControl& cc, const bulk::Subcase& sub) {
  for (const char* name : {"DISPLACEMENT", "VELOCITY", "ACCELERATION"})
    if (const bulk::CaseCommand* c = cc.lookup(sub, name); c && c->value != "NONE") return true;
  return false;
}

bool response_point_requested(const bulk::CaseControl& cc, const bulk::Subcase& sub, int point) {
  for (const char* name : {"DISPLACEMENT", "VELOCITY", "ACCELERATION"})
    if (const bulk::CaseCommand* c = cc.lookup(sub, name); c && c->value != "NONE" && request_selects(cc, *c, point))
      return true;
  return false;
}

bool request_selects(const bulk::CaseControl& cc, const bulk::CaseCommand& c, int point) {
  if (c.value.empty() || c.value == "ALL") return true;
  if (c.value == "NONE") return false;
  try {
    const auto s = cc.sets.find(std::stoi(c.value));
    return s != cc.sets.end() && s->second.contains(point);
  } catch (const std::exception&) {
    return false;
  }
}

OutputFiles frequency_response_files(const bulk::Deck& deck, const FrequencyResponseOutcome& outcome,
                                     const std::string& stem, const SubcasePrologue& before_vectors) {
  const bulk::CaseControl& cc = deck.case_control;
  std::ostringstream f06, pch;
  postproc::F06Writer writer(f06, header_for(cc, cc.global));
  postproc::PunchWriter punch(pch);
  const std::pair<const char*, postproc::VectorQuantity> requests[] = {
      {"DISPLACEMENT", postproc::VectorQuantity::Displacement},
      {"VELOCITY", postproc::VectorQuantity::Velocity},
      {"ACCELERATION", postproc::VectorQuantity::Acceleration},
      {"SPCFORCES", postproc::VectorQuantity::SpcForce}};
  for (const FrequencyResponseSubcase& s : outcome.subcases) {
    const bulk::Subcase& sub = subcase_named(cc, s.subcase);
    const postproc::PageHeader page = header_for(cc, sub);
    writer.set_header(page);
    writer.set_context(std::nullopt, s.subcase);
    if (before_vectors) before_vectors(writer, static_cast<std::size_t>(&s - outcome.subcases.data()));
    for (const auto& [name, quantity] : requests) {
      const bulk::CaseCommand* c = cc.lookup(sub, name);
      if (!c || c->value == "NONE") continue;
      if (quantity == postproc::VectorQuantity::SpcForce && s.spc_forces.size() != s.frequencies.size()) continue;
      const auto has = [&](const char* word) { return c->options.find(word) != std::string::npos; };
      const auto form = has("PHASE") ? postproc::ComplexForm::MagnitudePhase : postproc::ComplexForm::RealImaginary;
      const auto sort = has("SORT2") ? postproc::SortOrder::Sort2 : postproc::SortOrder::Sort1;
      std::vector<postproc::ComplexVectors> sets{vectors(cc, *c, s, quantity)};
      // Points inside part superelements (their own subcase's DISPLACEMENT chose them), under a
      // SUPERELEMENT n header as Nastran prints them.
      if (quantity != postproc::VectorQuantity::SpcForce)
        for (const PartFrequencyResponse& r : s.parts)
          if (postproc::ComplexVectors v = part_vectors(cc, *c, s, r, quantity);
              !v.frequencies.empty() && !v.frequencies.front().points.empty())
            sets.push_back(std::move(v));
      for (const postproc::ComplexVectors& v : sets) {
        // (PUNCH) alone punches without printing, as Nastran does; (PRINT,PUNCH) does both.
        if (!has("PUNCH") || has("PRINT")) postproc::write_complex_vectors(writer, v, form, sort);
        if (has("PUNCH")) punch.write_complex_vectors(v, form, sort, {page.title, page.subtitle, page.label});
      }
      writer.set_context(std::nullopt, s.subcase);
    }
  }
  OutputFiles files;
  // RANDOM = SID: response PSDs and RMS from these FRFs (random_response.hpp).
  const std::string random_tables = add_random_response_files(deck, outcome, stem, files);
  files.add(stem + ".f06", f06.str() + random_tables);
  if (punch.line_number() > 0) files.add(stem + ".pch", pch.str());
  files.add(stem + "_frf.csv", csv(cc, outcome));
  // The displacement of the points the CSV holds, in the MSC Nastran HDF5 schema.
  postproc::NastranHdf5Results h5;
  const bulk::CaseCommand all;  // no value: every point
  for (const FrequencyResponseSubcase& s : outcome.subcases) {
    se::DofMap kept_dofs;
    {
      std::vector<int> grids, scalars;
      for (const se::PointDofs* p : requested_residual(cc, s))
        (p->kind == se::PointKind::Grid ? grids : scalars).push_back(p->id);
      kept_dofs = se::DofMap(grids, scalars, {});
    }
    std::vector<Eigen::VectorXcd> kept_u;
    for (const Eigen::VectorXcd& u : s.u) {
      Eigen::VectorXcd x(kept_dofs.size());
      for (const se::PointDofs& p : kept_dofs.points())
        x.segment(p.first, p.count) = u.segment(s.dofs.point(p.id)->first, p.count);
      kept_u.push_back(std::move(x));
    }
    h5.displacements.push_back(vectors(cc, all, s, postproc::VectorQuantity::Displacement, kept_dofs, kept_u));
    for (const PartFrequencyResponse& r : s.parts) {
      const PartFrequencyResponse kept = requested_part(cc, s, r);
      h5.displacements.push_back(part_vectors(cc, all, s, kept, postproc::VectorQuantity::Displacement));
    }
  }
  files.add(stem + ".h5", postproc::nastran_hdf5_image(h5));
  return files;
}

int run_direct_frequency_response(const std::string& deck_path, const std::string& out_dir, const bulk::Deck& deck,
                                  const Sol103Options& options) {
  FrequencyResponseOutcome outcome;
  try {
    outcome = solve_direct_frequency_response(deck, options);
  } catch (const std::exception& e) {
    std::cerr << "cvm run: error: internal error in the SOL 108 solution (" << e.what() << "); no results were written\n";
    return 1;
  }
  if (!outcome.ok()) {
    for (const std::string& e : outcome.errors) std::cerr << e << "\n";
    std::cerr << "cvm run: error: the SOL 108 solution stopped; no results were written\n";
    return 1;
  }
  std::vector<std::filesystem::path> written;
  try {
    written = frequency_response_files(deck, outcome, std::filesystem::path(deck_path).stem().string())
                  .write_all(out_dir.empty() ? std::filesystem::path(".") : std::filesystem::path(out_dir));
  } catch (const std::exception& e) {
    std::cerr << "cvm run: error: " << e.what() << "\n";
    return 1;
  }
  std::cout << fmt::format("cvm run {}: SOL 108 direct frequency response, {} subcase(s)\n", deck_path,
                           outcome.subcases.size());
  print_component_reports(outcome.components);
  for (const FrequencyResponseSubcase& s : outcome.subcases)
    std::cout << fmt::format("  SUBCASE {}: DLOAD = {}, FREQUENCY = {}: {} frequencies, p-set {} DOFs, d-set {} DOFs "
                             "({} without stiffness, mass or damping held at zero)\n",
                             s.subcase, s.dload, s.frequency_set, s.frequencies.size(), s.dofs.size(), s.d_size,
                             s.held_dofs);
  for (const auto& p : written) std::cout << "  wrote " << p.string() << "\n";
  return 0;
}

}  // namespace cvm::app
