// CENTRIF SE: the centrifugal terms (PHYSICS.md (9), B[:, phi_ref] += -V M r_y) of all the mass
// of part superelements. The planar cantilever of cantilever_parts_decks.hpp (T2 lateral, R3 yaw)
// split into two Craig-Bampton parts that keep every finite fixed-interface mode, so the
// reduction is exact; grid 11 (the residual grid between the parts) is the reference-yaw grid.
// CENTRIF SE 1 2 on the reduced deck must give the complex roots of CENTRIF 1 THRU 21 on the
// unreduced one: T^T (M r_y) is exactly the reduced lateral inertia, also for part 1, which is
// clamped inside (it has no rigid lateral motion that M_reduced could act on).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <complex>
#include <string>

#include "cantilever_parts_decks.hpp"
#include "cvm/bulk_parser/cross_reference.hpp"
#include "sol107.hpp"
#include "sol110.hpp"

namespace cvm::app {
namespace CVM_TEST_NS {

using Complex = std::complex<double>;

bulk::Deck read(const std::string& name, const std::string& text) {
  bulk::ReadResult r = bulk::read_deck_text(name, text, ".");
  if (!r.diagnostics.has_errors()) bulk::cross_reference_deck(r.deck, r.diagnostics);
  EXPECT_FALSE(r.diagnostics.has_errors()) << name;
  return r.deck;
}

// 20 m/s; the speed is large enough that the -V M r_y column moves every root visibly.
const char* kCase = "CMETHOD = 5\nSPEED = 20.\n";
const char* kComplexBulk = "EIGC,5,HESS,MAX,,,,60\nCDAMP2,900,0.02,11,2\n";

std::string unreduced(int sol, const std::string& centrif) {
  return fmt::format("SOL {}\nCEND\nMETHOD = 1\nSPC = 1\n{}BEGIN BULK\nEIGRL,1,,,40\n", sol, kCase) +
         "SPC1,1,123456,1\n" + kComplexBulk + centrif + material() + grids_and_bars(1, kElements + 1) + "ENDDATA\n";
}

std::string reduced(int sol, const std::string& centrif) {
  std::string d = parts_deck(9, 10);
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = d.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    d.replace(at, from.size(), to);
  };
  replace("SOL 103\nCEND\n", fmt::format("SOL {}\nCEND\n{}", sol, kCase));
  replace("DISPLACEMENT = ALL\n", "");
  replace("EIGRL,1,,,40\n", std::string("EIGRL,1,,,40\n") + kComplexBulk + centrif);
  return d;
}

std::vector<Complex> roots(const ComplexOutcome& out) {
  EXPECT_TRUE(out.ok()) << (out.errors.empty() ? "" : out.errors.front());
  std::vector<Complex> r;
  if (out.subcases.empty()) return r;
  for (const postproc::ComplexRoot& x : out.subcases.back().table.roots) r.emplace_back(x.real, x.imag);
  std::sort(r.begin(), r.end(), [](Complex a, Complex b) {
    return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
  });
  return r;
}

ComplexOutcome run(int sol, const bulk::Deck& deck) {
  StageTimes t;
  return sol == 107 ? run_sol107(deck, t) : run_sol110(deck, t);
}

void expect_same_roots(int sol) {
  const std::vector<Complex> with_terms = roots(run(sol, read("full.bdf", unreduced(sol, "CENTRIF,1,11,1,THRU,21\n"))));
  const std::vector<Complex> se_form = roots(run(sol, read("parts.bdf", reduced(sol, "CENTRIF,1,11,SE,1,2\n"))));
  const std::vector<Complex> without = roots(run(sol, read("plain.bdf", unreduced(sol, ""))));
  ASSERT_GE(with_terms.size(), 20u);
  ASSERT_EQ(se_form.size(), with_terms.size());
  ASSERT_EQ(without.size(), with_terms.size());
  double scale = 0.0, moved = 0.0;
  for (Complex z : with_terms) scale = std::max(scale, std::abs(z));
  for (std::size_t i = 0; i < with_terms.size(); ++i) {
    EXPECT_LT(std::abs(se_form[i] - with_terms[i]), 1e-8 * scale) << "root " << i;
    moved = std::max(moved, std::abs(without[i] - with_terms[i]));
  }
  EXPECT_GT(moved, 100 * 1e-8 * scale);  // the terms move the roots 100x beyond the tolerance: the check can fail
}

TEST(CentrifSuperelements, DirectRootsEqualGridFormOnUnreducedModel) { expect_same_roots(107); }
TEST(CentrifSuperelements, ModalRootsEqualGridFormOnUnreducedModel) { expect_same_roots(110); }

TEST(CentrifSuperelements, UnknownSuperelementIsAnErrorAtTheCard) {
  const ComplexOutcome out = run(107, read("parts.bdf", reduced(107, "CENTRIF,1,11,SE,1,7\n")));
  ASSERT_FALSE(out.ok());
  std::string all;
  for (const std::string& e : out.errors) all += e + "\n";
  EXPECT_NE(all.find("CENTRIF 1 field 4- (SEID): superelement 7 is not a part superelement"), std::string::npos)
      << all;
}

TEST(CentrifSuperelements, SeFormWithoutPartsIsAnError) {
  const ComplexOutcome out = run(107, read("full.bdf", unreduced(107, "CENTRIF,1,11,SE,1\n")));
  ASSERT_FALSE(out.ok());
  std::string all;
  for (const std::string& e : out.errors) all += e + "\n";
  EXPECT_NE(all.find("superelement 1 is not a part superelement"), std::string::npos) << all;
}

}  // namespace CVM_TEST_NS
}  // namespace cvm::app
