// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Autocorrelation of a series sampled on a regular time grid with holes (GNSS epochs that were
/// rejected or not compared), the effective number of independent samples, and the
/// heteroskedasticity- and autocorrelation-consistent (HAC) variance of a sum.
///
/// Why. Sensor-minus-GNSS differences are autocorrelated: sea-state periods of seconds against
/// 1-20 Hz epochs, multipath with a correlation time of tens of seconds. The mean of n such
/// values does not have variance s^2 / n (s^2 the variance of one value) but
///     Var(mean) = s^2 / n_eff,   n_eff = n / tau_int,   tau_int = 1 + 2 sum_{k>=1} rho_k,
/// rho_k the autocorrelation at lag k (Priestley 1981, "Spectral analysis and time series",
/// eq. 5.3.23; Sokal 1997, "Monte Carlo methods in statistical mechanics", eq. 2.19).
///
/// Grid. A value's grid index is round((t - t_0) / dt), dt the epochs' median spacing; lag k
/// pairs values whose indices differ by k, whatever lies between; missing values simply give no
/// pair. Autocovariances use the divisor n (the number of values), the usual estimator that
/// keeps the sequence positive semi-definite:
///     c_k = (1/n) sum_{pairs i, i+k present} (x_i - xbar)(x_{i+k} - xbar),  rho_k = c_k / c_0.
///
/// Truncation (documented rule). The sum over rho_k is cut by Geyer's initial positive sequence
/// (Geyer 1992, "Practical Markov chain Monte Carlo", Statistical Science 7(4), sec. 3.3): with
/// Gamma_m = rho_{2m} + rho_{2m+1}, sum the pairs while Gamma_m > 0, so that
///     tau_int = -1 + 2 sum_{m < M} Gamma_m = 1 + 2 sum_{k=1}^{2M-1} rho_k,
/// M the first m with Gamma_m <= 0, and no lag beyond n / 2. For a white series it stops after a
/// few lags; for an oscillating one (sea-state motion) it stops at the first negative lobe,
/// which counts the positively correlated neighbours and not the cancelling ones beyond. The
/// truncation lag is 2M - 1. n_eff is clamped to [1, n]: a series is never credited with more
/// independent samples than it has values.
///
/// Sums. The lag sums are formed directly up to lag 31, and beyond it, for values that fill an
/// eighth of their grid span or more, by FFT in chunks of 1024 lags (overlap-save): the same
/// sums to rounding (about 1e-15 of c_0), at O(log 1024) work per value and chunk instead of
/// O(1024).
///
/// HAC variance (Newey and West 1987, Econometrica 55(3), eq. 2): for an estimator that is a sum
/// of per-epoch terms psi_i (its influence), Var = sum_{|k| <= L} (1 - |k| / (L + 1)) G_k with
/// G_k = sum_i psi_i psi_{i+k} (pairs on the grid, as above), Bartlett weights and bandwidth L
/// the Geyer truncation lag of psi itself.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "attcal/time/time.hpp"

namespace attcal::calibration {

/// Grid indices of increasing times on one scale: round((t_i - t_0) / dt) with dt the median of
/// the spacings (seconds). Equal times give equal indices. Empty input gives empty output.
struct TimeGrid {
  double spacing_s = 0.0;            ///< dt, seconds (0 with fewer than two times)
  std::vector<std::int64_t> index;   ///< one per time
};
TimeGrid time_grid(std::span<const Time> times);
/// The same for n times given by their nanoseconds on one scale, ns(i) = Time::ns() of time i:
/// for times that are not kept in one array.
TimeGrid time_grid(std::size_t n, const std::function<std::int64_t(std::size_t)>& ns);

/// The autocorrelation rho_0..rho_max_lag (rho_0 = 1) of values x on grid indices `index`
/// (strictly increasing), as defined above. NaN values are not allowed (filter first). With
/// fewer than two values, or zero variance, every rho_k beyond 0 is 0.
std::vector<double> autocorrelation(std::span<const double> x, std::span<const std::int64_t> index,
                                    std::size_t max_lag);

/// The effective number of independent values and what it came from.
struct EffectiveSampleSize {
  std::size_t n = 0;              ///< values
  double tau_int = 1.0;           ///< integrated autocorrelation time, in epochs (>= 1 / n)
  double n_eff = 0.0;             ///< n / tau_int, clamped to [1, n] (0 when n = 0)
  std::size_t truncation_lag = 0; ///< 2M - 1 of Geyer's rule (0 when n < 2)
};
EffectiveSampleSize effective_sample_size(std::span<const double> x, std::span<const std::int64_t> index);

/// HAC variance of sum_i psi_i (influence terms on grid indices `index`, strictly increasing),
/// with the Bartlett kernel and the bandwidth L given (lags in grid steps).
double hac_variance(std::span<const double> psi, std::span<const std::int64_t> index, std::size_t bandwidth);

/// HAC covariance of sum_i psi_i for 3-vector terms psi_i = (psi[0][i], psi[1][i], psi[2][i]) on
/// grid indices `index` (strictly increasing), the Bartlett kernel and bandwidth L:
///     S = sum_i psi_i psi_i^T + sum_{0 < k <= L} w_k (G_k + G_k^T),  G_k = sum_i psi_i psi_{i+k}^T,
/// (pairs k grid steps apart, w_k = 1 - k / (L + 1)), summed as sum_i (psi_i psi_i^T + psi_i u_i^T +
/// u_i psi_i^T) with u_i = sum_{0 < d_ij <= L} w_{d_ij} psi_j. The triangle's u_i follow from two
/// running sums over the window of the L grid steps after i, p_i = sum psi_j and
/// q_i = sum d_ij psi_j: u_i = p_i - q_i / (L + 1), at O(1) per epoch instead of O(L); the
/// windows restart every 65536 epochs, so that the sums' rounding does not build up.
Eigen::Matrix3d hac_covariance(const std::array<std::span<const double>, 3>& psi, std::span<const std::int64_t> index,
                               std::size_t bandwidth);

}  // namespace attcal::calibration
