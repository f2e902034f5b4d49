// `cvm run` of SOL 108 decks: the 3-mass chain of ../shared/reference/analytic/modal_vs_direct_3dof.md
// read back from <stem>_frf.csv and the f06, and bad frequency response input -> named errors.
#include <gtest/gtest.h>

#include <complex>
#include <sstream>

#include "cvm_run_fixture.hpp"

namespace cvm::test {
namespace CVM_TEST_NS {

const std::string kChain =
    "SOL 108\nCEND\nDLOAD = 40\nFREQUENCY = 7\nDISPLACEMENT(PHASE) = ALL\nACCELERATION = ALL\nBEGIN BULK\n"
    "SPOINT,1,2,3\n"
    "CELAS2,1,1000.,1\nCELAS2,2,1000.,1,,2\nCELAS2,3,1000.,2,,3\n"
    "CMASS2,11,1.,1\nCMASS2,12,1.,2\nCMASS2,13,1.,3\n"
    "CDAMP2,21,0.6,1\nCDAMP2,22,0.5,2\nCDAMP2,23,0.5,3\nCDAMP2,24,0.1,1,,2\nCDAMP2,25,0.1,2,,3\n"
    "DAREA,5,3,,1.\nRLOAD1,40,5,,,1.\n";

using Sol108Run = CvmRunFixture;

TEST_F(Sol108Run, ChainCsvAndF06MatchTheReferenceH13) {
  const fs::path d = deck("chain.bdf", kChain + "FREQ,7,1.,2.2,5.,8.\nENDDATA\n");
  const CvmResult r = cvm("run chain.bdf --out ../out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("SOL 108 direct frequency response"), std::string::npos) << r.out;
  std::istringstream csv(slurp(d.parent_path().parent_path() / "out/chain_frf.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "subcase,frequency,point,component,real,imag,magnitude,phase_deg");
  bool found = false;
  while (std::getline(csv, line)) {
    int sub = 0, point = 0, comp = 0;
    double f = 0, re = 0, im = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%d,%d,%lf,%lf", &sub, &f, &point, &comp, &re, &im) != 6) continue;
    if (point == 1 && std::abs(f - 2.2) < 1e-9) {
      found = true;  // modal_vs_direct_3dof.md: H13(2.2 Hz) = 1.655779273750e-2 - 1.728966018176e-2 i
      EXPECT_NEAR(re, 1.655779273750e-2, 1e-11);
      EXPECT_NEAR(im, -1.728966018176e-2, 1e-11);
    }
  }
  EXPECT_TRUE(found);
  const std::string f06 = slurp(d.parent_path().parent_path() / "out/chain.f06");
  EXPECT_NE(f06.find("C O M P L E X   D I S P L A C E M E N T   V E C T O R"), std::string::npos);
  EXPECT_NE(f06.find("C O M P L E X   A C C E L E R A T I O N   V E C T O R"), std::string::npos);
  EXPECT_NE(f06.find("(MAGNITUDE/PHASE)"), std::string::npos);
}

TEST_F(Sol108Run, RloadOnAMissingTableIsNamed) {
  deck("bad.bdf", "SOL 108\nCEND\nDLOAD = 40\nFREQUENCY = 7\nBEGIN BULK\nSPOINT,1\nCELAS2,1,1000.,1\n"
                  "DAREA,5,1,,1.\nRLOAD1,40,5,,,77\nFREQ,7,1.\nENDDATA\n");
  const CvmResult r = cvm("run bad.bdf --out ../out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.bdf:9"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("77"), std::string::npos) << r.err;
}

TEST_F(Sol108Run, Freq1WithZeroStepsIsNamed) {
  deck("bad.bdf", "SOL 108\nCEND\nDLOAD = 40\nFREQUENCY = 7\nBEGIN BULK\nSPOINT,1\nCELAS2,1,1000.,1\n"
                  "DAREA,5,1,,1.\nRLOAD1,40,5,,,1.\nFREQ1,7,1.,0.5,0\nENDDATA\n");
  const CvmResult r = cvm("run bad.bdf --out ../out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.bdf:10: error: FREQ1 7 field 4 (NDF)"), std::string::npos) << r.err;
}

TEST_F(Sol108Run, SingularDynamicStiffnessNamesTheDofs) {
  // An undamped free mass at 0 Hz (AUTOSPC off, which would hold it): an error, nothing written.
  deck("free.bdf", "SOL 108\nCEND\nDLOAD = 40\nFREQUENCY = 7\nBEGIN BULK\nSPOINT,1,2\nCMASS2,1,1.,1\n"
                   "CELAS2,2,1000.,2\nPARAM,AUTOSPC,NO\nDAREA,5,2,,1.\nRLOAD1,40,5,,,1.\nFREQ,7,0.\nENDDATA\n");
  const CvmResult r = cvm("run free.bdf --out ../out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("singular at 0 Hz"), std::string::npos) << r.err;
}

TEST_F(Sol108Run, SingularWithoutAZeroColumnNamesTheZeroPivot) {
  // Two masses joined by one spring, nothing to ground, at 0 Hz: A = K has rank 1 but no zero
  // column, so the LU's zero pivot (on SPOINT 1 or 2) is what the message can name.
  deck("float.bdf", "SOL 108\nCEND\nDLOAD = 40\nFREQUENCY = 7\nBEGIN BULK\nSPOINT,1,2\nCMASS2,1,1.,1\n"
                    "CMASS2,2,1.,2\nCELAS2,3,1000.,1,,2\nPARAM,AUTOSPC,NO\nDAREA,5,2,,1.\nRLOAD1,40,5,,,1.\n"
                    "FREQ,7,0.\nENDDATA\n");
  const CvmResult r = cvm("run float.bdf --out ../out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("singular at 0 Hz (a zero pivot at SPOINT "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cvm::test
