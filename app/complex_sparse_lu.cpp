// ComplexSparseLu: see complex_sparse_lu.hpp.
#include "complex_sparse_lu.hpp"

#include <fmt/format.h>
#include <umfpack.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <limits>
#include <type_traits>

namespace cvm::app {
namespace {

static_assert(std::is_same_v<SuiteSparse_long, std::int64_t>, "UMFPACK's long index is not int64_t here");

// std::complex<double> is layout-compatible with double[2] ([complex.numbers]): UMFPACK's packed
// complex format (Az = nullptr).
const double* packed(const std::complex<double>* v) { return reinterpret_cast<const double*>(v); }
double* packed(std::complex<double>* v) { return reinterpret_cast<double*>(v); }

}  // namespace

ComplexSparseLu::~ComplexSparseLu() {
  release_numeric();
  release_symbolic();
}

void ComplexSparseLu::release_numeric() {
  if (numeric_) umfpack_zl_free_numeric(&numeric_);
  numeric_ = nullptr;
}

void ComplexSparseLu::release_symbolic() {
  if (symbolic_) umfpack_zl_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
}

bool ComplexSparseLu::same_pattern(const Eigen::SparseMatrix<std::complex<double>>& A) const {
  if (!symbolic_ || col_ptr_.size() != static_cast<std::size_t>(A.cols()) + 1) return false;
  const int* p = A.outerIndexPtr();
  for (std::size_t j = 0; j < col_ptr_.size(); ++j)
    if (col_ptr_[j] != p[j]) return false;
  const int* i = A.innerIndexPtr();
  for (std::size_t k = 0; k < row_ind_.size(); ++k)
    if (row_ind_[k] != i[k]) return false;
  return true;
}

ComplexSparseLu::Status ComplexSparseLu::factorize(const Eigen::SparseMatrix<std::complex<double>>& A) {
  release_numeric();
  zero_pivots_.clear();
  if (!A.isCompressed() || A.rows() != A.cols() || A.rows() == 0) {
    status_ = UMFPACK_ERROR_invalid_matrix;
    return Status::Failed;
  }
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_zl_defaults(control);
  const auto n = static_cast<SuiteSparse_long>(A.rows());
  values_.assign(A.valuePtr(), A.valuePtr() + A.nonZeros());
  if (!same_pattern(A)) {
    // The ordering depends on the pattern only; a sweep of K + i K4 - w^2 M + i w B keeps the
    // union pattern at every w, so this runs once per subcase.
    release_symbolic();
    col_ptr_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.cols() + 1);
    row_ind_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    status_ = umfpack_zl_symbolic(n, n, col_ptr_.data(), row_ind_.data(), packed(values_.data()), nullptr, &symbolic_,
                                  control, info);
    if (status_ != UMFPACK_OK) {
      release_symbolic();
      return Status::Failed;
    }
    ++analyses_;
  }
  status_ = umfpack_zl_numeric(col_ptr_.data(), row_ind_.data(), packed(values_.data()), nullptr, symbolic_, &numeric_,
                               control, info);
  if (status_ == UMFPACK_WARNING_singular_matrix) {
    // The factor exists with exact zeros on U's diagonal: D[k] = U_kk belongs to the original
    // column Q[k] (umfpack_get_numeric.h), which names the dependent DOF.
    std::vector<SuiteSparse_long> q(static_cast<std::size_t>(n));
    std::vector<std::complex<double>> diag(static_cast<std::size_t>(n));
    if (umfpack_zl_get_numeric(nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                               q.data(), packed(diag.data()), nullptr, nullptr, nullptr, numeric_) == UMFPACK_OK)
      for (std::size_t k = 0; k < diag.size(); ++k)
        if (diag[k] == std::complex<double>(0.0, 0.0)) zero_pivots_.push_back(static_cast<int>(q[k]));
    release_numeric();
    return Status::Singular;
  }
  if (status_ != UMFPACK_OK) {
    release_numeric();
    return Status::Failed;
  }
  return Status::Ok;
}

void ComplexSparseLu::solve(const Eigen::VectorXcd& b, Eigen::VectorXcd& x) const {
  x.resize(b.size());
  if (!numeric_) {
    x.setConstant(std::complex<double>(std::numeric_limits<double>::quiet_NaN(), 0.0));
    return;
  }
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_zl_defaults(control);
  umfpack_zl_solve(UMFPACK_A, col_ptr_.data(), row_ind_.data(), packed(values_.data()), nullptr, packed(x.data()),
                   nullptr, packed(b.data()), nullptr, numeric_, control, info);
}

std::string ComplexSparseLu::message() const {
  switch (status_) {
    case UMFPACK_OK: return "no error";
    case UMFPACK_WARNING_singular_matrix: return "UMFPACK: singular matrix (a zero pivot)";
    case UMFPACK_ERROR_out_of_memory: return "UMFPACK: out of memory";
    case UMFPACK_ERROR_invalid_matrix: return "UMFPACK: invalid matrix (not square, empty or not compressed)";
    default: return fmt::format("UMFPACK status {}", status_);
  }
}

KeepFreedMemory::KeepFreedMemory() {
#ifdef __GLIBC__
  mallopt(M_MMAP_MAX, 0);                  // large blocks from the heap, reusable after free
  mallopt(M_TRIM_THRESHOLD, 1 << 30);      // keep up to 1 GiB of free heap top
#endif
}

KeepFreedMemory::~KeepFreedMemory() {
#ifdef __GLIBC__
  mallopt(M_MMAP_MAX, 65536);              // glibc's DEFAULT_MMAP_MAX
  mallopt(M_TRIM_THRESHOLD, 128 * 1024);   // glibc's DEFAULT_TRIM_THRESHOLD
#endif
}

}  // namespace cvm::app
