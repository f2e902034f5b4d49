#pragma once
// A small nonlinear-programme description and its solution by Ipopt (coinor-libipopt-dev,
// docs/dependencies.md), issue 9. The problem is given by callbacks on dense vectors so callers
// (the study optimiser, the bushing fit) need no Ipopt header:
//   minimise f(x)  subject to  x_L <= x <= x_U,  g_L <= g(x) <= g_U.
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace cvm::studies {

using Vector = std::vector<double>;
using ScalarFunction = std::function<double(const Vector&)>;
using VectorFunction = std::function<Vector(const Vector&)>;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct NlpProblem {
  Vector x_start, x_lower, x_upper;  // n entries each; +-kInfinity for no bound
  ScalarFunction objective;
  VectorFunction gradient;     // n entries
  Vector g_lower, g_upper;     // m entries; equal for an equality constraint
  VectorFunction constraints;  // m entries (may be empty when m = 0)
  VectorFunction jacobian;     // dense m x n, row-major
  // Optional Hessian of the Lagrangian sigma f + sum lambda_i g_i, dense n x n row-major (only
  // the lower triangle is read). Without it Ipopt uses its limited-memory (L-BFGS) approximation.
  std::function<Vector(const Vector& x, double sigma, const Vector& lambda)> hessian;
  // Optional user scaling (Ipopt's "user-scaling"): empty vectors mean no scaling of that kind.
  double objective_scaling = 1.0;
  Vector x_scaling, g_scaling;
};

struct NlpOptions {
  int max_iterations = 200;
  double tolerance = 1e-8;  // Ipopt "tol"
  int print_level = 0;      // quiet by default; 5 is Ipopt's usual log
  // Any other Ipopt options by name (e.g. {"acceptable_iter", "5"}), set after the above; the
  // value is passed as an integer, a number or a string, whichever Ipopt's option expects.
  std::vector<std::pair<std::string, std::string>> ipopt_options;
};

struct NlpIteration {
  int iteration = 0;
  double objective = 0, inf_pr = 0, inf_du = 0;  // as Ipopt reports them to intermediate_callback
};

struct NlpResult {
  Vector x;
  double objective = 0;
  Vector constraints;
  std::string status;      // Ipopt's ApplicationReturnStatus, e.g. "Solve_Succeeded"
  bool converged = false;  // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;
  std::vector<NlpIteration> history;
};

// Solves the problem with Ipopt. Throws std::invalid_argument for inconsistent sizes or bounds,
// and rethrows an exception raised by a callback after Ipopt has stopped.
NlpResult solve_nlp(const NlpProblem& problem, const NlpOptions& options = {});

// Central finite-difference gradient (f(x + h e_i) - f(x - h e_i)) / (2 h) with
// h_i = eps^(1/3) max(|x_i|, typical_i): the step that balances the O(h^2) truncation error
// against the O(eps/h) rounding error of a central difference (Nocedal & Wright, Numerical
// Optimization, 2nd ed., sec. 8.1). typical empty means typical_i = 1.
Vector central_difference_gradient(const ScalarFunction& f, const Vector& x,
                                   const Vector& typical = {});
// The same for each entry of a vector function: a dense m x n Jacobian, row-major.
Vector central_difference_jacobian(const VectorFunction& g, const Vector& x,
                                   const Vector& typical = {});

}  // namespace cvm::studies
