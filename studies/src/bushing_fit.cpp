// fit_bushing (bushing_fit.hpp): weighted least squares of the relative complex-stiffness error
// over log-parameters q = ln p, so every parameter stays positive and k (1e5 N/m) and c
// (1e2 N s/m) take steps of the same size. With r_j = s_j (K(w_j) - K_j), s_j = sqrt(w_j/W)/|K_j|:
//   f(q) = 1/2 sum |r_j|^2 = rms^2 / 2,  df/dq_k = sum Re(conj(r_j) dr_j/dq_k),
//   dr_j/dq_k = s_j p_k dK/dp_k (bushing_model.hpp),
// and Ipopt gets the Gauss-Newton Hessian sum Re(conj(dr_j/dq_k) dr_j/dq_l), exact at a zero
// residual, so a noise-free table converges quadratically to the generating parameters.
#include "cvm/studies/bushing_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cvm::studies {

namespace {

using Complex = std::complex<double>;

double omega(const StiffnessPoint& p) {
  return 2 * std::numbers::pi * p.frequency_hz;
}

double total_weight(const std::vector<StiffnessPoint>& rows) {
  double w = 0;
  for (const StiffnessPoint& p : rows) w += p.weight;
  return w;
}

struct LeastSquares {
  BushingModel model;
  const std::vector<StiffnessPoint>* rows;
  double weight_sum;

  Vector physical(const Vector& q) const {
    Vector p(q.size());
    std::transform(q.begin(), q.end(), p.begin(), [](double v) { return std::exp(v); });
    return p;
  }
  double scale(const StiffnessPoint& r) const {
    return std::sqrt(r.weight / weight_sum) / r.stiffness;
  }

  double objective(const Vector& q) const {
    const Vector p = physical(q);
    double f = 0;
    for (const StiffnessPoint& r : *rows)
      f += std::norm(scale(r) * (bushing_stiffness(model, p, omega(r)) - r.complex_stiffness()));
    return 0.5 * f;
  }
  // Residuals and their q-derivatives (n per row) of one row.
  void row(const Vector& p, const StiffnessPoint& r, Complex& res,
           std::vector<Complex>& dres) const {
    const double s = scale(r);
    res = s * (bushing_stiffness(model, p, omega(r)) - r.complex_stiffness());
    dres = bushing_stiffness_gradient(model, p, omega(r));
    for (std::size_t k = 0; k < p.size(); ++k) dres[k] *= s * p[k];
  }
  Vector gradient(const Vector& q) const {
    const Vector p = physical(q);
    Vector g(q.size(), 0.0);
    Complex res;
    std::vector<Complex> dres;
    for (const StiffnessPoint& r : *rows) {
      row(p, r, res, dres);
      for (std::size_t k = 0; k < q.size(); ++k) g[k] += (std::conj(res) * dres[k]).real();
    }
    return g;
  }
  Vector gauss_newton(const Vector& q, double sigma) const {
    const Vector p = physical(q);
    const std::size_t n = q.size();
    Vector h(n * n, 0.0);
    Complex res;
    std::vector<Complex> dres;
    double rr = 0;
    for (const StiffnessPoint& r : *rows) {
      row(p, r, res, dres);
      rr += std::norm(res);
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b <= a; ++b)
          h[a * n + b] += sigma * (std::conj(dres[a]) * dres[b]).real();
    }
    // Levenberg-Marquardt damping mu = |r|^2 (= rms^2) times the mean curvature: it bounds the
    // steps along directions the data hardly determine (surplus branches), and vanishes at a zero
    // residual, which keeps the local quadratic convergence (Yamashita & Fukushima, Computing
    // Suppl. 15, 2001).
    double trace = 0;
    for (std::size_t a = 0; a < n; ++a) trace += h[a * n + a];
    const double mu = rr * trace / static_cast<double>(n);
    for (std::size_t a = 0; a < n; ++a) h[a * n + a] += mu;
    return h;
  }
};

