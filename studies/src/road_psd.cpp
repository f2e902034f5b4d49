#include "cvm/studies/road_psd.hpp"

#include <cmath>

namespace cvm::studies {

std::optional<double> iso8608_class_mean(char road_class) {
  if (road_class < 'A' || road_class > 'H') return std::nullopt;
  return 16e-6 * std::pow(4.0, road_class - 'A');
}

std::optional<char> iso8608_class_of(double gd_n0) {
  for (char c = 'A'; c <= 'H'; ++c) {
    const double mean = *iso8608_class_mean(c);
    const double lower = c == 'A' ? 0.0 : mean / 2.0;
    if (gd_n0 >= lower && gd_n0 < 2.0 * mean) return c;
  }
  return std::nullopt;
}

double road_spatial_psd(double gd_n0, double spatial_frequency) {
  return gd_n0 * std::pow(spatial_frequency / kIso8608ReferenceSpatialFrequency, -kIso8608Waviness);
}

double road_temporal_psd(double gd_n0, double speed, double frequency) {
  return road_spatial_psd(gd_n0, frequency / speed) / speed;
}

}  // namespace cvm::studies
