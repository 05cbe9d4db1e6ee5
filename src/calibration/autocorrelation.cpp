// SPDX-License-Identifier: MIT
#include "attcal/calibration/autocorrelation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace attcal::calibration {
namespace {

// The lag sums g(k) = sum over grid pairs (i, i + k) both present of d_i d_{i+k}, d = x - mean,
// kBatch consecutive lags per pass over the present values: each lag's sum adds the same products
// in the same order (ascending i) as a pass of its own would, so the sums are exactly those. The
// values are laid out densely on their grid span with zeros in the holes: a product with a hole
// adds +-0 and leaves the sum as it was, so the inner loop over the batch's lags needs no test and
// the compiler vectorises it; the holes are never visited as the first value of a pair.
class LagSums {
 public:
  LagSums(std::span<const double> x, std::span<const std::int64_t> index, double mean) : index_(index) {
    assert(x.size() == index.size());
    if (x.empty()) return;
    z_.assign(static_cast<std::size_t>(index.back() - index.front() + 1), 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      assert(i == 0 || index[i] > index[i - 1]);
      z_[offset(i)] = x[i] - mean;
    }
  }

  double operator()(std::size_t lag) {
    if (!filled_ || lag < first_ || lag >= first_ + kBatch) fill(lag);
    return sums_[lag - first_];
  }
  // Grid steps the values span (the last index - the first + 1).
  std::size_t span() const { return z_.size(); }

 private:
  static constexpr std::size_t kBatch = 16;

  std::size_t offset(std::size_t i) const { return static_cast<std::size_t>(index_[i] - index_.front()); }

  void fill(std::size_t k0) {
    double s[kBatch] = {};
    const std::size_t n = z_.size();
    const double* z = z_.data();
    for (std::size_t v = 0; v < index_.size(); ++v) {
      const std::size_t i = offset(v);
      if (i + k0 >= n) break;
      const double a = z[i];
      const double* b = z + i + k0;
      if (n - i - k0 >= kBatch) {
        for (std::size_t l = 0; l < kBatch; ++l) s[l] += a * b[l];
      } else {
        for (std::size_t l = 0; l < n - i - k0; ++l) s[l] += a * b[l];
      }
    }
    std::copy(s, s + kBatch, sums_);
    first_ = k0;
    filled_ = true;
  }

  std::span<const std::int64_t> index_;
  std::vector<double> z_;  // x - mean on the grid, 0 in the holes
  bool filled_ = false;
  std::size_t first_ = 0;  // lag of sums_[0]
  double sums_[kBatch] = {};
};

double mean_of(std::span<const double> x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  return mean / static_cast<double>(x.size());
}

// Geyer's initial positive sequence on the lag sums g(k) (g(0) > 0): tau_int and the truncation
// lag; lags beyond max_lag are not used.
template <typename LagSum>
void geyer(LagSum& g, double g0, std::size_t max_lag, double& tau_int, std::size_t& lag) {
  double sum = 0.0;  // sum of Gamma_m over the accepted pairs
  lag = 0;
  for (std::size_t m = 0;; ++m) {
    const std::size_t k0 = 2 * m, k1 = 2 * m + 1;
    if (k1 > max_lag) break;
    const double gamma = (k0 == 0 ? 1.0 : g(k0) / g0) + g(k1) / g0;
    if (!(gamma > 0.0)) break;
    sum += gamma;
    lag = k1;
  }
  tau_int = sum > 0.0 ? -1.0 + 2.0 * sum : 1.0;
}

}  // namespace

TimeGrid time_grid(std::span<const Time> times) {
  TimeGrid g;
  if (times.empty()) return g;
  g.index.assign(times.size(), 0);
  if (times.size() < 2) return g;
  std::vector<std::int64_t> steps;
  for (std::size_t i = 1; i < times.size(); ++i) steps.push_back(times[i].ns() - times[i - 1].ns());
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const std::int64_t dt_ns = steps[steps.size() / 2];
  if (dt_ns <= 0) return g;
  g.spacing_s = static_cast<double>(dt_ns) * 1e-9;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double steps_from_start = static_cast<double>(times[i].ns() - times[0].ns()) / static_cast<double>(dt_ns);
    g.index[i] = std::llround(steps_from_start);
  }
  return g;
}

std::vector<double> autocorrelation(std::span<const double> x, std::span<const std::int64_t> index,
                                    std::size_t max_lag) {
  std::vector<double> rho(max_lag + 1, 0.0);
  rho[0] = 1.0;
  if (x.size() < 2) return rho;
  LagSums g(x, index, mean_of(x));
  const double c0 = g(0);
  if (!(c0 > 0.0)) return rho;
  for (std::size_t k = 1; k <= max_lag; ++k) rho[k] = g(k) / c0;
  return rho;
}

EffectiveSampleSize effective_sample_size(std::span<const double> x, std::span<const std::int64_t> index) {
  EffectiveSampleSize e;
  e.n = x.size();
  if (e.n == 0) return e;
  e.n_eff = static_cast<double>(e.n);
  if (e.n < 2) return e;
  LagSums g(x, index, mean_of(x));
  const double c0 = g(0);
  if (!(c0 > 0.0)) return e;
  geyer(g, c0, e.n / 2, e.tau_int, e.truncation_lag);
  e.n_eff = std::clamp(static_cast<double>(e.n) / e.tau_int, 1.0, static_cast<double>(e.n));
  return e;
}

double hac_variance(std::span<const double> psi, std::span<const std::int64_t> index, std::size_t bandwidth) {
  if (psi.empty()) return 0.0;
  LagSums g(psi, index, 0.0);
  double v = g(0);
  for (std::size_t k = 1; k <= bandwidth && k < g.span(); ++k) {
    const double w = 1.0 - static_cast<double>(k) / static_cast<double>(bandwidth + 1);
    v += 2.0 * w * g(k);
  }
  return std::max(v, 0.0);
}

}  // namespace attcal::calibration
