// ComplexSparseLu (app/complex_sparse_lu.hpp), the UMFPACK LU of SOL 108's sweep: solutions against
// a dense LU computed here, one symbolic analysis for a sweep of one pattern (and a new one when
// the pattern changes), zero pivots named by column, bad input refused.
#include "complex_sparse_lu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace cvm::app {
namespace CVM_TEST_NS {

using C = std::complex<double>;
using Sparse = Eigen::SparseMatrix<C>;

/// A non-symmetric complex tridiagonal band plus a corner term: K - w^2 M + i w B style values.
Sparse band(int n, double w) {
  std::vector<Eigen::Triplet<C>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, C(4.0 - w * w * 0.01 * (1 + i % 3), 0.3 * w));
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, C(-1.0, 0.1));
      t.emplace_back(i + 1, i, C(-1.2, -0.05 * w));
    }
  }
  t.emplace_back(0, n - 1, C(0.5, 0.5));
  Sparse a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

Eigen::VectorXcd rhs(int n) {
  Eigen::VectorXcd b(n);
  for (int i = 0; i < n; ++i) b(i) = C(1.0 + 0.1 * i, (i % 2) ? -0.3 : 0.7);
  return b;
}

TEST(ComplexSparseLu, SweepMatchesADenseLuWithOneAnalysis) {
  const int n = 40;
  ComplexSparseLu lu;
  const Eigen::VectorXcd b = rhs(n);
  for (double w : {0.0, 3.0, 7.5, 12.0}) {
    const Sparse a = band(n, w);
    ASSERT_EQ(lu.factorize(a), ComplexSparseLu::Status::Ok) << w;
    Eigen::VectorXcd x;
    lu.solve(b, x);
    const Eigen::VectorXcd ref = Eigen::MatrixXcd(a).partialPivLu().solve(b);
    EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm()) << "w = " << w;
  }
  EXPECT_EQ(lu.analyses(), 1);
}

TEST(ComplexSparseLu, NewPatternIsAnalysedAgain) {
  ComplexSparseLu lu;
  ASSERT_EQ(lu.factorize(band(20, 1.0)), ComplexSparseLu::Status::Ok);
  Sparse a = band(20, 1.0);
  a.coeffRef(19, 0) = C(0.25, 0.0);  // a new entry: a different pattern
  a.makeCompressed();
  ASSERT_EQ(lu.factorize(a), ComplexSparseLu::Status::Ok);
  EXPECT_EQ(lu.analyses(), 2);
  Eigen::VectorXcd x;
  lu.solve(rhs(20), x);
  const Eigen::VectorXcd ref = Eigen::MatrixXcd(a).partialPivLu().solve(rhs(20));
  EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm());
  ASSERT_EQ(lu.factorize(band(30, 1.0)), ComplexSparseLu::Status::Ok);  // another size
  EXPECT_EQ(lu.analyses(), 3);
}

TEST(ComplexSparseLu, ZeroPivotNamesAColumnOfTheDependentPair) {
  // Two springs k between DOF 1 and 2 and ground at DOF 0 only: DOFs 1 and 2 float together, the
  // 3 x 3 matrix has rank 2 and no zero column. Elimination leaves k - k = 0 exactly at the last
  // pivot of the {1, 2} block.
  std::vector<Eigen::Triplet<C>> t = {{0, 0, C(2.0, 0.0)}, {1, 1, C(1.0, 0.0)}, {1, 2, C(-1.0, 0.0)},
                                      {2, 1, C(-1.0, 0.0)}, {2, 2, C(1.0, 0.0)}};
  Sparse a(3, 3);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  ComplexSparseLu lu;
  ASSERT_EQ(lu.factorize(a), ComplexSparseLu::Status::Singular);
  ASSERT_EQ(lu.zero_pivots().size(), 1u);
  EXPECT_TRUE(lu.zero_pivots()[0] == 1 || lu.zero_pivots()[0] == 2) << lu.zero_pivots()[0];
  // A regular matrix after the singular one factorizes again on the same analysis.
  a.coeffRef(2, 2) = C(2.0, 0.0);
  ASSERT_EQ(lu.factorize(a), ComplexSparseLu::Status::Ok);
  EXPECT_TRUE(lu.zero_pivots().empty());
  EXPECT_EQ(lu.analyses(), 1);
}

TEST(ComplexSparseLu, NotCompressedOrNotSquareIsRefused) {
  ComplexSparseLu lu;
  Sparse rect(3, 2);
  rect.insert(0, 0) = 1.0;
  rect.makeCompressed();
  EXPECT_EQ(lu.factorize(rect), ComplexSparseLu::Status::Failed);
  EXPECT_NE(lu.message().find("invalid matrix"), std::string::npos) << lu.message();
  Sparse loose(2, 2);
  loose.insert(0, 0) = 1.0;  // insert leaves the matrix uncompressed
  loose.insert(1, 1) = 1.0;
  EXPECT_EQ(lu.factorize(loose), ComplexSparseLu::Status::Failed);
}

}  // namespace CVM_TEST_NS
}  // namespace cvm::app
