// Assembly of PHYSICS.md (9)-(13) into SpeedTerms X(V) = X0 + V X1 + X_inv / V. Frame: x
// rearward, y right, z up, travel in -x (DESIGN.md "Conventions"); components are those of
// the grids' displacement frames, which the vehicle axes are assumed to be.
#include <fmt/format.h>

#include "cvm/tyre_boundary/boundary_terms.hpp"
#include "vertical_contact.hpp"

namespace cvm::tyre {

namespace {

using Triplets = std::vector<Eigen::Triplet<se::Complex>>;

/// The three parts of one matrix, gathered as triplets.
struct Parts {
  Triplets constant, linear, inverse;
};

se::SpeedDependentMatrix build(const Parts& parts, Eigen::Index n) {
  se::SpeedDependentMatrix m;
  const auto one = [n](const Triplets& t) {
    se::ComplexSparse a(n, n);
    a.setFromTriplets(t.begin(), t.end());  // duplicates add up
    return a;
  };
  m.constant = one(parts.constant);
  m.linear = one(parts.linear);
  m.inverse = one(parts.inverse);
  return m;
}

struct Builder {
  const bulk::Deck& deck;
  const se::DofMap& dofs;
  bulk::DiagnosticSink& sink;
  Parts k, b, m;
  bool ok = true;

