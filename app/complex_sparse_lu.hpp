#pragma once
// The complex sparse LU of a frequency sweep (SOL 108, issue 6 build item 3): UMFPACK
// (umfpack_zl_*, 64-bit indices, packed complex values) with the symbolic analysis (fill-reducing
// ordering) of the first matrix kept and reused for every later matrix of the same pattern, so a
// frequency only costs a numeric factorization. bench/RESULTS.md measured UMFPACK 4.7x faster than
// Eigen::SparseLU per factorization on the 100k-DOF plate, with 2.35x less fill.
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace cvm::app {

class ComplexSparseLu {
 public:
  enum class Status { Ok, Singular, Failed };

  ComplexSparseLu() = default;
  ComplexSparseLu(const ComplexSparseLu&) = delete;
  ComplexSparseLu& operator=(const ComplexSparseLu&) = delete;
  ~ComplexSparseLu();

  /// Numeric factorization of the square, compressed A. The symbolic analysis is done on the
  /// first call and again only when A's pattern differs from the analysed one. Singular: a zero
  /// pivot (zero_pivots() names its columns); Failed: any other UMFPACK error (message()).
  Status factorize(const Eigen::SparseMatrix<std::complex<double>>& A);
  /// x = A^-1 b with the last Ok factorization (UMFPACK's iterative refinement on A).
  void solve(const Eigen::VectorXcd& b, Eigen::VectorXcd& x) const;

  /// Columns of A (0-based) whose pivot was exactly zero in the last Singular factorization.
  [[nodiscard]] const std::vector<int>& zero_pivots() const { return zero_pivots_; }
  /// UMFPACK's status of the last failed call, in words.
  [[nodiscard]] std::string message() const;
  /// How many symbolic analyses were done (1 for a sweep of one pattern).
  [[nodiscard]] int analyses() const { return analyses_; }

 private:
  bool same_pattern(const Eigen::SparseMatrix<std::complex<double>>& A) const;
  void release_numeric();
  void release_symbolic();

  std::vector<std::int64_t> col_ptr_, row_ind_;  // the analysed pattern, UMFPACK's long indices
  std::vector<std::complex<double>> values_;     // the factorized values (the refinement reads A)
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  std::vector<int> zero_pivots_;
  std::int64_t status_ = 0;
  int analyses_ = 0;
};

/// While alive, glibc's malloc keeps freed memory for reuse instead of returning it to the kernel
/// (no mmap for large blocks, no trimming of the heap top). A sweep frees and reallocates a factor
/// of the same size at every frequency (~0.4 GiB at 100k DOF); returned to the kernel, each
/// frequency page-faults it in again (bench/RESULTS.md: ~30 % of the sweep's CPU in the kernel,
/// half the CPU at 21k DOF without it). Over 200 frequencies at 100k DOF the gain fades (the heap
/// fragments; RESULTS.md). The settings are restored to glibc's defaults on exit.
/// Nothing happens on other C libraries.
class KeepFreedMemory {
 public:
  KeepFreedMemory();
  KeepFreedMemory(const KeepFreedMemory&) = delete;
  KeepFreedMemory& operator=(const KeepFreedMemory&) = delete;
  ~KeepFreedMemory();
};

}  // namespace cvm::app
