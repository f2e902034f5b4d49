#pragma once
// ISO 2631-1:1997 Annex A frequency weightings for whole-body vibration (comfort and health),
// as the standard's analogue transfer functions, and the weighted RMS of an acceleration PSD
// (PHYSICS.md (16), docs/road_comfort.md).
#include <complex>
#include <optional>
#include <span>
#include <string_view>

namespace cvm::studies {

// The principal weightings W_k (z seat, vertical), W_d (x, y seat, horizontal), and the
// additional W_c (seat back x) and W_e (rotational), W_j (head vertical, recumbent).
enum class Weighting { Wk, Wd, Wc, We, Wj };

// Annex A parameters (ISO 2631-1:1997 Table A.2; the same values are listed in ISO 8041).
// Frequencies in Hz; an absent stage has its corner frequencies infinite (H_t or H_s = 1).
struct WeightingParameters {
  double f1, f2;      // band limiting: second-order Butterworth high pass f1, low pass f2 (Q = 1/sqrt 2)
  double f3, f4, q4;  // acceleration-velocity transition H_t
  double f5, q5, f6, q6;  // upward step H_s
};
const WeightingParameters& weighting_parameters(Weighting w);

// The complex weighting W(f) = H_h H_l H_t H_s at p = 2 pi i f, and its magnitude.
std::complex<double> weighting_response(Weighting w, double frequency_hz);
double weighting_magnitude(Weighting w, double frequency_hz);

// "Wk", "k", "wk", ... -> Wk; nullopt for any other name.
std::optional<Weighting> weighting_from_name(std::string_view name);
std::string_view weighting_name(Weighting w);

// ISO 2631-1 Table 1 (comfort, seated, seat surface): x and y -> W_d, z -> W_k. The axis is the
// translational component 1..3; nullopt for rotations or scalar points (no seat weighting).
std::optional<Weighting> seat_weighting(int component);

// RMS of a one-sided PSD table, sqrt(int S df), and the weighted RMS sqrt(int |W|^2 S df), both
// by the trapezoidal rule over the table's frequencies (strictly increasing, >= 0, same sizes,
// PSD >= 0; std::invalid_argument otherwise). The trapezoid is exact for a piecewise-linear
// integrand, so tables should be fine where |W|^2 S bends (a few points per 1/3 octave).
double psd_rms(std::span<const double> frequency_hz, std::span<const double> psd);
double weighted_rms(Weighting w, std::span<const double> frequency_hz, std::span<const double> psd);

}  // namespace cvm::studies
