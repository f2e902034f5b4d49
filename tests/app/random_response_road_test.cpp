// Random response to road roughness (docs/random_response.md, PHYSICS.md (16)):
// * the quarter car of ../shared/reference/analytic/quarter_car.md on ISO 8608 classes A, B, C
//   (road_iso8608.md) at 80 km/h over 0.5-30 Hz: cvm's body-acceleration PSD and RMS against
//   |H|^2 G_z with the closed-form H = -w^2 S T / D and G_z = G_d(n0) n0^2 V / f^2 written out
//   here (not through studies/road_psd.hpp). The RMS quadrature is matched: the test integrates
//   the closed form with the same trapezoid rule on the same 1181 frequencies cvm uses, so the
//   1e-6 tolerance tests the FRFs and the PSD assembly, not the quadrature;
// * the factor-2 trap: a measured-profile TABLED1 at the class B upper limit (128e-6 m^3) gives
//   exactly twice cvm's class B PSD, so cvm uses the geometric mean 64e-6;
// * a symmetric two-axle rigid beam on one track: bounce PSD zeros at f = (2n+1) V/(2L), pitch
//   zeros at f = n V/L (wheelbase filtering |1 +- e^{-i w L/V}|^2), against the closed form;
// * the same beam through RANDPS/TABRND1 (rear input delayed by RLOAD1 DELAY = L/V) and through
//   the ROAD card: identical PSDs;
// * left/right tracks SAME, INDEP and COHER on one axle.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "cvm/bulk_parser/cross_reference.hpp"
#include "cvm/bulk_parser/deck.hpp"
#include "random_response.hpp"
#include "sol108.hpp"

