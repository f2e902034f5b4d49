// grid_check (optimize.hpp): a brute-force confirmation of an optimum, independent of Ipopt.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cvm/studies/optimize.hpp"

namespace cvm::studies {

namespace {

// The k values of one variable: evenly spaced over [c - d, c + d] with d = r |c| (r typical at
// c = 0), clipped to the bounds; k = 1 gives the centre.
Vector axis(const DesignVariable& v, double c, int k, double r) {
  const double d = r * (c != 0 ? std::abs(c) : std::abs(v.typical));
  Vector values;
  for (int i = 0; i < k; ++i) {
    const double t = k == 1 ? 0.0 : -1.0 + 2.0 * i / (k - 1);
    values.push_back(std::clamp(c + t * d, v.lower, v.upper));
  }
  return values;
}

double violation(const OptimizationProblem& p, const Vector& responses) {
  double worst = 0;
  for (const ResponseBound& c : p.constraints) {
    const double g = responses.at(c.response);
    worst = std::max({worst, c.lower - g, g - c.upper});
  }
  return worst;
}

}  // namespace

GridCheck grid_check(const OptimizationProblem& problem, const Vector& center,
                     int points_per_variable, double relative_radius,
                     double feasibility_tolerance) {
  const std::size_t n = problem.variables.size();
  if (center.size() != n) throw std::invalid_argument("grid_check: centre has the wrong size");
  if (points_per_variable < 1) throw std::invalid_argument("grid_check: points_per_variable < 1");
  std::vector<Vector> axes;
  for (std::size_t i = 0; i < n; ++i)
    axes.push_back(axis(problem.variables[i], center[i], points_per_variable, relative_radius));
  GridCheck out;
  std::vector<std::size_t> index(n, 0);
  Vector x(n);
  while (true) {
    for (std::size_t i = 0; i < n; ++i) x[i] = axes[i][index[i]];
    const Vector r = problem.evaluate(x);
    ++out.points;
    if (violation(problem, r) <= feasibility_tolerance) {
      ++out.feasible;
      const double f = r.at(problem.objective);
      if (!out.found || f < out.best_objective) {
        out.found = true;
        out.best_objective = f;
        out.best_x = x;
        out.best_responses = r;
      }
    }
    std::size_t i = 0;  // odometer over the grid
    while (i < n && ++index[i] == axes[i].size()) index[i++] = 0;
    if (i == n) break;
  }
  return out;
}

}  // namespace cvm::studies
