#pragma once
// The variants of a study: parameter values as a function of the variant index alone, so any
// subset of indices (an MPI rank's share, a re-run of failed rows) gives the same rows.
//   list: the i-th entry of every parameter's `values` (all of one length);
//   grid: the full factorial of each parameter's values (or `levels` equally spaced values in
//         [lower, upper]); index i decoded mixed-radix, the last parameter varying fastest;
//   lhs:  Latin hypercube of `samples` points: per parameter a random permutation p of 0..n-1 and
//         x_i = lower + (p_i + u_i) / n (upper - lower), u_i in [0, 1) (McKay, Beckman and Conover
//         1979), so each of the n equal strata of every parameter holds exactly one point. A
//         parameter given by `values` instead takes values[floor((p_i + u_i) m / n)].
//         Random numbers: std::mt19937_64 (its sequence is fixed by the C++ standard) turned into
//         doubles and permutations here, not by the library distributions (implementation
//         defined), so a seed gives the same design on every platform.
#include <cstddef>
#include <vector>

#include "cvm/studies/study_spec.hpp"

namespace cvm::studies {

class Design {
 public:
  /// Throws StudyError for an unusable combination (list of unequal lengths, grid without values
  /// or levels, lhs without bounds or values).
  Design(const std::vector<Parameter>& parameters, const Sampling& sampling);
  [[nodiscard]] std::size_t size() const { return size_; }
  /// The parameter values of variant `index` (< size()), in parameter order.
  [[nodiscard]] std::vector<double> variant(std::size_t index) const;

 private:
  SamplingMethod method_;
  std::size_t size_ = 0;
  std::vector<std::vector<double>> axes_;  ///< list/grid values per parameter
  std::vector<std::vector<double>> lhs_;   ///< lhs: the values per parameter, one per variant
};

/// `levels` equally spaced values from lower to upper (both included).
std::vector<double> equally_spaced(double lower, double upper, int levels);

}  // namespace cvm::studies
