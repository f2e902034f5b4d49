// `cvm road synth`: a seeded ISO 8608 road profile by harmonic superposition (studies/
// road_profile.hpp) and its PSD check (Welch estimate against the PSD it was built from),
// docs/road_comfort.md. Writes only under -o DIR. Exit 0; 2 for bad options; 1 if a file
// cannot be written.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "cvm/studies/road_profile.hpp"
#include "cvm/studies/road_psd.hpp"

namespace cvm::app {

namespace {

struct RoadSynthOptions {
  std::string road_class, table, out;
  double length = 1000.0, dx = 0.05, speed_kmh = 0.0;
  std::optional<double> n_min, n_max, coherence;
  std::uint64_t seed = 1;
  std::size_t log_harmonics = 0, segment = 0;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The largest power of two <= samples / 8 (15 half-overlapping segments at least).
std::size_t default_segment(std::size_t samples) {
  std::size_t n = 8;
  while (2 * n <= samples / 8) n *= 2;
  return n;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

int synth(const RoadSynthOptions& o) {
  try {
    if (o.road_class.empty() == o.table.empty()) throw UsageError("give exactly one of --class and --table");
    std::function<double(double)> psd;
    studies::ProfileOptions po;
    std::string source;
    double table_lo = 0.0, table_hi = 0.0;
    if (!o.road_class.empty()) {
      const auto gd = o.road_class.size() == 1 ? studies::iso8608_class_mean(static_cast<char>(std::toupper(o.road_class[0]))) : std::nullopt;
      if (!gd) throw UsageError("--class '" + o.road_class + "': expected an ISO 8608 class A..H");
      psd = [g = *gd](double n) { return studies::road_spatial_psd(g, n); };
      source = fmt::format("ISO 8608 class {} (G_d(n0) = {:g} m^3, geometric mean)", o.road_class, *gd);
    } else {
      studies::SpatialPsdTable t;
      try {
        t = studies::read_spatial_psd_csv(o.table);
      } catch (const std::runtime_error& e) {
        throw UsageError(e.what());
      }
      po.n_min = std::max(po.n_min, t.spatial_frequency.front());
      po.n_max = std::min(po.n_max, t.spatial_frequency.back());
      table_lo = t.spatial_frequency.front();
      table_hi = t.spatial_frequency.back();
      psd = [t](double n) { return t.at(n); };
      source = "PSD table " + o.table;
    }
    po.length = o.length;
    po.dx = o.dx;
    po.seed = o.seed;
    if (o.n_min) po.n_min = *o.n_min;
    if (o.n_max) po.n_max = *o.n_max;
    if (!o.n_max) po.n_max = std::min(po.n_max, 0.5 / o.dx);
    if (o.log_harmonics > 0) {
      po.spacing = studies::HarmonicSpacing::Logarithmic;
      po.harmonics = o.log_harmonics;
    }
    if (o.coherence) {
      if (!(*o.coherence >= 0.0 && *o.coherence <= 1.0)) throw UsageError(fmt::format("--coherence {}: must be in [0, 1]", *o.coherence));
      po.coherence = [c = *o.coherence](double) { return c; };
    }
    // The synthesiser's own checks name its fields; these name the options.
    if (!(o.length > 0.0) || !(o.dx > 0.0)) throw UsageError(fmt::format("--length {:g} and --dx {:g} must be > 0", o.length, o.dx));
    if (po.n_max > 0.5 / o.dx)
      throw UsageError(fmt::format("--n-max {:g} cycles/m is above the Nyquist 1/(2 dx) = {:g} of --dx {:g}", po.n_max, 0.5 / o.dx, o.dx));
    if (!o.table.empty() && (po.n_min < table_lo * (1 - 1e-12) || po.n_max > table_hi * (1 + 1e-12)))
      throw UsageError(fmt::format("--n-min {:g} .. --n-max {:g} cycles/m is outside the table's {:g} .. {:g}", po.n_min, po.n_max, table_lo, table_hi));
    if (!(po.n_min > 0.0) || !(po.n_max > po.n_min))
      throw UsageError(fmt::format("--n-min {:g} and --n-max {:g}: need 0 < n-min < n-max", po.n_min, po.n_max));
    studies::RoadProfile p;
    try {
      p = studies::synthesise_profile(psd, po);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    if (p.z.size() < 64) throw UsageError(fmt::format("--length/--dx give {} samples: at least 64 are needed for the PSD check", p.z.size()));
    const std::size_t segment = o.segment > 0 ? o.segment : default_segment(p.z.size());
    if (segment < 8 || segment > p.z.size())
      throw UsageError(fmt::format("--segment {}: must be between 8 and the {} samples", segment, p.z.size()));
    const studies::WelchEstimate e = studies::welch_psd(p.z, o.dx, segment, p.z_right);
    const bool two = !p.z_right.empty(), temporal = o.speed_kmh > 0.0;
    const double v = o.speed_kmh / 3.6;

    std::string profile = two ? "x_m,z_m,z_right_m\n" : "x_m,z_m\n";
    for (std::size_t k = 0; k < p.z.size(); ++k)
      profile += two ? fmt::format("{:.9g},{:.9g},{:.9g}\n", p.x[k], p.z[k], p.z_right[k])
                     : fmt::format("{:.9g},{:.9g}\n", p.x[k], p.z[k]);
    std::string check = "spatial_frequency_cpm,class_psd_m3,welch_psd_m3";
    if (two) check += ",welch_psd_right_m3,welch_cross_real_m3";
    if (temporal) check += ",frequency_hz,class_psd_m2_per_hz,welch_psd_m2_per_hz";
    check += "\n";
    for (std::size_t k = 1; k < e.frequency.size(); ++k) {
      const double n = e.frequency[k];
      if (n < po.n_min || n > po.n_max) continue;  // the synthesis band: no power outside it
      const double g = psd(n);
      check += fmt::format("{:.9g},{:.9g},{:.9g}", n, g, e.psd[k]);
      if (two) check += fmt::format(",{:.9g},{:.9g}", e.psd2[k], e.cross[k].real());
      if (temporal) check += fmt::format(",{:.9g},{:.9g},{:.9g}", n * v, g / v, e.psd[k] / v);  // G_z(f) = G_d(f/V)/V
      check += "\n";
    }
    const std::filesystem::path dir(o.out);
    std::filesystem::create_directories(dir);
    write_file(dir / "road_profile.csv", profile);
    write_file(dir / "road_psd_check.csv", check);

    double mean = 0.0, var = 0.0;
    for (double z : p.z) mean += z;
    mean /= static_cast<double>(p.z.size());
    for (double z : p.z) var += (z - mean) * (z - mean);
    var /= static_cast<double>(p.z.size());
    std::cout << fmt::format("{}: {} harmonics over {:g}-{:g} cycles/m ({}), seed {}\n", source, p.n.size(), po.n_min,
                             po.n_max, po.spacing == studies::HarmonicSpacing::Periodic ? "periodic over the length" : "logarithmic", o.seed);
    std::cout << fmt::format("  {} samples, dx {:g} m: RMS {:.4g} mm (sum S_m^2/2 gives {:.4g} mm)\n", p.z.size(), o.dx,
                             1e3 * std::sqrt(var), 1e3 * std::sqrt(p.variance()));
    std::cout << fmt::format("  Welch check: {} segments of {} samples (Hann, 50 % overlap)\n", e.segments, segment);
    std::cout << "wrote " << (dir / "road_profile.csv").string() << " and " << (dir / "road_psd_check.csv").string() << "\n";
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "cvm road synth: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cvm road synth: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_road_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("road", "Road roughness: ISO 8608 profiles");
  cmd->require_subcommand(1);
  auto o = std::make_shared<RoadSynthOptions>();
  CLI::App* s = cmd->add_subcommand("synth", "Synthesise a seeded road profile and check its PSD (docs/road_comfort.md)");
  auto* cls = s->add_option("--class", o->road_class, "ISO 8608 class A..H (geometric-mean G_d(n0))");
  auto* tab = s->add_option("--table", o->table, "Spatial PSD CSV: spatial_frequency_cpm,psd_m3 (log-log interpolated)");
  cls->excludes(tab);
  s->add_option("--length", o->length, "Profile length in m")->required();
  s->add_option("--dx", o->dx, "Sample spacing in m")->required();
  s->add_option("--speed", o->speed_kmh, "Vehicle speed in km/h: adds the temporal PSDs G_z(f) = G_d(f/V)/V to the check");
  s->add_option("--seed", o->seed, "Seed of the random phases (std::mt19937_64)")->required();
  s->add_option("--n-min", o->n_min, "Lowest spatial frequency in cycles/m (default 0.011, ISO 8608)");
  s->add_option("--n-max", o->n_max, "Highest spatial frequency in cycles/m (default min(2.83, 1/(2 dx)))");
  s->add_option("--coherence", o->coherence, "Add a right track with this coherence to the left (0..1)");
  s->add_option("--log-harmonics", o->log_harmonics, "Logarithmic spacing with this many harmonics (default: periodic m/L grid)");
  s->add_option("--segment", o->segment, "Welch segment length in samples (default: a power of 2, >= 15 segments)");
  s->add_option("-o,--out", o->out, "Output directory")->required();
  s->callback([o] { set_exit_code(synth(*o)); });
}

}  // namespace cvm::app