  /// p-set index of (grid, component), or -1 with an error at the card.
  int dof(int point, int component, const bulk::CardOrigin& o, const std::string& card, const char* field) {
    const int d = dofs.dof(point, component);
    if (d < 0) {
      sink.error(deck.location(o), fmt::format("{} field {}: point {} component {} is not in the model", card, field,
                                               point, component));
      ok = false;
    }
    return d;
  }
};

void add_tyre(Builder& bld, const bulk::Tyre& t, int slip_point) {
  const std::string card = fmt::format("TYRE {}", t.tid);
  const se::PointDofs* sp = bld.dofs.point(slip_point);
  if (!sp || sp->kind != se::PointKind::Extra) {
    bld.sink.error(bld.deck.location(t.origin),
                   fmt::format("{} field 16 (EPID): slip point {} is not an extra point of the model", card, slip_point));
    bld.ok = false;
    return;
  }
  const int al = sp->first;
  const int yc = bld.dof(t.gc, 2, t.origin, card, "3 (GC)"), pc = bld.dof(t.gc, 6, t.origin, card, "3 (GC)");
  const int pr = bld.dof(t.gref, 6, t.origin, card, "5 (GREF)");
  const int zw = bld.dof(t.gw, 3, t.origin, card, "2 (GW)");
  const int xw = bld.dof(t.gw, 4, t.origin, card, "2 (GW)"), rw = bld.dof(t.gw, 6, t.origin, card, "2 (GW)");
  const int zr = t.groad ? bld.dof(*t.groad, 3, t.origin, card, "4 (GROAD)") : -1;
  if (!bld.ok) return;

  // (10) slip row, everything moved to the left:
  //   m_a a'' + (s/V) a' + a - psi + (a_c/V) psi' + (1/V) y' = 0,  psi = -(phi_c - phi_ref).
  if (t.ma)
    bld.m.constant.emplace_back(al, al, *t.ma);
  else  // default m_a = 1e-4 (s + a) / (V w_max): below the (10) bound at every speed
    bld.m.inverse.emplace_back(al, al, kDefaultSlipMassFactor * (t.s + t.a) / kDefaultMaxOmega);
  bld.b.inverse.emplace_back(al, al, t.s);
  bld.k.constant.emplace_back(al, al, 1.0);
  bld.k.constant.emplace_back(al, pc, 1.0);    // -psi = +phi_c
  bld.k.constant.emplace_back(al, pr, -1.0);   //        -phi_ref
  bld.b.inverse.emplace_back(al, pc, -t.a);    // (a/V) psi' = -(a/V)(phi_c' - phi_ref')
  bld.b.inverse.emplace_back(al, pr, t.a);
  bld.b.inverse.emplace_back(al, yc, 1.0);     // (1/V) y'
  // (11) tyre forces on the wheel at the contact point, F_y = C_a a, M_z = C_M a (right side).
  bld.k.constant.emplace_back(yc, al, -t.ca);
  bld.k.constant.emplace_back(pc, al, -t.cm);
  // (11) yaw damping M'_z = (k/V) psi' = -(k/V)(phi_c' - phi_ref') on the contact grid.
  bld.b.inverse.emplace_back(pc, pc, t.k);
  bld.b.inverse.emplace_back(pc, pr, -t.k);
  // (12) vertical point contact, wheel centre T3 to the road grid T3 (or ground).
  detail::add_vertical_contact(bld.k.constant, zw, zr, t.kz);
  detail::add_vertical_contact(bld.b.constant, zw, zr, t.cz);
  // (13) gyroscopics, spin w = -V/r about +y: B[phi_x, phi_z] += -I_w w, B[phi_z, phi_x] += +I_w w.
  if (t.iw > 0.0) {
    const double per_speed = t.iw / *t.r;  // -I_w w / V
    bld.b.linear.emplace_back(xw, rw, per_speed);
    bld.b.linear.emplace_back(rw, xw, -per_speed);
  }
}

/// (9) B[:, phi_z,ref] += -V M r_y, r_y = 1 on T2 of the listed grids (those of a THRU range
/// that are grids of the model); for a point mass m this is B[y, ref] = -m V.
void add_centrif(Builder& bld, const bulk::Centrif& c, const se::ComplexSparse& mass,
                 const PartLateralInertia* part_inertia) {
  const std::string card = fmt::format("CENTRIF {}", c.cid);
  const int pr = bld.dof(c.gref, 6, c.origin, card, "2 (GREF)");
  if (pr < 0) return;
  if (!c.superelements.empty()) {  // the SE form: every mass of the listed parts, reduced
    for (const bulk::IdRange& r : c.superelements)
      for (long long seid = r.first; seid <= r.last; ++seid) {
        const Eigen::VectorXcd* inertia = nullptr;
        if (part_inertia)
          if (const auto it = part_inertia->find(static_cast<int>(seid)); it != part_inertia->end())
            inertia = &it->second;
        if (!inertia) {
          if (r.first != r.last) continue;  // ids of a THRU range that are not parts are skipped
          bld.sink.error(bld.deck.location(c.origin),
                         fmt::format("{} field 4- (SEID): superelement {} is not a part superelement of this run{}",
                                     card, seid,
                                     part_inertia ? "" : " (the SE form needs reduced parts; cvm expand writes the residual alone)"));
          bld.ok = false;
          continue;
        }
        for (Eigen::Index i = 0; i < inertia->size(); ++i)
          if ((*inertia)(i) != 0.0) bld.b.linear.emplace_back(static_cast<int>(i), pr, -(*inertia)(i));
      }
    return;
  }
  Eigen::VectorXcd ry = Eigen::VectorXcd::Zero(mass.rows());
  for (const bulk::IdRange& r : c.ranges)
    for (long long g = r.first; g <= r.last; ++g) {
      const se::PointDofs* p = bld.dofs.point(static_cast<int>(g));
      if (p && p->kind == se::PointKind::Grid) ry(p->first + 1) = 1.0;
      else if (r.first == r.last) bld.dof(r.first, 2, c.origin, card, "3- (G)");
    }
  const Eigen::VectorXcd f = mass * ry;
  for (Eigen::Index i = 0; i < f.size(); ++i)
    if (f(i) != 0.0) bld.b.linear.emplace_back(static_cast<int>(i), pr, -f(i));
}

}  // namespace

se::SpeedTerms boundary_speed_terms(const bulk::Deck& deck, const bulk::BulkData& bulk, const se::DynamicMatrices& p,
                                    bulk::DiagnosticSink& sink, const PartLateralInertia* part_inertia) {
  Builder bld{deck, p.dofs, sink, {}, {}, {}};
  // The ids come from the deck's own bulk data: `bulk` already holds the generated EPOINTs,
  // which would push a second generation above them.
  const std::vector<int> slip = slip_point_ids(deck.bulk);
  for (std::size_t k = 0; k < bulk.tyres.size(); ++k) add_tyre(bld, bulk.tyres[k], slip[k]);
  if (!bulk.centrifs.empty()) {
    const se::ComplexSparse mass = p.M - p.M_direct;
    for (const auto& c : bulk.centrifs) add_centrif(bld, c, mass, part_inertia);
  }
  const Eigen::Index n = p.dofs.size();
  se::SpeedTerms terms;
  terms.K = build(bld.k, n);
  terms.B = build(bld.b, n);
  terms.M = build(bld.m, n);
  return terms;
}

}  // namespace cvm::tyre
