#pragma once
// cvm extension cards for a rolling vehicle (PHYSICS.md (8)-(13), docs/tyre_boundary.md): the
// straight-tangent tyre (TYRE), the centrifugal terms of the main masses (CENTRIF) and the
// speed lists of sweeps (VSPEED, VSPEED1), the wheel excitations of PHYSICS.md (14) (RUNOUT,
// UNBAL: dynamic load sets that DLOAD selects). Nastran field style; no Nastran equivalent, `cvm
// expand` replaces them by EPOINT and DMIG K2PP/B2PP/M2PP at one speed.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cvm/bulk_parser/card_base.hpp"

namespace cvm::bulk {

/// TYRE TID GW GC GROAD GREF CA CM S / A K KZ CZ R IW MA EPID: one rolling tyre.
/// GW wheel centre (gyroscopics on R1/R3, vertical spring on T3), GC contact point (F_y on T2,
/// M_z on R3, psi from R3), GROAD road end of the vertical spring (blank: ground), GREF
/// reference-yaw grid (phi_z,ref = its R3). EPID: the slip-angle extra point (blank: generated).
struct Tyre {
  static constexpr std::string_view card_name = "TYRE";
  int tid = 0;
  int gw = 0, gc = 0;
  std::optional<int> groad;
  int gref = 0;
  double ca = 0.0, cm = 0.0, s = 0.0;
  double a = 0.0, k = 0.0, kz = 0.0, cz = 0.0;
  std::optional<double> r;
  double iw = 0.0;
  std::optional<double> ma;  ///< blank: the default of docs/tyre_boundary.md
  std::optional<int> epid;
  CardOrigin origin;
  bool operator==(const Tyre&) const = default;
};

/// CENTRIF CID GREF G1 G2 ... (THRU ranges): centrifugal terms of the mass at the listed grids,
/// B[:, phi_z,ref] += -V M r_y (PHYSICS.md (9)). CENTRIF CID GREF SE S1 S2 ...: of all the mass of
/// the listed part superelements (their reduced M r_y).
struct Centrif {
  static constexpr std::string_view card_name = "CENTRIF";
  int cid = 0;
  int gref = 0;
  std::vector<IdRange> ranges;        ///< mass grids (the grid form)
  std::vector<IdRange> superelements;  ///< part superelement ids (the SE form); then ranges is empty
  CardOrigin origin;
  bool operator==(const Centrif&) const = default;
};

/// VSPEED SID UNIT V1 V2 ...: forward speeds of a sweep; UNIT blank (the deck's length unit per
/// second), KMH or MPH.
struct Vspeed {
  static constexpr std::string_view card_name = "VSPEED";
  int sid = 0;
  std::string unit;
  std::vector<double> v;
  CardOrigin origin;
  bool operator==(const Vspeed&) const = default;
};

/// VSPEED1 SID UNIT V0 DV N: speeds V0, V0 + DV, ..., V0 + N DV (N + 1 speeds, as FREQ1).
struct Vspeed1 {
  static constexpr std::string_view card_name = "VSPEED1";
  int sid = 0;
  std::string unit;
  double v0 = 0.0, dv = 0.0;
  int n = 0;
  CardOrigin origin;
  bool operator==(const Vspeed1&) const = default;
};

/// RUNOUT SID TID ORDER E PHASE RE: radial run-out of harmonic ORDER n of tyre TID, the rolling
/// radius grows by E e^{i PHASE} (PHASE degrees); RE effective rolling radius (blank: the TYRE's
/// R), which sets the excitation frequency f = n V / (2 pi RE) of a speed-consistent response.
struct Runout {
  static constexpr std::string_view card_name = "RUNOUT";
  int sid = 0;
  int tid = 0;
  int order = 1;
  double e = 0.0;
  double phase = 0.0;
  std::optional<double> re;
  CardOrigin origin;
  bool operator==(const Runout&) const = default;
};

/// UNBAL SID TID ORDER MUE PHASE RE: unbalance m_u e_u (mass x length) of the wheel of tyre TID,
/// a rotating force m_u e_u w^2 in the wheel plane (docs/tyre_boundary.md "Run-out and unbalance").
struct Unbal {
  static constexpr std::string_view card_name = "UNBAL";
  int sid = 0;
  int tid = 0;
  int order = 1;
  double mue = 0.0;
  double phase = 0.0;
  std::optional<double> re;
  CardOrigin origin;
  bool operator==(const Unbal&) const = default;
};

#define CVM_VEHICLE_CARDS(X) \
  X(Tyre, tyres)             \
  X(Centrif, centrifs)       \
  X(Vspeed, vspeeds)         \
  X(Vspeed1, vspeed1s)       \
  X(Runout, runouts)         \
  X(Unbal, unbals)

}  // namespace cvm::bulk