namespace cvm::app {
namespace CVM_TEST_NS {

using C = std::complex<double>;
constexpr double kPi = std::numbers::pi;

std::vector<RandomCurve> run(const std::string& text) {
  bulk::ReadResult r = bulk::read_deck_text("road.bdf", text, ".");
  if (!r.diagnostics.has_errors()) bulk::cross_reference_deck(r.deck, r.diagnostics);
  for (const auto& e : r.diagnostics.diagnostics())
    if (e.severity == bulk::Severity::Error) ADD_FAILURE() << bulk::format_diagnostic(e);
  const RandomPlan plan = plan_random_response(r.deck);
  for (const std::string& e : plan.errors) ADD_FAILURE() << e;
  const bulk::Deck& solved = plan.expanded ? plan.deck : r.deck;  // ROAD: the expanded deck
  const FrequencyResponseOutcome out = solve_direct_frequency_response(solved);
  for (const std::string& e : out.errors) ADD_FAILURE() << e;
  if (!plan.errors.empty() || !out.ok()) return {};
  return random_response_curves(solved, plan, out);
}

const RandomCurve* find(const std::vector<RandomCurve>& c, int point, int component, const std::string& q) {
  for (const RandomCurve& r : c)
    if (r.point == point && r.component == component && r.quantity == q) return &r;
  return nullptr;
}

double trapezoid(const std::vector<double>& x, const std::vector<double>& y) {
  double s = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) s += 0.5 * (y[i] + y[i - 1]) * (x[i] - x[i - 1]);
  return s;
}

// ISO 8608 temporal PSD, road_iso8608.md: G_d(n) = G0 (n/n0)^-2, n = f/V, G_z = G_d(f/V)/V.
double iso_gz(double g0, double v, double f) { return g0 * 0.01 * v / (f * f); }

// Quarter car in z: grid 1 road (SPC on T3), 2 axle, 3 body; only T3 free.
std::string quarter_car(const std::string& road) {
  return "SOL 108\nCEND\nFREQUENCY = 7\nSPC = 1\nSPEED = 80 KMH\nRANDOM = 10\nACCELERATION = ALL\n"
         "BEGIN BULK\n"
         "GRID,1,,0.,0.,0.,,12456\nGRID,2,,0.,0.,1.,,12456\nGRID,3,,0.,0.,2.,,12456\n"
         "CELAS2,1,8.5e5,1,3,2,3\nCELAS2,2,3.0e5,2,3,3,3\nCDAMP2,3,1.2e4,2,3,3,3\n"
         "CMASS2,4,350.,2,3\nCMASS2,5,3200.,3,3\nSPC1,1,3,1\n"
         "FREQ1,7,0.5,0.025,1180\n" + road + "ENDDATA\n";
}

C quarter_car_accel(double f) {
  const double w = 2.0 * kPi * f;
  const C s(3.0e5, w * 1.2e4), t(8.5e5, 0.0);
  const C d = (s - w * w * 3200.0) * (s + t - w * w * 350.0) - s * s;
  return -w * w * s * t / d;
}

TEST(RandomRoad, QuarterCarBodyAccelerationRmsOnClassesABC) {
  const double v = 80.0 / 3.6;
  const std::pair<char, double> classes[] = {{'A', 16e-6}, {'B', 64e-6}, {'C', 256e-6}};
  for (const auto& [cls, g0] : classes) {
    const auto curves = run(quarter_car(fmt::format("ROAD,10,{},,,GRID\n,1,L\n", cls)));
    const RandomCurve* body = find(curves, 3, 3, "ACCELERATION");
    ASSERT_NE(body, nullptr) << cls;
    ASSERT_EQ(body->f.size(), 1181u);
    EXPECT_NEAR(body->f.front(), 0.5, 1e-12);
    EXPECT_NEAR(body->f.back(), 30.0, 1e-9);
    std::vector<double> expected;
    for (std::size_t i = 0; i < body->f.size(); ++i) {
      const double f = body->f[i];
      expected.push_back(std::norm(quarter_car_accel(f)) * iso_gz(g0, v, f));
      ASSERT_NEAR(body->psd[i], expected.back(), 1e-8 * expected.back()) << cls << " f = " << f;
    }
    const double rms = std::sqrt(trapezoid(body->f, expected));
    EXPECT_NEAR(body->rms, rms, 1e-6 * rms) << cls;
    // The road input itself: the enforced road grid's displacement PSD is G_z.
    const RandomCurve* ground = find(curves, 1, 3, "ACCELERATION");
    ASSERT_NE(ground, nullptr);
    const double w = 2.0 * kPi * 2.0;
    EXPECT_NEAR(ground->psd[60], w * w * w * w * iso_gz(g0, v, 2.0), 1e-10 * ground->psd[60]);
    std::cout << "class " << cls << ": body acceleration RMS 0.5-30 Hz = " << body->rms << " m/s^2, N0 = " << body->n0
              << " /s\n";
  }
}

TEST(RandomRoad, ClassValueIsTheGeometricMeanNotTheUpperLimit) {
  const auto mean = run(quarter_car("ROAD,10,B,,,GRID\n,1,L\n"));
  // 128e-6 (n/0.1)^-2 as a LOG-LOG TABLED1: exact power law, exact interpolation.
  const auto upper = run(quarter_car("ROAD,10,,20,,GRID\n,1,L\nTABLED1,20,LOG,LOG\n,0.001,1.28,100.,1.28e-10,ENDT\n"));
  const RandomCurve* a = find(mean, 3, 3, "ACCELERATION");
  const RandomCurve* b = find(upper, 3, 3, "ACCELERATION");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  for (std::size_t i = 0; i < a->psd.size(); ++i) ASSERT_NEAR(b->psd[i] / a->psd[i], 2.0, 1e-12) << a->f[i];
  EXPECT_NEAR(b->rms / a->rms, std::sqrt(2.0), 1e-12);
}

// Symmetric rigid beam: centre 10 (T3 bounce, R2 pitch free), wheel points 11 (x = -a, front:
// the vehicle travels in -x) and 12 (x = +a) on an RBE2, springs k and dampers c to the road
// grids 21, 22 (T3 enforced).
constexpr double kA = 1.5, kM = 1000.0, kI = 1000.0 * 0.81 * kA * kA, kK = 1.0e5, kC = 2.0e3, kV = 20.0;
const std::string kBeamBulk =
    "GRID,10,,0.,0.,0.5,,1246\nGRID,11,,-1.5,0.,0.5\nGRID,12,,1.5,0.,0.5\n"
    "GRID,21,,-1.5,0.,0.,,12456\nGRID,22,,1.5,0.,0.,,12456\n"
    "CONM2,1,10,,1000.,,,,,+\n+,0.,0.,1822.5,0.,0.,0.\n"
    "RBE2,2,10,123456,11,12\n"
    "CELAS2,3,1.0e5,11,3,21,3\nCELAS2,4,1.0e5,12,3,22,3\n"
    "CDAMP2,5,2.0e3,11,3,21,3\nCDAMP2,6,2.0e3,12,3,22,3\n"
    "SPC1,1,3,21,22\n"
    // the wheelbase zeros 10/3, 20/3, 10, 40/3, 50/3 Hz are on the list
    "FREQ1,7,0.5,0.05,390\nFREQ,7,3.3333333333333333,6.6666666666666667,10.,13.333333333333333,"
    "16.666666666666667\n";

std::string beam_road() {
  return "SOL 108\nCEND\nFREQUENCY = 7\nSPC = 1\nRANDOM = 10\nDISPLACEMENT = ALL\nBEGIN BULK\n" + kBeamBulk +
         "ROAD,10,C,,20.,GRID\n,21,L,22,L\nENDDATA\n";
}

TEST(RandomRoad, TwoAxleBeamShowsTheWheelbaseFilter) {
  const auto curves = run(beam_road());
  const RandomCurve* bounce = find(curves, 10, 3, "DISPLACEMENT");
  const RandomCurve* pitch = find(curves, 10, 5, "DISPLACEMENT");
  ASSERT_NE(bounce, nullptr);
  ASSERT_NE(pitch, nullptr);
  const double tau = 2.0 * kA / kV, l = 2.0 * kA;
  double bmax = 0.0, pmax = 0.0;
  for (std::size_t i = 0; i < bounce->f.size(); ++i) {
    const double f = bounce->f[i], w = 2.0 * kPi * f, g = iso_gz(256e-6, kV, f);
    const C s(kK, w * kC), delay = std::exp(C(0.0, -w * tau));
    // m z'' = sum spring forces, I theta'' = sum moments (w_front = z + a theta): closed form.
    const double zb = std::norm(s / (2.0 * s - w * w * kM) * (1.0 + delay)) * g;
    const double zp = std::norm(kA * s / (2.0 * s * kA * kA - w * w * kI) * (1.0 - delay)) * g;
    ASSERT_NEAR(bounce->psd[i], zb, 1e-8 * zb + 1e-30) << f;
    ASSERT_NEAR(pitch->psd[i], zp, 1e-8 * zp + 1e-30) << f;
    bmax = std::max(bmax, zb);
    pmax = std::max(pmax, zp);
  }
  int zeros = 0;
  for (std::size_t i = 0; i < bounce->f.size(); ++i) {
    const double f = bounce->f[i];
    for (int n = 0; n < 3; ++n)
      if (std::abs(f - (2 * n + 1) * kV / (2 * l)) < 1e-9) {
        EXPECT_LT(bounce->psd[i], 1e-20 * bmax) << "bounce zero at " << f;
        EXPECT_GT(pitch->psd[i], 1e-6 * pmax) << f;
        ++zeros;
      }
    for (int n = 1; n < 3; ++n)
      if (std::abs(f - n * kV / l) < 1e-9) {
        EXPECT_LT(pitch->psd[i], 1e-20 * pmax) << "pitch zero at " << f;
        EXPECT_GT(bounce->psd[i], 1e-6 * bmax) << f;
        ++zeros;
      }
  }
  EXPECT_EQ(zeros, 5);
}

TEST(RandomRoad, RandpsRouteEqualsTheRoadCard) {
  // Subcase 1: front road grid, subcase 2: rear road grid delayed by L/V = 0.15 s; S_jk = G_z
  // for all j, k (one track) from a LOG-LOG TABRND1 of the class C G_z (an exact power law).
  const std::string tab = fmt::format("TABRND1,7,LOG,LOG\n,0.1,{:.17g},100.,{:.17g},ENDT\n", iso_gz(256e-6, kV, 0.1),
                                      iso_gz(256e-6, kV, 100.0));
  const std::string randps =
      "SOL 108\nCEND\nFREQUENCY = 7\nSPC = 1\nDISPLACEMENT = ALL\nSUBCASE 1\n  DLOAD = 101\n  RANDOM = 5\n"
      "SUBCASE 2\n  DLOAD = 102\n  RANDOM = 5\nBEGIN BULK\n" + kBeamBulk +
      "SPCD,31,21,3,1.0\nRLOAD1,101,31,,,1.,,DISP\nSPCD,32,22,3,1.0\nRLOAD1,102,32,0.15,,1.,,DISP\n"
      "RANDPS,5,1,1,1.,0.,7\nRANDPS,5,1,2,1.,0.,7\nRANDPS,5,2,2,1.,0.,7\n" + tab + "ENDDATA\n";
  const auto a = run(randps);
  const auto b = run(beam_road());
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  int compared = 0;
  for (const RandomCurve& ca : a) {
    const RandomCurve* cb = find(b, ca.point, ca.component, ca.quantity);
    ASSERT_NE(cb, nullptr);
    ASSERT_EQ(ca.f.size(), cb->f.size());
    double peak = 0.0;
    for (double p : cb->psd) peak = std::max(peak, p);
    for (std::size_t i = 0; i < ca.f.size(); ++i) {
      ASSERT_NEAR(ca.psd[i], cb->psd[i], 1e-10 * cb->psd[i] + 1e-14 * peak) << ca.point << " " << ca.component;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

// One axle, left wheel at y = -1 (track L) and right at y = +1 (track R), same x: no delay. With
// z = H (z_L + z_R)/2 the bounce PSD is |H|^2 G (1 + c)/2 for a track coherence c: SAME (c = 1)
// twice INDEP (c = 0), COHER gamma = 0.5 gives 3/4 of SAME; the roll of identical tracks is zero.
std::string axle(const std::string& lr) {
  return "SOL 108\nCEND\nFREQUENCY = 7\nSPC = 1\nRANDOM = 10\nDISPLACEMENT = ALL\nBEGIN BULK\n"
         "GRID,10,,0.,0.,0.5,,1256\nGRID,11,,0.,-1.,0.5\nGRID,12,,0.,1.,0.5\n"
         "GRID,21,,0.,-1.,0.,,12456\nGRID,22,,0.,1.,0.,,12456\n"
         "CONM2,1,10,,1000.,,,,,+\n+,600.,0.,0.,0.,0.,0.\nRBE2,2,10,123456,11,12\n"
         "CELAS2,3,1.0e5,11,3,21,3\nCELAS2,4,1.0e5,12,3,22,3\nCDAMP2,5,2.0e3,11,3,21,3\nCDAMP2,6,2.0e3,12,3,22,3\n"
         "SPC1,1,3,21,22\nFREQ1,7,0.5,0.5,59\nTABLED1,30\n,0.,0.5,100.,0.5,ENDT\n"
         "ROAD,10,C,,20.,GRID," + lr + "\n,21,L,22,R\nENDDATA\n";
}

TEST(RandomRoad, LeftRightTrackRelation) {
  const auto same = run(axle("SAME")), indep = run(axle("INDEP")), coher = run(axle("COHER,30"));
  const RandomCurve* bs = find(same, 10, 3, "DISPLACEMENT");
  const RandomCurve* bi = find(indep, 10, 3, "DISPLACEMENT");
  const RandomCurve* bc = find(coher, 10, 3, "DISPLACEMENT");
  const RandomCurve* ri = find(indep, 10, 4, "DISPLACEMENT");
  ASSERT_TRUE(bs && bi && bc && ri);
  // Identical tracks: no roll (left out as all-zero, or at rounding level).
  if (const RandomCurve* rs = find(same, 10, 4, "DISPLACEMENT")) {
    for (std::size_t i = 0; i < rs->psd.size(); ++i) {
      EXPECT_LT(rs->psd[i], 1e-20 * ri->psd[i]) << rs->f[i];
    }
  }
  for (std::size_t i = 0; i < bs->psd.size(); ++i) {
    EXPECT_NEAR(bi->psd[i], 0.5 * bs->psd[i], 1e-12 * bs->psd[i]) << bs->f[i];
    EXPECT_NEAR(bc->psd[i], 0.75 * bs->psd[i], 1e-12 * bs->psd[i]) << bs->f[i];
    EXPECT_GT(ri->psd[i], 0.0);
  }
}

}  // namespace CVM_TEST_NS
}  // namespace cvm::app
