#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cvm/studies/road_profile.hpp"

namespace cvm::studies {

void SpatialPsdTable::validate() const {
  if (spatial_frequency.size() != psd.size()) throw std::invalid_argument("PSD table: columns differ in length");
  if (spatial_frequency.size() < 2) throw std::invalid_argument("PSD table: needs at least two rows");
  for (std::size_t i = 0; i < psd.size(); ++i) {
    const std::string row = "PSD table row " + std::to_string(i + 1) + ": ";
    if (!(spatial_frequency[i] > 0.0) || !std::isfinite(spatial_frequency[i])) throw std::invalid_argument(row + "spatial frequency must be > 0");
    if (i > 0 && !(spatial_frequency[i] > spatial_frequency[i - 1])) throw std::invalid_argument(row + "spatial frequencies must increase");
    if (!(psd[i] > 0.0) || !std::isfinite(psd[i])) throw std::invalid_argument(row + "PSD must be > 0 (log-log interpolation)");
  }
}

double SpatialPsdTable::at(double n) const {
  const auto& f = spatial_frequency;
  if (n < f.front() * (1.0 - 1e-12) || n > f.back() * (1.0 + 1e-12))
    throw std::invalid_argument("spatial frequency " + std::to_string(n) + " cycles/m is outside the PSD table (" +
                                std::to_string(f.front()) + " .. " + std::to_string(f.back()) + ")");
  std::size_t i = 1;
  while (i + 1 < f.size() && f[i] < n) ++i;
  const double t = std::log(std::clamp(n, f[i - 1], f[i]) / f[i - 1]) / std::log(f[i] / f[i - 1]);
  return std::exp(std::log(psd[i - 1]) + t * (std::log(psd[i]) - std::log(psd[i - 1])));
}

SpatialPsdTable read_spatial_psd_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the PSD table");
  SpatialPsdTable t;
  std::string line;
  bool header_allowed = true;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream cells(line);
    std::string a, b;
    std::getline(cells, a, ',');
    std::getline(cells, b, ',');
    double n = 0.0, g = 0.0;
    try {
      std::size_t ua = 0, ub = 0;
      n = std::stod(a, &ua);
      g = std::stod(b, &ub);
      if (a.find_first_not_of(" \t", ua) != std::string::npos || b.find_first_not_of(" \t", ub) != std::string::npos)
        throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      if (header_allowed) {  // the first non-comment line may be a header
        header_allowed = false;
        continue;
      }
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected 'spatial_frequency_cpm,psd_m3' numbers, got '" + line + "'");
    }
    header_allowed = false;
    t.spatial_frequency.push_back(n);
    t.psd.push_back(g);
  }
  try {
    t.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return t;
}

}  // namespace cvm::studies
