#include "part_plan.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "cvm/superelements/dof_map.hpp"
#include "sol103.hpp"

namespace cvm::app {

namespace {

/// Main-bulk PARAMs the part reduction never reads (they act on the residual's dynamic matrices
/// or on output only): left out of the content hash, so a dynamic analysis of the same model
/// reuses the parts its real-modes run reduced.
bool residual_only_param(const std::string& name) {
  for (const char* n : {"G", "W3", "W4", "KDAMP", "GRDPNT", "CVMLUNIT", "MODACC"})
    if (name == n) return true;
  return false;
}


std::optional<int> first_integer(const std::string& text) {
  try {
    std::size_t used = 0;
    return std::stoi(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

const bulk::Sebulk* sebulk_of(const bulk::Deck& deck, int seid) {
  for (const bulk::Sebulk& s : deck.bulk.sebulks)
    if (s.seid == seid) return &s;
  return nullptr;
}

/// Part point -> residual point from SECONCT cards between `seid` and the residual.
std::map<int, int> seconct_pairs(const bulk::Deck& deck, int seid, std::vector<std::string>& errors) {
  std::map<int, int> out;
  for (const bulk::Seconct& c : deck.bulk.seconcts) {
    const bool forward = c.seida == seid && c.seidb == 0, reverse = c.seida == 0 && c.seidb == seid;
    if (!forward && !reverse) {
      if (c.seida == seid || c.seidb == seid)
        errors.push_back(fmt::format("{}: SECONCT {} {}: connections between two superelements are not "
                                     "supported yet (connect each to the residual, SEIDB = 0)",
                                     where_of(deck, c.origin), c.seida, c.seidb));
      continue;
    }
    for (const bulk::SeconctPair& p : c.pairs) out[forward ? p.a : p.b] = forward ? p.b : p.a;
  }
  return out;
}

/// Part grids at the position of a residual grid (within `tol`): part grid -> residual grid.
std::map<int, int> coincident_grids(const se::ModelGeometry& part, const se::ModelGeometry& residual, double tol) {
  std::vector<const se::GridPoint*> by_x;
  for (const se::GridPoint& g : part.grids()) by_x.push_back(&g);
  std::sort(by_x.begin(), by_x.end(), [](auto* a, auto* b) { return a->position.x() < b->position.x(); });
  std::map<int, int> out;
  for (const se::GridPoint& r : residual.grids()) {
    auto it = std::lower_bound(by_x.begin(), by_x.end(), r.position.x() - tol,
                               [](const se::GridPoint* g, double x) { return g->position.x() < x; });
    for (; it != by_x.end() && (*it)->position.x() <= r.position.x() + tol; ++it)
      if (((*it)->position - r.position).norm() <= tol && !out.count((*it)->id)) out[(*it)->id] = r.id;
  }
  return out;
}

/// The part's points as a DofMap (no assembly needed).
se::DofMap part_points(const bulk::BulkData& b) {
  std::vector<int> grids, scalars, extras;
  for (const bulk::Grid& g : b.grids) grids.push_back(g.id);
  for (const bulk::Spoint& s : b.spoints) scalars.insert(scalars.end(), s.ids.begin(), s.ids.end());
  for (const bulk::Epoint& e : b.epoints) extras.insert(extras.end(), e.ids.begin(), e.ids.end());
  return se::DofMap(grids, scalars, extras);
}

template <class Card>
void append_cards(std::string& text, const std::vector<Card>& cards, int seid) {
  for (const Card& c : cards)
    if (c.seid == seid) bulk::write_card(text, c, bulk::FieldFormat::Large);
}

}  // namespace

std::string where_of(const bulk::Deck& deck, const bulk::CardOrigin& origin) {
  const bulk::SourceLocation w = deck.location(origin);
  return w.line > 0 ? fmt::format("{}:{}", w.file, w.line) : std::string("(bulk data)");
}

bool has_super_command(const bulk::Subcase& subcase) { return subcase.find("SUPER") != nullptr; }

bool subcase_applies_to(const bulk::CaseControl& cc, const bulk::Subcase& subcase, int seid) {
  const bulk::CaseCommand* c = subcase.find("SUPER");
  if (!c) return false;
  if (c->value.rfind("ALL", 0) == 0) return true;
  const std::optional<int> n = first_integer(c->value);
  if (!n) return false;
  if (const auto it = cc.sets.find(*n); it != cc.sets.end()) return it->second.contains(seid);
  return *n == seid;
}

std::optional<PartPlan> plan_part(const bulk::Deck& deck, int seid, const bulk::BulkData& part_bulk,
                                  const se::ModelGeometry& residual, std::vector<std::string>& errors) {
  const bulk::CaseControl& cc = deck.case_control;
  PartPlan plan;
  plan.seid = seid;
  plan.bulk = &part_bulk;
  plan.subcase = &cc.global;
  for (const bulk::Subcase* s : cc.effective_subcases())
    if (has_super_command(*s) && subcase_applies_to(cc, *s, seid)) {
      plan.subcase = s;
      plan.subcase_id = s->id == 0 ? 1 : s->id;
      break;
    }
  auto integer_of = [&](std::string_view name) {
    const bulk::CaseCommand* c = cc.lookup(*plan.subcase, name);
    return c ? first_integer(c->value) : std::nullopt;
  };
  plan.method_id = integer_of("METHOD");
  plan.spc_id = integer_of("SPC");
  plan.mpc_id = integer_of("MPC");

  const bulk::Sebulk* sebulk = sebulk_of(deck, seid);
  if (sebulk && sebulk->type != "PRIMARY") {
    errors.push_back(fmt::format("{}: SEBULK {} TYPE {}: cvm supports PRIMARY part superelements (and "
                                 "EXTERNAL ones from .cvmse files)", where_of(deck, sebulk->origin), seid,
                                 sebulk->type));
    return std::nullopt;
  }
  const std::size_t before = errors.size();
  plan.to_residual = seconct_pairs(deck, seid, errors);
  if (errors.size() > before) return std::nullopt;
  if (!sebulk || sebulk->method != "MANUAL") {
    bulk::DiagnosticSink sink;  // the assembly reports geometry problems later
    const se::ModelGeometry part = se::ModelGeometry::build(deck, part_bulk, sink);
    for (const auto& [p, r] : coincident_grids(part, residual, sebulk ? sebulk->tol : 1e-5))
      plan.to_residual.emplace(p, r);
  }
  if (const auto points = requested_points(cc, *plan.subcase, part_points(part_bulk))) plan.recovery_points = *points;

  // Everything outside the part's bulk data that changes its reduction.
  std::string& t = plan.options_text;
  t = fmt::format("cvm {}\nseid {}\nmethod {}\nspc {}\nmpc {}\nboundary", CVM_VERSION, seid,
                  plan.method_id.value_or(0), plan.spc_id.value_or(0), plan.mpc_id.value_or(0));
  for (const auto& [p, r] : plan.to_residual) t += fmt::format(" {}", p);
  t += "\nrecovery";
  for (int p : plan.recovery_points) t += fmt::format(" {}", p);
  // Version of what a reduction stores beyond the matrices: entries made before the lateral
  // inertia column (CENTRIF SE) existed must not be reused.
  t += "\nloads with lateral inertia";
  t += "\nmain bulk\n";
  for (const bulk::Param& p : deck.bulk.params)
    if (!residual_only_param(p.name)) bulk::write_card(t, p, bulk::FieldFormat::Large);
  append_cards(t, deck.bulk.seqsets, seid);
  append_cards(t, deck.bulk.seqset1s, seid);
  append_cards(t, deck.bulk.sebsets, seid);
  append_cards(t, deck.bulk.sebset1s, seid);
  return plan;
}

}  // namespace cvm::app
