// Ipopt TNLP adapter for dense problems (ipopt_tnlp.hpp). Bounds at +-infinity are passed as
// +-1e20, beyond Ipopt's nlp_lower/upper_bound_inf (+-1e19), so Ipopt treats them as absent.
#include "ipopt_tnlp.hpp"

#include <algorithm>
#include <cmath>

namespace cvm::studies::detail {

namespace {

constexpr double kIpoptInfinity = 1e20;

double to_ipopt(double bound) {
  return std::clamp(bound, -kIpoptInfinity, kIpoptInfinity);
}

Vector as_vector(const Ipopt::Number* x, Ipopt::Index n) {
  return Vector(x, x + n);
}

}  // namespace

template <class F>
bool DenseTnlp::guarded(F&& f) {
  if (error_) return false;
  try {
    return f();
  } catch (...) {
    error_ = std::current_exception();
    return false;
  }
}

bool DenseTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                             Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(problem_.x_start.size());
  m = static_cast<Ipopt::Index>(problem_.g_lower.size());
  nnz_jac_g = n * m;
  nnz_h_lag = problem_.hessian ? n * (n + 1) / 2 : 0;
  index_style = C_STYLE;
  return true;
}

bool DenseTnlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (Ipopt::Index i = 0; i < n; ++i) {
    x_l[i] = to_ipopt(problem_.x_lower[i]);
    x_u[i] = to_ipopt(problem_.x_upper[i]);
  }
  for (Ipopt::Index j = 0; j < m; ++j) {
    g_l[j] = to_ipopt(problem_.g_lower[j]);
    g_u[j] = to_ipopt(problem_.g_upper[j]);
  }
  return true;
}

bool DenseTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                   Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                                   Ipopt::Number*) {
  if (!init_x || init_z || init_lambda) return false;  // only a primal start is offered
  std::copy_n(problem_.x_start.begin(), n, x);
  return true;
}

bool DenseTnlp::get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling,
                                       Ipopt::Index n, Ipopt::Number* x_scaling,
                                       bool& use_g_scaling, Ipopt::Index m,
                                       Ipopt::Number* g_scaling) {
  obj_scaling = problem_.objective_scaling;
  use_x_scaling = !problem_.x_scaling.empty();
  if (use_x_scaling) std::copy_n(problem_.x_scaling.begin(), n, x_scaling);
  use_g_scaling = !problem_.g_scaling.empty();
  if (use_g_scaling) std::copy_n(problem_.g_scaling.begin(), m, g_scaling);
  return true;
}

bool DenseTnlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  return guarded([&] {
    obj_value = problem_.objective(as_vector(x, n));
    return true;
  });
}

bool DenseTnlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  return guarded([&] {
    const Vector g = problem_.gradient(as_vector(x, n));
    if (g.size() != static_cast<std::size_t>(n))
      throw std::invalid_argument("gradient callback: wrong size");
    std::copy(g.begin(), g.end(), grad_f);
    return true;
  });
}

bool DenseTnlp::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
                       Ipopt::Number* g) {
  return guarded([&] {
    const Vector v = problem_.constraints(as_vector(x, n));
    if (v.size() != static_cast<std::size_t>(m))
      throw std::invalid_argument("constraint callback: wrong size");
    std::copy(v.begin(), v.end(), g);
    return true;
  });
}

bool DenseTnlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
                           Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                           Ipopt::Number* values) {
  if (values == nullptr) {  // the dense row-major pattern
    for (Ipopt::Index r = 0; r < m; ++r)
      for (Ipopt::Index c = 0; c < n; ++c) {
        iRow[r * n + c] = r;
        jCol[r * n + c] = c;
      }
    return true;
  }
  return guarded([&] {
    const Vector jac = problem_.jacobian(as_vector(x, n));
    if (jac.size() != static_cast<std::size_t>(n * m))
      throw std::invalid_argument("jacobian callback: wrong size");
    std::copy(jac.begin(), jac.end(), values);
    return true;
  });
}

bool DenseTnlp::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                       Ipopt::Index m, const Ipopt::Number* lambda, bool, Ipopt::Index,
                       Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!problem_.hessian) return false;
  if (values == nullptr) {  // lower triangle, row by row
    Ipopt::Index k = 0;
    for (Ipopt::Index r = 0; r < n; ++r)
      for (Ipopt::Index c = 0; c <= r; ++c, ++k) {
        iRow[k] = r;
        jCol[k] = c;
      }
    return true;
  }
  return guarded([&] {
    const Vector h = problem_.hessian(as_vector(x, n), obj_factor, as_vector(lambda, m));
    if (h.size() != static_cast<std::size_t>(n * n))
      throw std::invalid_argument("hessian callback: wrong size");
    Ipopt::Index k = 0;
    for (Ipopt::Index r = 0; r < n; ++r)
      for (Ipopt::Index c = 0; c <= r; ++c) values[k++] = h[r * n + c];
    return true;
  });
}

void DenseTnlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                  const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                                  const Ipopt::Number* g, const Ipopt::Number*,
                                  Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                  Ipopt::IpoptCalculatedQuantities*) {
  result_.x = as_vector(x, n);
  result_.constraints = as_vector(g, m);
  result_.objective = obj_value;
}

bool DenseTnlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter,
                                      Ipopt::Number obj_value, Ipopt::Number inf_pr,
                                      Ipopt::Number inf_du, Ipopt::Number, Ipopt::Number,
                                      Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                      const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  result_.history.push_back({static_cast<int>(iter), obj_value, inf_pr, inf_du});
  return !error_;  // stop at once after a callback failed
}

}  // namespace cvm::studies::detail
