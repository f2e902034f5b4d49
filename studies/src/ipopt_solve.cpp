// solve_nlp (nlp.hpp): checks the problem, runs Ipopt on the DenseTnlp adapter and reports its
// ApplicationReturnStatus by name.
#include <fmt/format.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <cstdlib>
#include <stdexcept>

#include "cvm/studies/nlp.hpp"
#include "ipopt_tnlp.hpp"

namespace cvm::studies {

namespace {

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return fmt::format("Ipopt status {}", static_cast<int>(s));
}

void check(const NlpProblem& p) {
  const std::size_t n = p.x_start.size(), m = p.g_lower.size();
  if (n == 0) throw std::invalid_argument("solve_nlp: no variables");
  if (p.x_lower.size() != n || p.x_upper.size() != n)
    throw std::invalid_argument(
        fmt::format("solve_nlp: {} variables but {} lower and {} upper bounds", n, p.x_lower.size(),
                    p.x_upper.size()));
  if (p.g_upper.size() != m)
    throw std::invalid_argument("solve_nlp: constraint bounds differ in length");
  if (!p.objective || !p.gradient)
    throw std::invalid_argument("solve_nlp: objective and gradient are required");
  if (m > 0 && (!p.constraints || !p.jacobian))
    throw std::invalid_argument("solve_nlp: constraints need their function and Jacobian");
  for (std::size_t i = 0; i < n; ++i)
    if (!(p.x_lower[i] <= p.x_upper[i]))
      throw std::invalid_argument(
          fmt::format("solve_nlp: variable {} has lower bound {} > upper bound {}", i, p.x_lower[i],
                      p.x_upper[i]));
  for (std::size_t j = 0; j < m; ++j)
    if (!(p.g_lower[j] <= p.g_upper[j]))
      throw std::invalid_argument(
          fmt::format("solve_nlp: constraint {} has lower bound {} > upper bound {}", j,
                      p.g_lower[j], p.g_upper[j]));
  if (!p.x_scaling.empty() && p.x_scaling.size() != n)
    throw std::invalid_argument("solve_nlp: x_scaling size");
  if (!p.g_scaling.empty() && p.g_scaling.size() != m)
    throw std::invalid_argument("solve_nlp: g_scaling size");
}

}  // namespace

NlpResult solve_nlp(const NlpProblem& problem, const NlpOptions& options) {
  check(problem);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", options.print_level);
  app->Options()->SetStringValue("sb", "yes");  // no banner on stdout
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetStringValue("hessian_approximation",
                                 problem.hessian ? "exact" : "limited-memory");
  const bool scaled =
      problem.objective_scaling != 1.0 || !problem.x_scaling.empty() || !problem.g_scaling.empty();
  app->Options()->SetStringValue("nlp_scaling_method", scaled ? "user-scaling" : "gradient-based");
  for (const auto& [name, value] : options.ipopt_options) {
    // Set by the registered type, so Ipopt never prints a type complaint of its own.
    const Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app->RegOptions()->GetOption(name);
    bool set = false;
    if (Ipopt::IsValid(reg)) {
      char* end = nullptr;
      if (reg->Type() == Ipopt::OT_String) {
        set = app->Options()->SetStringValue(name, value);
      } else if (reg->Type() == Ipopt::OT_Number) {
        const double v = std::strtod(value.c_str(), &end);
        set = *end == '\0' && app->Options()->SetNumericValue(name, v);
      } else if (reg->Type() == Ipopt::OT_Integer) {
        const long v = std::strtol(value.c_str(), &end, 10);
        set = *end == '\0' && app->Options()->SetIntegerValue(name, static_cast<Ipopt::Index>(v));
      }
    }
    if (!set)
      throw std::invalid_argument(
          fmt::format("solve_nlp: Ipopt option {} = '{}' rejected", name, value));
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("solve_nlp: Ipopt did not initialise");

  auto* raw = new detail::DenseTnlp(problem);
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = raw;  // owns raw
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  if (raw->error()) std::rethrow_exception(raw->error());

  NlpResult result = std::move(raw->result());
  result.status = status_name(status);
  result.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    result.iterations = stats->IterationCount();
  else if (!result.history.empty())
    result.iterations = result.history.back().iteration;
  if (result.x.empty()) result.x = problem.x_start;  // Ipopt stopped before finalize_solution
  return result;
}

}  // namespace cvm::studies
