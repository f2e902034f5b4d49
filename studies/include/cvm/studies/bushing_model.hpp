#pragma once
// Linear viscoelastic bushing models for `cvm fit` (docs/fit.md): a Kelvin-Voigt spring k0 and
// damper c0 in parallel with N Maxwell branches (spring k_i in series with damper c_i), the
// frequency-domain form of the suspension-paper model (../shared/seeds/002, Eq. (2): the Maxwell
// element F' + (k_i/c_i) F = k_i x'). At circular frequency w the complex stiffness is
//   K*(w) = k0 + i w c0 + sum_i k_i (i w c_i) / (k_i + i w c_i).
// Parameters are ordered [k0, c0, k_1, c_1, ..., k_N, c_N].
#include <complex>
#include <string>
#include <vector>

namespace cvm::studies {

struct BushingModel {
  int maxwell_branches = 0;
  std::size_t parameter_count() const { return 2 + 2 * static_cast<std::size_t>(maxwell_branches); }
  std::string name() const;  // "kv" or "kv+maxwell:N"
};

// Parses "kv" or "kv+maxwell:N" (N = 1..8); throws std::invalid_argument naming the text.
BushingModel parse_bushing_model(const std::string& text);

std::complex<double> bushing_stiffness(const BushingModel& model,
                                       const std::vector<double>& parameters, double omega);
// dK*/dp_k for every parameter p_k, analytically:
//   dK/dk0 = 1, dK/dc0 = i w, dK/dk_i = (i w c_i)^2 / (k_i + i w c_i)^2,
//   dK/dc_i = i w k_i^2 / (k_i + i w c_i)^2.
std::vector<std::complex<double>> bushing_stiffness_gradient(const BushingModel& model,
                                                             const std::vector<double>& parameters,
                                                             double omega);

}  // namespace cvm::studies
