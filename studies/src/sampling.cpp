#include "cvm/studies/sampling.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numeric>
#include <random>

namespace cvm::studies {

namespace {

/// A double in [0, 1) from the top 53 bits of one draw.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Fisher-Yates with an unbiased bounded draw (rejection), independent of the library's shuffle.
std::vector<std::size_t> permutation(std::size_t n, std::mt19937_64& rng) {
  std::vector<std::size_t> p(n);
  std::iota(p.begin(), p.end(), std::size_t{0});
  for (std::size_t i = n; i > 1; --i) {
    const std::uint64_t bound = i, limit = UINT64_MAX - UINT64_MAX % bound;
    std::uint64_t r = rng();
    while (r >= limit) r = rng();
    std::swap(p[i - 1], p[static_cast<std::size_t>(r % bound)]);
  }
  return p;
}

}  // namespace

std::vector<double> equally_spaced(double lower, double upper, int levels) {
  if (levels == 1) return {lower};
  std::vector<double> v(static_cast<std::size_t>(levels));
  for (int i = 0; i < levels; ++i) v[static_cast<std::size_t>(i)] = lower + (upper - lower) * i / (levels - 1);
  v.back() = upper;
  return v;
}

Design::Design(const std::vector<Parameter>& parameters, const Sampling& sampling) : method_(sampling.method) {
  if (method_ == SamplingMethod::Lhs) {
    const auto n = static_cast<std::size_t>(sampling.samples);
    if (n == 0) throw StudyError("sampling: LHS needs samples > 0");
    std::mt19937_64 rng(sampling.seed);
    for (const Parameter& p : parameters) {
      if (p.values.empty() && !(p.lower && p.upper))
        throw StudyError(fmt::format("{}: parameter {}: LHS needs lower and upper (or values)", p.where, p.name));
      const std::vector<std::size_t> perm = permutation(n, rng);
      std::vector<double> column(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double x = (static_cast<double>(perm[i]) + unit(rng)) / static_cast<double>(n);  // in [0, 1)
        if (!p.values.empty()) {
          const auto k = std::min(p.values.size() - 1, static_cast<std::size_t>(x * static_cast<double>(p.values.size())));
          column[i] = p.values[k];
        } else {
          column[i] = *p.lower + x * (*p.upper - *p.lower);
        }
      }
      lhs_.push_back(std::move(column));
    }
    size_ = n;
    return;
  }
  for (const Parameter& p : parameters) {
    if (!p.values.empty()) axes_.push_back(p.values);
    else if (method_ == SamplingMethod::Grid && p.levels >= 1) axes_.push_back(equally_spaced(*p.lower, *p.upper, p.levels));
    else
      throw StudyError(fmt::format("{}: parameter {}: {} sampling needs values = [...]{}", p.where, p.name,
                                   method_ == SamplingMethod::Grid ? "grid" : "list",
                                   method_ == SamplingMethod::Grid ? " or levels with lower and upper" : ""));
  }
  if (method_ == SamplingMethod::List) {
    size_ = axes_.front().size();
    for (std::size_t j = 0; j < axes_.size(); ++j)
      if (axes_[j].size() != size_)
        throw StudyError(fmt::format("{}: parameter {}: list sampling needs values of one length ({} here, {} for {})",
                                     parameters[j].where, parameters[j].name, axes_[j].size(), size_,
                                     parameters[0].name));
    return;
  }
  size_ = 1;
  for (const auto& a : axes_) size_ *= a.size();
}

std::vector<double> Design::variant(std::size_t index) const {
  std::vector<double> v;
  if (method_ == SamplingMethod::Lhs) {
    for (const auto& column : lhs_) v.push_back(column.at(index));
    return v;
  }
  if (method_ == SamplingMethod::List) {
    for (const auto& a : axes_) v.push_back(a.at(index));
    return v;
  }
  v.resize(axes_.size());
  std::size_t rest = index;
  for (std::size_t j = axes_.size(); j-- > 0;) {
    v[j] = axes_[j][rest % axes_[j].size()];
    rest /= axes_[j].size();
  }
  return v;
}

}  // namespace cvm::studies