// Start points: k0 from the lowest-frequency storage stiffness, c0 from the loss stiffness at the
// highest frequency, and the Maxwell branches sharing the rise of the storage stiffness with
// corner frequencies k_i/c_i spread log-evenly over the measured band, offset by `shift` (0..1)
// of one spacing between starts.
Vector start_point(const BushingModel& model, const std::vector<StiffnessPoint>& rows,
                   double shift) {
  const auto [lo, hi] = std::minmax_element(
      rows.begin(), rows.end(),
      [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
  const Complex k_lo = lo->complex_stiffness(), k_hi = hi->complex_stiffness();
  const double w_lo = omega(*lo), w_hi = std::max(omega(*hi), 1.001 * w_lo);
  const int n = model.maxwell_branches;
  const double rise = std::max(k_hi.real() - k_lo.real(), 0.1 * std::abs(k_lo));
  Vector p;
  p.push_back(std::max(n > 0 ? k_lo.real() * 0.9 : k_lo.real(), 1e-3 * std::abs(k_lo)));
  p.push_back(std::max(k_hi.imag() / w_hi * (n > 0 ? 0.3 : 1.0), 1e-3 * std::abs(k_hi) / w_hi));
  for (int b = 0; b < n; ++b) {
    const double t = (b + shift) / n;
    const double corner = std::exp(std::log(w_lo) + t * (std::log(w_hi) - std::log(w_lo)));
    p.push_back(rise / n);
    p.push_back(rise / n / corner);
  }
  return p;
}

// Branches by ascending time constant c_i/k_i (they are interchangeable in K*).
void sort_branches(const BushingModel& model, Vector& p) {
  std::vector<std::pair<double, double>> branches;
  for (int b = 0; b < model.maxwell_branches; ++b)
    branches.emplace_back(p[2 + 2 * b], p[3 + 2 * b]);
  std::sort(branches.begin(), branches.end(),
            [](const auto& a, const auto& b) { return a.second / a.first < b.second / b.first; });
  for (int b = 0; b < model.maxwell_branches; ++b)
    std::tie(p[2 + 2 * b], p[3 + 2 * b]) = branches[b];
}

}  // namespace

double relative_rms_error(const BushingModel& model, const Vector& parameters,
                          const std::vector<StiffnessPoint>& rows) {
  const double w = total_weight(rows);
  double sum = 0;
  for (const StiffnessPoint& r : rows)
    sum += r.weight *
           std::norm((bushing_stiffness(model, parameters, omega(r)) - r.complex_stiffness()) /
                     r.stiffness);
  return std::sqrt(sum / w);
}

double fit_objective(const BushingModel& model, const std::vector<StiffnessPoint>& rows,
                     const Vector& q) {
  return LeastSquares{model, &rows, total_weight(rows)}.objective(q);
}

Vector fit_objective_gradient(const BushingModel& model, const std::vector<StiffnessPoint>& rows,
                              const Vector& q) {
  return LeastSquares{model, &rows, total_weight(rows)}.gradient(q);
}

BushingFit fit_bushing(const BushingModel& model, const std::vector<StiffnessPoint>& rows,
                       const BushingFitOptions& options) {
  const std::size_t n = model.parameter_count();
  if (2 * rows.size() < n)
    throw std::invalid_argument(
        fmt::format("{} has {} parameters but the table gives {} values ({} rows)", model.name(), n,
                    2 * rows.size(), rows.size()));
  const double weight_sum = total_weight(rows);
  if (!(weight_sum > 0)) throw std::invalid_argument("all weights are zero");
  const LeastSquares ls{model, &rows, weight_sum};

  BushingFit best;
  best.model = model;
  best.amplitude = rows.front().amplitude;
  best.rms_error = kInfinity;
  const std::vector<double> shifts = model.maxwell_branches == 0
                                         ? std::vector<double>{0.5}
                                         : std::vector<double>{0.5, 0.2, 0.8, 0.35, 0.65};
  for (const double shift : shifts) {
    NlpProblem nlp;
    for (const double v : start_point(model, rows, shift)) {
      nlp.x_start.push_back(std::log(v));
      // Positive bounds p in [1e-12, 1e12] x the start: wide enough for any physical bushing,
      // finite so that a branch the data do not need cannot run off to p = 0.
      nlp.x_lower.push_back(std::log(v) - std::log(1e12));
      nlp.x_upper.push_back(std::log(v) + std::log(1e12));
    }
    nlp.objective = [&ls](const Vector& q) { return ls.objective(q); };
    nlp.gradient = [&ls](const Vector& q) { return ls.gradient(q); };
    nlp.hessian = [&ls](const Vector& q, double sigma, const Vector&) {
      return ls.gauss_newton(q, sigma);
    };
    const NlpResult r = solve_nlp(nlp, {options.max_iterations, options.tolerance, 0, {}});
    ++best.starts;
    Vector p = ls.physical(r.x);
    const double rms = relative_rms_error(model, p, rows);
    if (rms < best.rms_error) {
      sort_branches(model, p);
      best.parameters = p;
      best.rms_error = rms;
      best.status = r.status;
      best.converged = r.converged;
      best.iterations = r.iterations;
      best.history = r.history;
    }
  }
  return best;
}

}  // namespace cvm::studies
