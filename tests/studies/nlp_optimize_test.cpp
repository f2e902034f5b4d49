// Ipopt wrapper and optimiser (issue 9 acceptance 2) on problems with closed-form optima.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cvm/studies/nlp.hpp"
#include "cvm/studies/optimize.hpp"

namespace CVM_TEST_NS {

using cvm::studies::Vector;

// minimise f = x0 + 2 x1 subject to x0^2 + x1^2 <= 5, 0.5 <= x0 <= 10 and x1 free.
// KKT (Lagrange): (1, 2) = -lambda (2 x0, 2 x1), so x = -(1, 2) / (2 lambda); with the lower
// bound on x0 active instead, x0 = 0.5, x1 = -sqrt(5 - 0.25), f* = 0.5 - 2 sqrt(4.75).
// (The unbounded optimum (-1, -2) violates x0 >= 0.5, so both the bound and the circle are active.)
cvm::studies::OptimizationProblem circle_problem(bool analytic) {
  cvm::studies::OptimizationProblem p;
  p.variables = {{"x0", 2.0, 0.5, 10.0, 1.0},
                 {"x1", 0.0, -cvm::studies::kInfinity, cvm::studies::kInfinity, 1.0}};
  p.evaluate = [](const Vector& x) { return Vector{x[0] + 2 * x[1], x[0] * x[0] + x[1] * x[1]}; };
  p.objective = 0;
  p.constraints = {{1, -cvm::studies::kInfinity, 5.0}};
  if (analytic)
    p.response_jacobian = [](const Vector& x) { return Vector{1.0, 2.0, 2 * x[0], 2 * x[1]}; };
  return p;
}

const double kCircleOptimum = 0.5 - 2 * std::sqrt(4.75);

TEST(Optimize, ConstrainedClosedFormOptimumWithAnalyticGradients) {
  const auto r = cvm::studies::minimize(circle_problem(true));
  EXPECT_EQ(r.status, "Solve_Succeeded");
  EXPECT_TRUE(r.converged);
  EXPECT_FALSE(r.finite_difference_gradients);
  EXPECT_NEAR(r.x[0], 0.5, 1e-6);
  EXPECT_NEAR(r.x[1], -std::sqrt(4.75), 1e-6);
  EXPECT_NEAR(r.objective, kCircleOptimum, 1e-6);
  EXPECT_GT(r.iterations, 0);
  EXPECT_FALSE(r.history.empty());
}

TEST(Optimize, FiniteDifferenceGradientsReachTheSameOptimum) {
  const auto r = cvm::studies::minimize(circle_problem(false));
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_TRUE(r.finite_difference_gradients);
  EXPECT_NEAR(r.objective, kCircleOptimum, 1e-6);
  EXPECT_GT(r.evaluations, 4 * r.iterations);  // 2 n evaluations per gradient
}

TEST(Optimize, GridCheckAroundTheOptimumFindsNothingBetter) {
  const auto p = circle_problem(true);
  const auto r = cvm::studies::minimize(p);
  // 9 x 9 points in +-5 %: the feasible grid points are no better than Ipopt's optimum (up to its
  // feasibility tolerance), and the best one is next to it.
  const auto g = cvm::studies::grid_check(p, r.x, 9, 0.05, 1e-7);
  EXPECT_EQ(g.points, 81u);
  ASSERT_TRUE(g.found);
  EXPECT_LT(g.feasible, g.points);  // the constraint cuts the grid
  EXPECT_GE(g.best_objective, r.objective - 1e-6);
  EXPECT_NEAR(g.best_x[0], r.x[0], 0.05 * 0.5 / 4 + 1e-12);
  EXPECT_NEAR(g.best_x[1], r.x[1], 0.05 * std::abs(r.x[1]) / 4 + 1e-12);
  // Away from the optimum the grid check sees the better point (it is not a formality).
  const auto off = cvm::studies::grid_check(p, {0.6, -2.0}, 9, 0.2, 1e-7);
  ASSERT_TRUE(off.found);
  EXPECT_LT(off.best_objective, 0.6 - 4.0);
}

TEST(Optimize, InfeasibleProblemReportsIpoptStatus) {
  auto p = circle_problem(true);
  // x0 + 2 x1 >= 20 and x0^2 + x1^2 <= 5 have no common point (max of x0 + 2 x1 on the circle is
  // 5).
  p.constraints.push_back({0, 20.0, cvm::studies::kInfinity});
  const auto r = cvm::studies::minimize(p);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, "Infeasible_Problem_Detected");
}

