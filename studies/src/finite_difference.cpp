// Central finite differences (nlp.hpp): h_i = eps^(1/3) max(|x_i|, typical_i), the step that
// minimises truncation O(h^2 f''') plus rounding O(eps f / h) (Nocedal & Wright sec. 8.1).
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cvm/studies/nlp.hpp"

namespace cvm::studies {

namespace {

double step(const Vector& x, const Vector& typical, std::size_t i) {
  static const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  const double t = typical.empty() ? 1.0 : std::abs(typical[i]);
  const double h = cbrt_eps * std::max(std::abs(x[i]), t);
  // Representable step: (x + h) - (x - h) is what the difference really divides by.
  return h > 0 ? h : cbrt_eps;
}

}  // namespace

Vector central_difference_gradient(const ScalarFunction& f, const Vector& x,
                                   const Vector& typical) {
  if (!typical.empty() && typical.size() != x.size())
    throw std::invalid_argument("typical: wrong size");
  Vector g(x.size());
  Vector xp = x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = step(x, typical, i);
    xp[i] = x[i] + h;
    const double fp = f(xp);
    const double up = xp[i];
    xp[i] = x[i] - h;
    const double fm = f(xp);
    g[i] = (fp - fm) / (up - xp[i]);
    xp[i] = x[i];
  }
  return g;
}

Vector central_difference_jacobian(const VectorFunction& gfun, const Vector& x,
                                   const Vector& typical) {
  if (!typical.empty() && typical.size() != x.size())
    throw std::invalid_argument("typical: wrong size");
  const std::size_t n = x.size();
  Vector jac;
  std::size_t m = 0;
  Vector xp = x;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = step(x, typical, i);
    xp[i] = x[i] + h;
    const Vector gp = gfun(xp);
    const double up = xp[i];
    xp[i] = x[i] - h;
    const Vector gm = gfun(xp);
    if (i == 0) {
      m = gp.size();
      jac.assign(m * n, 0.0);
    }
    if (gp.size() != m || gm.size() != m)
      throw std::invalid_argument("central_difference_jacobian: size changed");
    for (std::size_t r = 0; r < m; ++r) jac[r * n + i] = (gp[r] - gm[r]) / (up - xp[i]);
    xp[i] = x[i];
  }
  return jac;
}

}  // namespace cvm::studies
