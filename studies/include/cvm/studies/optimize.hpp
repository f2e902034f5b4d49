#pragma once
// Design optimisation on top of solve_nlp (nlp.hpp), independent of the solvers (issue 9 build 2):
// an evaluator maps design values to responses; one response is the objective, others are
// constrained. `cvm study optimize` wires the study evaluator into this; tests use closed forms.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cvm/studies/nlp.hpp"

namespace cvm::studies {

struct DesignVariable {
  std::string name;
  double start = 0, lower = -kInfinity, upper = kInfinity;
  double typical = 1.0;  // magnitude for the finite-difference step and the Ipopt x scaling
};

struct ResponseBound {
  std::size_t response = 0;  // index into the evaluator's output
  double lower = -kInfinity, upper = kInfinity;
};

// responses(x) -> all responses; with analytic gradients, dresponses(x) -> dense (responses x
// variables) row-major Jacobian of every response.
using Evaluator = std::function<Vector(const Vector&)>;

struct OptimizationProblem {
  std::vector<DesignVariable> variables;
  Evaluator evaluate;
  std::size_t objective = 0;  // response minimised
  std::vector<ResponseBound> constraints;
  Evaluator response_jacobian;  // empty: central finite differences of evaluate (nlp.hpp)
};

struct OptimizationResult {
  Vector x;
  Vector responses;  // at x
  double objective = 0;
  std::string status;  // Ipopt's ApplicationReturnStatus
  bool converged = false;
  bool finite_difference_gradients = false;
  int iterations = 0;
  int evaluations = 0;  // calls of evaluate (gradients by FD included)
  std::vector<NlpIteration> history;
};

OptimizationResult minimize(const OptimizationProblem& problem, const NlpOptions& options = {});

// A brute-force check of an optimum: k points per variable spread evenly over x_i (1 +- r)
// (or x_i +- r typical_i where x_i = 0), clipped to the bounds; every point of the full grid is
// evaluated and the best feasible one (constraint violation <= feasibility_tolerance) returned.
struct GridCheck {
  Vector best_x;
  Vector best_responses;
  double best_objective = kInfinity;
  std::size_t points = 0, feasible = 0;
  bool found = false;  // at least one feasible point
};

GridCheck grid_check(const OptimizationProblem& problem, const Vector& center,
                     int points_per_variable, double relative_radius,
                     double feasibility_tolerance = 1e-9);

// iteration,objective,inf_pr,inf_du rows (CSV with a header).
void write_history_csv(std::ostream& out, const std::vector<NlpIteration>& history);

}  // namespace cvm::studies
