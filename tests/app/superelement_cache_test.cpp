// Issue 4 acceptance 4, the reduction cache, through the cvm executable: a second run of an
// unchanged deck reuses both parts ("reused", no reduction); a changed card in one part re-reduces
// exactly that part; a flipped byte in a cache entry is detected and the part reduced again; the
// results never change. Also `cvm reduce` + SEBULK EXTERNAL gives the residual modes of the
// all-parts run, and a damaged external file is an error naming it.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "cantilever_parts_decks.hpp"
#include "cvm/superelements/component_file.hpp"
#include "cvm_run_fixture.hpp"

namespace cvm::test {
namespace CVM_TEST_NS {

class SuperelementCache : public CvmRunFixture {
 protected:
  std::string run(const std::string& deck_name) {
    const CvmResult r = cvm("run " + deck_name + " --out ../out --cache ../cache");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    return r.out;
  }
  /// The residual eigenvalue table of the last run (the CSV of the system modes).
  std::string residual_modes(const std::string& stem) const { return slurp(dir_ / "out" / (stem + "_modes.csv")); }
  static bool line_has(const std::string& out, const std::string& a, const std::string& b) {
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
      if (line.find(a) != std::string::npos && line.find(b) != std::string::npos) return true;
    return false;
  }
};

TEST_F(SuperelementCache, UnchangedPartsAreReusedAndAChangedPartIsReducedAgain) {
  const std::string text = app::parts_deck(3, 3);
  deck("frame.bdf", text);
  const std::string first = run("frame.bdf");
  EXPECT_TRUE(line_has(first, "SUPERELEMENT 1: CRAIG-BAMPTON", "reduced in")) << first;
  EXPECT_TRUE(line_has(first, "SUPERELEMENT 2: CRAIG-BAMPTON", "reduced in")) << first;
  const std::string modes = residual_modes("frame");

  const std::string second = run("frame.bdf");
  EXPECT_TRUE(line_has(second, "SUPERELEMENT 1: CRAIG-BAMPTON", "reused from the cache")) << second;
  EXPECT_TRUE(line_has(second, "SUPERELEMENT 2: CRAIG-BAMPTON", "reused from the cache")) << second;
  EXPECT_EQ(residual_modes("frame"), modes);

  // One card of part 2 changes (Young's modulus of its MAT1): only part 2 is reduced again.
  const std::size_t part2 = text.find("BEGIN SUPER=2");
  std::string changed = text;
  changed.replace(changed.find("MAT1,1,2.9E+7", part2), 13, "MAT1,1,3.1E+7");
  deck("frame.bdf", changed);
  const std::string third = run("frame.bdf");
  EXPECT_TRUE(line_has(third, "SUPERELEMENT 1: CRAIG-BAMPTON", "reused from the cache")) << third;
  EXPECT_TRUE(line_has(third, "SUPERELEMENT 2: CRAIG-BAMPTON", "reduced in")) << third;
  EXPECT_NE(residual_modes("frame"), modes);
}

TEST_F(SuperelementCache, AFlippedByteInAnEntryIsDetectedAndThePartReducedAgain) {
  deck("frame.bdf", app::parts_deck(3, 3));
  run("frame.bdf");
  const std::string modes = residual_modes("frame");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "cache")) {
    ++entries;
    std::fstream f(e.path(), std::ios::in | std::ios::out | std::ios::binary);
    const auto size = static_cast<std::streamoff>(fs::file_size(e.path()));
    f.seekg(size / 2);
    char c = 0;
    f.get(c);
    f.seekp(size / 2);
    f.put(static_cast<char>(c ^ 0x01));
  }
  EXPECT_EQ(entries, 2);
  const std::string again = run("frame.bdf");
  EXPECT_TRUE(line_has(again, "SUPERELEMENT 1: CRAIG-BAMPTON", "reduced in")) << again;
  EXPECT_TRUE(line_has(again, "SUPERELEMENT 2: CRAIG-BAMPTON", "reduced in")) << again;
  EXPECT_EQ(residual_modes("frame"), modes);
  const std::string f06 = slurp(dir_ / "out" / "frame.f06");
  EXPECT_NE(f06.find("the cached reduction could not be used"), std::string::npos);
  // The replaced entries are whole again.
  EXPECT_TRUE(line_has(run("frame.bdf"), "SUPERELEMENT 2: CRAIG-BAMPTON", "reused from the cache"));
}

