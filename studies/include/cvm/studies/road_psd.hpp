#pragma once
// ISO 8608 road roughness: displacement PSD by class and its temporal form at a speed
// (PHYSICS.md (16), ../shared/reference/analytic/road_iso8608.md).
#include <optional>
#include <string_view>

namespace cvm::studies {

// Reference spatial frequency n0 = 0.1 cycles/m and the waviness w = 2 of ISO 8608.
inline constexpr double kIso8608ReferenceSpatialFrequency = 0.1;
inline constexpr double kIso8608Waviness = 2.0;

// A road class A..H by its geometric-mean G_d(n0) in m^3 (A: 16e-6, each next class x4).
// The class limits are x2 and /2 of these values; codes that use the upper limit as the class
// value are a factor 2 high in PSD (road_iso8608.md), so only the mean is offered here.
std::optional<double> iso8608_class_mean(char road_class);
// The class whose limits contain gd_n0 (limits inclusive at the lower end): the inverse of the
// above, used to label measured profiles; nullopt outside A..H.
std::optional<char> iso8608_class_of(double gd_n0);

// Spatial displacement PSD G_d(n) = G_d(n0) (n/n0)^-w, n in cycles/m, result in m^3.
double road_spatial_psd(double gd_n0, double spatial_frequency);
// Temporal one-sided displacement PSD at speed V (m/s): G_z(f) = G_d(f/V) / V, in m^2/Hz.
double road_temporal_psd(double gd_n0, double speed, double frequency);

}  // namespace cvm::studies
