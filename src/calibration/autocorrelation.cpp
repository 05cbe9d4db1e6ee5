// SPDX-License-Identifier: MIT
#include "attcal/calibration/autocorrelation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <complex>
#include <limits>

#include <unsupported/Eigen/FFT>

namespace attcal::calibration {
namespace {

// The lag sums g(k) = sum over grid pairs (i, i + k) both present of d_i d_{i+k}, d = x - mean.
// The values are laid out densely on their grid span with zeros in the holes: a product with a
// hole adds +-0, so g(k) = sum_i z_i z_{i+k} over the whole span, and lags are asked for in
// increasing order (Geyer's sequence, the HAC sum) and filled a range at a time.
//
// Direct: kBatch consecutive lags per pass over the present values. Each lag's sum adds the same
// products in the same order (ascending i) as a pass of its own would; the inner loop over the
// batch's lags needs no test and the compiler vectorises it.
//
// FFT (from lag kFftFrom on, for values that fill enough of their span): the K = kFftLags lags
// of chunk q, qK to qK + K - 1, at a time. The span is cut into blocks a_b of K values, each with
// its spectrum A_b = FFT of a_b zero-padded to N = 2K. The 2K values c that start qK after a_b's
// first are a_{b+q} followed by a_{b+q+1}, so FFT c = A_{b+q} + (-1)^j A_{b+q+1} (a shift by
// N / 2 turns the sign of every odd bin). The circular cross-correlation
// IFFT(conj(A_b) FFT c)_m = sum_j a_b,j c_{j+m} has no wrap-around for m < K (j + m < 2K): it is
// block b's share of g(qK + m). The inverse transform is linear, so the blocks' products are
// summed bin by bin and transformed back once: a chunk costs one forward FFT of N points per
// block, and keeps the last q + 2 spectra. On dense values a chunk takes about as long as three
// direct batches (diagnostics_bench): from lag 32 on, a series whose Geyer sequence runs to the
// 500-900 lags of a sea trial's differences costs a fifth of the direct sums. The sums differ from the
// direct ones by rounding, about eps log2(N) relative to g(0) (Oppenheim and Schafer 2010,
// "Discrete-time signal processing", sec. 9.7).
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
    // A chunk costs about as much per grid step of the span as 45 direct lags per value: for the
    // 500-900 lags of a sea trial's series the FFT wins once the values fill a tenth to a
    // twentieth of their span; an eighth, to be clear of it.
    by_fft_ = x.size() * kDenseFraction >= z_.size();
  }

  double operator()(std::size_t lag) {
    if (sums_.empty() || lag < first_ || lag >= first_ + sums_.size()) {
      if (lag >= kFftFrom && by_fft_) {
        fill_fft(lag);
      } else {
        fill_direct(lag);
      }
    }
    return sums_[lag - first_];
  }
  // Grid steps the values span (the last index - the first + 1).
  std::size_t span() const { return z_.size(); }

 private:
  static constexpr std::size_t kBatch = 16;
  static constexpr std::size_t kFftFrom = 32;
  static constexpr std::size_t kFftLags = 1024;
  static constexpr std::size_t kDenseFraction = 8;

  std::size_t offset(std::size_t i) const { return static_cast<std::size_t>(index_[i] - index_.front()); }

  void fill_direct(std::size_t k0) {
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
    sums_.assign(s, s + kBatch);
    first_ = k0;
  }

  // Chunk q = lag / K, as above.
  void fill_fft(std::size_t lag) {
    constexpr std::size_t K = kFftLags, N = 2 * kFftLags, kBins = K + 1;
    const std::size_t q = lag / K;
    const std::size_t blocks = (z_.size() + K - 1) / K;
    sums_.assign(K, 0.0);
    first_ = q * K;
    if (first_ >= z_.size()) return;  // no pair this far apart
    // kissfft's real transforms: the half spectrum (K + 1 bins) forward, no 1/N scaling back.
    Eigen::FFT<double> transforms;
    auto& fft = transforms.impl();
    std::vector<double> block(N, 0.0);  // a_b, then K zeros
    std::vector<std::complex<double>> ring((q + 2) * kBins);  // A_b ... A_{b+q+1}, slot b mod (q + 2)
    const auto slot = [&](std::size_t b) { return ring.data() + (b % (q + 2)) * kBins; };
    // A_b into its slot; zeros past the span's last block.
    const auto transform = [&](std::size_t b) {
      if (b >= blocks) {
        std::fill(slot(b), slot(b) + kBins, 0.0);
        return;
      }
      const auto from = z_.begin() + static_cast<std::ptrdiff_t>(b * K);
      const auto count = static_cast<std::ptrdiff_t>(std::min(K, z_.size() - b * K));
      std::fill(std::copy(from, from + count, block.begin()), block.begin() + K, 0.0);
      fft.fwd(slot(b), block.data(), static_cast<int>(N));
    };
    for (std::size_t b = 0; b <= q; ++b) transform(b);  // q < blocks: first_ is within the span
    std::vector<std::complex<double>> sum(kBins, 0.0);
    for (std::size_t b = 0; b + q < blocks; ++b) {
      transform(b + q + 1);  // over A_{b-1}, no longer needed
      const std::complex<double>* own = slot(b);
      const std::complex<double>* near = slot(b + q);
      const std::complex<double>* far = slot(b + q + 1);
      for (std::size_t j = 0; j < kBins; ++j) {
        sum[j] += std::conj(own[j]) * (j % 2 == 0 ? near[j] + far[j] : near[j] - far[j]);
      }
    }
    std::vector<double> r(N);
    fft.inv(r.data(), sum.data(), static_cast<int>(N));
    // Lags the span does not reach have no pair: exactly 0, not the transforms' rounding.
    const std::size_t reached = std::min(K, z_.size() - first_);
    for (std::size_t m = 0; m < reached; ++m) sums_[m] = r[m] / static_cast<double>(N);  // the unscaled inverse's N
  }

  std::span<const std::int64_t> index_;
  std::vector<double> z_;  // x - mean on the grid, 0 in the holes
  bool by_fft_ = false;
  std::size_t first_ = 0;     // lag of sums_[0]
  std::vector<double> sums_;  // g(first_), g(first_ + 1), ...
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
  return time_grid(times.size(), [times](std::size_t i) { return times[i].ns(); });
}

TimeGrid time_grid(std::size_t n, const std::function<std::int64_t(std::size_t)>& ns) {
  TimeGrid g;
  if (n == 0) return g;
  g.index.assign(n, 0);
  if (n < 2) return g;
  // The steps, in the index's room until their median is known (one vector of n, not two).
  std::vector<std::int64_t>& steps = g.index;
  for (std::size_t i = 1; i < n; ++i) steps[i - 1] = ns(i) - ns(i - 1);
  const auto median = steps.begin() + static_cast<std::ptrdiff_t>((n - 1) / 2);
  std::nth_element(steps.begin(), median, steps.begin() + static_cast<std::ptrdiff_t>(n - 1));
  const std::int64_t dt_ns = *median;
  std::fill(g.index.begin(), g.index.end(), 0);
  if (dt_ns <= 0) return g;
  g.spacing_s = static_cast<double>(dt_ns) * 1e-9;
  const std::int64_t first = ns(0);
  for (std::size_t i = 0; i < n; ++i) {
    const double steps_from_start = static_cast<double>(ns(i) - first) / static_cast<double>(dt_ns);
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