TEST_F(SuperelementCache, ReducedFileUsedAsExternalSuperelementGivesTheSameResidualModes) {
  const std::string text = app::parts_deck(3, 3);
  deck("frame.bdf", text);
  run("frame.bdf");
  const std::string modes = residual_modes("frame");

  const CvmResult reduce = cvm("reduce frame.bdf --se 1 -o part1.cvmse --dmig part1.pch");
  ASSERT_EQ(reduce.exit_code, 0) << reduce.err;
  EXPECT_NE(reduce.out.find("wrote part1.cvmse"), std::string::npos) << reduce.out;
  EXPECT_NE(slurp(dir_ / "deck" / "part1.pch").find("DMIG    KAAX"), std::string::npos);
  // The residual deck: part 1 becomes SEBULK 1 EXTERNAL on unit 31, its BEGIN SUPER=1 is gone.
  std::string ext = "ASSIGN CVMSE='part1.cvmse' UNIT=31\n" + text;
  const std::size_t a = ext.find("BEGIN SUPER=1"), b = ext.find("BEGIN SUPER=2");
  ext.erase(a, b - a);
  ext.insert(ext.find("EIGRL,1,"), "SEBULK,1,EXTERNAL,,AUTO,,,31\n");
  deck("frame_ext.bdf", ext);
  const std::string out = run("frame_ext.bdf");
  EXPECT_TRUE(line_has(out, "SUPERELEMENT 1: CRAIG-BAMPTON", "external, read from")) << out;
  EXPECT_EQ(residual_modes("frame_ext"), modes);

  // A damaged external file is an error that names it (it cannot be rebuilt from this deck).
  {
    std::fstream f(dir_ / "deck" / "part1.cvmse", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(700);
    f.put('\x5a');
  }
  const CvmResult bad = cvm("run frame_ext.bdf --out ../out2 --cache ../cache");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("part1.cvmse"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "out2" / "frame_ext.f06"));
}

// Reduced load vectors in the .cvmse file: part 2 of the cantilever is attached to the residual
// at grid 11 only, so its constraint modes are rigid-body motions and a tip FORCE F (T2 of grid
// 21, 10 length units out) reduces to the statically equivalent boundary load: F on T2 and
// F * 10 on R3 of grid 11 (PHYSICS.md (5): P_b + Psi^T P_o), whatever the modes.
TEST_F(SuperelementCache, ReducedLoadVectorIsTheStaticallyEquivalentBoundaryLoad) {
  std::string text = app::parts_deck(3, 3);
  text.insert(text.find("ENDDATA"), "FORCE,7,21,,250.,0.,1.,0.\n");
  deck("loaded.bdf", text);
  const CvmResult reduce = cvm("reduce loaded.bdf --se 2 -o part2.cvmse");
  ASSERT_EQ(reduce.exit_code, 0) << reduce.err;
  const se::ComponentFileResult file = se::read_component_file(dir_ / "deck" / "part2.cvmse");
  ASSERT_TRUE(file.ok()) << file.message;
  const se::ReducedComponent& c = file.component;
  // Load set 7, then the lateral inertia column every reduction stores (CENTRIF SE).
  ASSERT_EQ(c.load_ids, (std::vector<int>{7, se::kLateralInertiaLoadId}));
  ASSERT_EQ(c.loads.rows(), c.size());
  for (int i = 0; i < c.boundary_size(); ++i) {
    const se::ComponentDof& d = c.boundary_dofs[static_cast<std::size_t>(i)];
    const double expected = d.point == 11 && d.component == 2 ? 250.0 : d.point == 11 && d.component == 6 ? 2500.0 : 0.0;
    EXPECT_NEAR(c.loads(i, 0), expected, 1e-9 * 2500.0) << "GRID " << d.point << " component " << d.component;
  }
  std::printf("reduced tip load on the boundary: T2 %.10g, R3 %.10g; modal parts %.4g %.4g %.4g\n",
              c.loads(0, 0), c.loads(1, 0), c.loads(2, 0), c.loads(3, 0), c.loads(4, 0));
}

}  // namespace
}  // namespace cvm::test
