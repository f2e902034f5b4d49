#pragma once
// A parameter study file (TOML, docs/studies.md): the base deck, the parameters addressed by card
// and field (or PARAM name, or the case-control SPEED), how variants are sampled, and the
// responses evaluated for each variant. Parsing only; the driver that runs the solutions is
// app/study_command.cpp.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cvm::studies {

/// A study file problem: the message starts with "file:line: key:".
class StudyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ParameterKind { CardField, Param, Speed };

struct Parameter {
  std::string name;
  ParameterKind kind = ParameterKind::CardField;
  std::string card;                  ///< "PBUSH" (CardField)
  int id = 0;                        ///< card id (CardField)
  std::string field;                 ///< Nastran field name ("K3"), empty with field_number
  std::optional<int> field_number;   ///< field = 4 (1 = card name, 2-9 first line, 10.. next lines)
  std::string param;                 ///< PARAM name (Param)
  double speed_scale = 1.0;          ///< Speed: factor to km/h (1 for "km/h", 3.6 for "m/s")
  std::string speed_unit;            ///< "km/h" or "m/s", as written
  std::vector<double> values;        ///< explicit values (list, grid)
  std::optional<double> lower, upper;
  int levels = 0;                    ///< grid over [lower, upper]: number of equally spaced values
  std::string where;                 ///< "study.toml:12"
  /// "PBUSH 501 K3", "PARAM G", "SPEED (km/h)".
  [[nodiscard]] std::string address() const;
};

enum class SamplingMethod { List, Grid, Lhs };

struct Sampling {
  SamplingMethod method = SamplingMethod::Grid;
  int samples = 0;          ///< LHS: number of variants
  std::uint64_t seed = 1;   ///< LHS: the design is a function of the seed alone
};

/// RoadRms / RoadWeightedRms: the RMS (and ISO 2631-1 weighted RMS) of a random-response PSD of
/// a RANDOM deck (ROAD or RANDPS; docs/random_response.md) over its frequency list.
enum class ResponseKind { FrfPeak, FrfRms, ModeFrequency, ModeDamping, MinDamping, StaticDeflection, RoadRms,
                          RoadWeightedRms };
enum class FrfQuantity { Displacement, Velocity, Acceleration };

struct Response {
  std::string name;
  ResponseKind kind = ResponseKind::FrfPeak;
  FrfQuantity quantity = FrfQuantity::Acceleration;
  int grid = 0;
  int component = 0;      ///< 1-6 (0 for a scalar or extra point)
  double f1 = 0.0, f2 = 0.0;  ///< band, Hz (FRF peak/RMS)
  double near_hz = 0.0;   ///< tracked mode: nearest to this frequency at the first variant
  std::string where;
};

struct StudySpec {
  std::filesystem::path file;   ///< the study file
  std::string name;
  std::filesystem::path base;   ///< the base deck (resolved against the study file's folder)
  std::filesystem::path out;    ///< [output] dir (resolved), empty: the --out option or "."
  std::vector<Parameter> parameters;
  Sampling sampling;
  std::vector<Response> responses;
};

/// Reads and checks a study file; throws StudyError naming file:line and key.
StudySpec read_study(const std::filesystem::path& file);
/// The same from text (tests); `file` names it in messages and resolves relative paths.
StudySpec parse_study(const std::string& text, const std::filesystem::path& file);

}  // namespace cvm::studies