TEST(Nlp, MaximumIterationsIsReportedByName) {
  cvm::studies::NlpProblem p;  // Rosenbrock from the classic start (-1.2, 1)
  p.x_start = {-1.2, 1.0};
  p.x_lower = {-cvm::studies::kInfinity, -cvm::studies::kInfinity};
  p.x_upper = {cvm::studies::kInfinity, cvm::studies::kInfinity};
  p.objective = [](const Vector& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  p.gradient = [](const Vector& x) {
    return Vector{-400 * x[0] * (x[1] - x[0] * x[0]) - 2 * (1 - x[0]), 200 * (x[1] - x[0] * x[0])};
  };
  cvm::studies::NlpOptions o;
  o.max_iterations = 3;
  EXPECT_EQ(cvm::studies::solve_nlp(p, o).status, "Maximum_Iterations_Exceeded");
  o.max_iterations = 500;
  const auto r = cvm::studies::solve_nlp(p, o);
  EXPECT_EQ(r.status, "Solve_Succeeded");
  EXPECT_NEAR(r.x[0], 1.0, 1e-5);  // the minimum of Rosenbrock's function is (1, 1)
  EXPECT_NEAR(r.x[1], 1.0, 1e-5);
}

TEST(Nlp, ExtraIpoptOptionsAreSetByTheirType) {
  auto p = circle_problem(true);
  cvm::studies::NlpOptions o;
  o.ipopt_options = {{"mu_strategy", "adaptive"}, {"bound_push", "1e-4"}, {"acceptable_iter", "5"}};
  EXPECT_TRUE(cvm::studies::minimize(p, o).converged);
  o.ipopt_options = {{"no_such_option", "1"}};
  EXPECT_THROW(cvm::studies::minimize(p, o), std::invalid_argument);
  o.ipopt_options = {{"max_iter", "ten"}};
  EXPECT_THROW(cvm::studies::minimize(p, o), std::invalid_argument);
}

TEST(Nlp, AnalyticGradientMatchesCentralDifferences) {
  const auto f = [](const Vector& x) {
    return std::exp(0.3 * x[0]) * std::sin(x[1]) + x[0] * x[0] * x[1] * 1e3;
  };
  const Vector x{1.7, -0.4};
  const Vector analytic{0.3 * std::exp(0.3 * x[0]) * std::sin(x[1]) + 2e3 * x[0] * x[1],
                        std::exp(0.3 * x[0]) * std::cos(x[1]) + 1e3 * x[0] * x[0]};
  const Vector fd = cvm::studies::central_difference_gradient(f, x);
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(fd[i], analytic[i], 1e-5 * std::abs(analytic[i])) << i;
}

TEST(Optimize, ResponseJacobianMatchesCentralDifferences) {
  const auto p = circle_problem(true);
  const Vector x{0.7, -1.9};
  const Vector analytic = p.response_jacobian(x),
               fd = cvm::studies::central_difference_jacobian(p.evaluate, x);
  ASSERT_EQ(fd.size(), analytic.size());
  for (std::size_t i = 0; i < fd.size(); ++i)
    EXPECT_NEAR(fd[i], analytic[i], 1e-5 * std::abs(analytic[i])) << i;
}

TEST(Nlp, CallbackErrorsReachTheCaller) {
  auto p = circle_problem(true);
  p.evaluate = [](const Vector&) -> Vector {
    throw std::runtime_error("variant 3: singular stiffness");
  };
  EXPECT_THROW(
      {
        try {
          cvm::studies::minimize(p);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "variant 3: singular stiffness");
          throw;
        }
      },
      std::runtime_error);
  auto bad = circle_problem(true);
  bad.variables[0].start = 0.0;  // outside [0.5, 10]
  EXPECT_THROW(cvm::studies::minimize(bad), std::invalid_argument);
}

TEST(Optimize, HistoryCsvHasOneRowPerIteration) {
  const auto r = cvm::studies::minimize(circle_problem(true));
  std::ostringstream csv;
  cvm::studies::write_history_csv(csv, r.history);
  const std::string text = csv.str();
  EXPECT_EQ(text.rfind("iteration,objective,inf_pr,inf_du\n", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            r.history.size() + 1);
}

}  // namespace CVM_TEST_NS
