// minimize (optimize.hpp): the responses become an NlpProblem. Each new x evaluates the model
// once and the value is kept for the objective and the constraints of the same point, since a
// study evaluation (a modal FRF of a variant) costs far more than Ipopt's own work.
#include "cvm/studies/optimize.hpp"

#include <fmt/format.h>

#include <memory>
#include <ostream>
#include <stdexcept>

namespace cvm::studies {

namespace {

// The last evaluated point and its responses (Ipopt asks f, g, grad f, jac g at the same x).
struct Cache {
  const OptimizationProblem* problem = nullptr;
  Vector x, responses, jacobian_x, jacobian;
  int evaluations = 0;
  bool finite_difference = false;

  const Vector& at(const Vector& point) {
    if (point != x || responses.empty()) {
      responses = problem->evaluate(point);
      ++evaluations;
      x = point;
    }
    return responses;
  }
  const Vector& jacobian_at(const Vector& point) {
    if (point == jacobian_x && !jacobian.empty()) return jacobian;
    if (problem->response_jacobian) {
      jacobian = problem->response_jacobian(point);
    } else {
      Vector typical;
      for (const DesignVariable& v : problem->variables) typical.push_back(v.typical);
      jacobian = central_difference_jacobian(
          [this](const Vector& p) {
            ++evaluations;
            return problem->evaluate(p);
          },
          point, typical);
    }
    jacobian_x = point;
    return jacobian;
  }
};

void check(const OptimizationProblem& p) {
  if (p.variables.empty()) throw std::invalid_argument("minimize: no design variables");
  if (!p.evaluate) throw std::invalid_argument("minimize: no evaluator");
  for (const DesignVariable& v : p.variables)
    if (!(v.lower <= v.start && v.start <= v.upper))
      throw std::invalid_argument(fmt::format("minimize: variable {} starts at {} outside [{}, {}]",
                                              v.name, v.start, v.lower, v.upper));
}

Vector row(const Vector& jacobian, std::size_t r, std::size_t n) {
  if (jacobian.size() < (r + 1) * n)
    throw std::invalid_argument("minimize: response Jacobian too small");
  return Vector(jacobian.begin() + static_cast<std::ptrdiff_t>(r * n),
                jacobian.begin() + static_cast<std::ptrdiff_t>((r + 1) * n));
}

const double& response(const Vector& r, std::size_t i) {
  if (i >= r.size())
    throw std::invalid_argument(
        fmt::format("minimize: response {} asked but the evaluator gave {}", i, r.size()));
  return r[i];
}

}  // namespace

OptimizationResult minimize(const OptimizationProblem& problem, const NlpOptions& options) {
  check(problem);
  auto cache = std::make_shared<Cache>();
  cache->problem = &problem;
  const std::size_t n = problem.variables.size();
  NlpProblem nlp;
  for (const DesignVariable& v : problem.variables) {
    nlp.x_start.push_back(v.start);
    nlp.x_lower.push_back(v.lower);
    nlp.x_upper.push_back(v.upper);
    // Ipopt works on x / typical, so variables of very different magnitudes (N/m and N s/m)
    // take comparable steps.
    nlp.x_scaling.push_back(1.0 / std::abs(v.typical == 0 ? 1.0 : v.typical));
  }
  nlp.objective = [cache, &problem](const Vector& x) {
    return response(cache->at(x), problem.objective);
  };
  nlp.gradient = [cache, &problem, n](const Vector& x) {
    return row(cache->jacobian_at(x), problem.objective, n);
  };
  for (const ResponseBound& c : problem.constraints) {
    nlp.g_lower.push_back(c.lower);
    nlp.g_upper.push_back(c.upper);
  }
  if (!problem.constraints.empty()) {
    nlp.constraints = [cache, &problem](const Vector& x) {
      Vector g;
      for (const ResponseBound& c : problem.constraints)
        g.push_back(response(cache->at(x), c.response));
      return g;
    };
    nlp.jacobian = [cache, &problem, n](const Vector& x) {
      Vector jac;
      for (const ResponseBound& c : problem.constraints) {
        const Vector r = row(cache->jacobian_at(x), c.response, n);
        jac.insert(jac.end(), r.begin(), r.end());
      }
      return jac;
    };
  }
  const NlpResult r = solve_nlp(nlp, options);
  OptimizationResult out;
  out.x = r.x;
  out.responses = cache->at(r.x);
  out.objective = response(out.responses, problem.objective);
  out.status = r.status;
  out.converged = r.converged;
  out.finite_difference_gradients = !problem.response_jacobian;
  out.iterations = r.iterations;
  out.evaluations = cache->evaluations;
  out.history = r.history;
  return out;
}

void write_history_csv(std::ostream& out, const std::vector<NlpIteration>& history) {
  out << "iteration,objective,inf_pr,inf_du\n";
  for (const NlpIteration& it : history)
    out << fmt::format("{},{:.17g},{:.6e},{:.6e}\n", it.iteration, it.objective, it.inf_pr,
                       it.inf_du);
}

}  // namespace cvm::studies
