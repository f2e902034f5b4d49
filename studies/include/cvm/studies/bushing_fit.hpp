#pragma once
// Identification of a bushing model (bushing_model.hpp) to a measured dynamic-stiffness table
// by weighted least squares of the relative complex-stiffness error, solved by Ipopt (nlp.hpp).
// docs/fit.md describes the table, the error measure and the outputs of `cvm fit`.
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "cvm/studies/bushing_model.hpp"
#include "cvm/studies/nlp.hpp"

namespace cvm::studies {

// One measured point: |K*| (N/m or N m/rad) and loss angle delta, K* = |K*| e^(i delta).
struct StiffnessPoint {
  double frequency_hz = 0, amplitude = 0, stiffness = 0, loss_angle_deg = 0;
  double weight = 1.0;
  int line = 0;  // 1-based line in the table file
  std::complex<double> complex_stiffness() const;
};

// A table error; what() is "file:line: message" (or "file: message" for the header/file).
struct TableError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// CSV with a header naming at least frequency_hz, amplitude, stiffness, loss_angle_deg (any
// order, other columns ignored); weight_column, when not empty, names a column of weights >= 0.
// Blank lines and lines starting with '#' are skipped.
std::vector<StiffnessPoint> read_stiffness_table(std::istream& in, const std::string& file_name,
                                                 const std::string& weight_column = "");
std::vector<StiffnessPoint> read_stiffness_table_file(const std::string& path,
                                                      const std::string& weight_column = "");

// Rows grouped by amplitude (ascending), for one fit per amplitude.
std::vector<std::vector<StiffnessPoint>> split_by_amplitude(
    const std::vector<StiffnessPoint>& rows);

// The error measure: e_j = (K(w_j) - K_j) / |K_j| and
//   rms = sqrt( sum w_j |e_j|^2 / sum w_j ).
double relative_rms_error(const BushingModel& model, const std::vector<double>& parameters,
                          const std::vector<StiffnessPoint>& rows);

// The least-squares objective Ipopt minimises, f(q) = rms^2 / 2 over q = ln p, and its analytic
// gradient (bushing_fit.cpp); public so tests can check the gradient against finite differences.
double fit_objective(const BushingModel& model, const std::vector<StiffnessPoint>& rows,
                     const Vector& log_parameters);
Vector fit_objective_gradient(const BushingModel& model, const std::vector<StiffnessPoint>& rows,
                              const Vector& log_parameters);

struct BushingFitOptions {
  int max_iterations = 300;
  double tolerance = 1e-14;  // Ipopt tol on the least-squares objective (1/2) rms^2
};

struct BushingFit {
  BushingModel model;
  double amplitude = 0;
  std::vector<double> parameters;  // [k0, c0, k_1, c_1, ...], branches by ascending c_i / k_i
  double rms_error = 0;
  std::string status;  // Ipopt's status of the best start
  bool converged = false;
  int iterations = 0;  // of the best start
  int starts = 0;
  std::vector<NlpIteration> history;  // of the best start
};

// Fits one parameter set to `rows` (one amplitude). Throws std::invalid_argument when the table
// has fewer real data (2 per row) than the model has parameters.
BushingFit fit_bushing(const BushingModel& model, const std::vector<StiffnessPoint>& rows,
                       const BushingFitOptions& options = {});

}  // namespace cvm::studies
