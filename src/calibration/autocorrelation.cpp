// SPDX-License-Identifier: MIT
#include "attcal/calibration/autocorrelation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace attcal::calibration {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The values laid out densely on their grid span, NaN where the grid has no value.
std::vector<double> dense(std::span<const double> x, std::span<const std::int64_t> index) {
  assert(x.size() == index.size());
  if (x.empty()) return {};
  const std::int64_t span = index.back() - index.front() + 1;
  std::vector<double> d(static_cast<std::size_t>(span), kNaN);
  for (std::size_t i = 0; i < x.size(); ++i) {
    assert(i == 0 || index[i] > index[i - 1]);
    d[static_cast<std::size_t>(index[i] - index.front())] = x[i];
  }
  return d;
}

// The lag sums g(k) = sum over grid pairs (i, i + k) both present of d_i d_{i+k}, kBatch
// consecutive lags per pass over the present values: each lag's sum adds the same products in the
// same order (ascending i) as a pass of its own would, so the sums are exactly those. The holes
// of the grid hold zeros in the copy read here: a product with a hole adds +-0 and leaves the sum
// as it was, so the inner loop over the batch's lags needs no test and the compiler vectorises it;
// the holes are never visited as the first value of a pair.
class LagSums {
 public:
  explicit LagSums(const std::vector<double>& d) : z_(d.size()) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (std::isnan(d[i])) continue;
      z_[i] = d[i];
      present_.push_back(i);
    }
  }

  double operator()(std::size_t lag) {
    if (!filled_ || lag < first_ || lag >= first_ + kBatch) fill(lag);
    return sums_[lag - first_];
  }

 private:
  static constexpr std::size_t kBatch = 16;

  void fill(std::size_t k0) {
    double s[kBatch] = {};
    const std::size_t n = z_.size();
    const double* z = z_.data();
    for (const std::size_t i : present_) {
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

  std::vector<double> z_;  // the values on the grid, 0 in the holes
  std::vector<std::size_t> present_;
  bool filled_ = false;
  std::size_t first_ = 0;  // lag of sums_[0]
  double sums_[kBatch] = {};
};

// Centred dense layout and its lag-0 sum of squares.
std::vector<double> centred_dense(std::span<const double> x, std::span<const std::int64_t> index) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> c(x.begin(), x.end());
  for (double& v : c) v -= mean;
  return dense(c, index);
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
  const std::vector<double> d = centred_dense(x, index);
  LagSums g(d);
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
  const std::vector<double> d = centred_dense(x, index);
  LagSums g(d);
  const double c0 = g(0);
  if (!(c0 > 0.0)) return e;
  geyer(g, c0, e.n / 2, e.tau_int, e.truncation_lag);
  e.n_eff = std::clamp(static_cast<double>(e.n) / e.tau_int, 1.0, static_cast<double>(e.n));
  return e;
}

double hac_variance(std::span<const double> psi, std::span<const std::int64_t> index, std::size_t bandwidth) {
  if (psi.empty()) return 0.0;
  const std::vector<double> d = dense(psi, index);
  LagSums g(d);
  double v = g(0);
  for (std::size_t k = 1; k <= bandwidth && k < d.size(); ++k) {
    const double w = 1.0 - static_cast<double>(k) / static_cast<double>(bandwidth + 1);
    v += 2.0 * w * g(k);
  }
  return std::max(v, 0.0);
}

}  // namespace attcal::calibration
