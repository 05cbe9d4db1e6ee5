// SPDX-License-Identifier: MIT
// Autocorrelation on a grid with holes, the effective number of samples (Geyer's truncation) and
// the HAC variance, against series whose integrated autocorrelation time is known in closed
// form: white noise (tau_int = 1) and AR(1) with coefficient phi (tau_int = (1 + phi) / (1 - phi),
// Priestley 1981 eq. 5.3.23 with rho_k = phi^k).

#include "attcal/calibration/autocorrelation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace attcal::calibration {
namespace {

std::vector<std::int64_t> consecutive(std::size_t n) {
  std::vector<std::int64_t> i(n);
  for (std::size_t k = 0; k < n; ++k) i[k] = static_cast<std::int64_t>(k);
  return i;
}

std::vector<double> ar1(std::size_t n, double phi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(n);
  double v = g(rng) / std::sqrt(1.0 - phi * phi);
  for (std::size_t k = 0; k < n; ++k) {
    v = phi * v + g(rng);
    x[k] = v;
  }
  return x;
}

TEST(TimeGrid, IndexesEpochsByTheMedianSpacingAndKeepsHoles) {
  const Time t0 = Time::from_calendar({2020, 1, 1, 0, 0, 0.0}, TimeScale::gpst);
  const std::vector<Time> times = {t0, t0.plus_seconds(0.2), t0.plus_seconds(0.4), t0.plus_seconds(1.0),
                                   t0.plus_seconds(1.2)};
  const TimeGrid g = time_grid(times);
  EXPECT_DOUBLE_EQ(g.spacing_s, 0.2);
  EXPECT_EQ(g.index, (std::vector<std::int64_t>{0, 1, 2, 5, 6}));
}

TEST(EffectiveSampleSize, WhiteNoiseKeepsNearlyAllItsSamples) {
  const std::size_t n = 20000;
  const std::vector<double> x = ar1(n, 0.0, 7);
  const EffectiveSampleSize e = effective_sample_size(x, consecutive(n));
  // tau_int's estimate from n values has sd of order sqrt(2 (2L + 1) / n) for truncation L.
  EXPECT_NEAR(e.tau_int, 1.0, 0.1) << "truncation lag " << e.truncation_lag;
  EXPECT_LE(e.n_eff, static_cast<double>(n));
}

TEST(EffectiveSampleSize, Ar1MatchesItsClosedForm) {
  const std::size_t n = 200000;
  for (const double phi : {0.5, 0.8, 0.95}) {
    SCOPED_TRACE(phi);
    const std::vector<double> x = ar1(n, phi, 11);
    const EffectiveSampleSize e = effective_sample_size(x, consecutive(n));
    const double expected = (1.0 + phi) / (1.0 - phi);
    // Relative sd of the estimated tau_int ~ sqrt(2 (2L + 1) / n) (Sokal 1997 eq. 2.23), L the
    // truncation lag: within 3 of those (the truncation bias exp(-L / tau_exp) is far smaller).
    const double rel_sd = std::sqrt(2.0 * (2.0 * static_cast<double>(e.truncation_lag) + 1.0) / static_cast<double>(n));
    EXPECT_NEAR(e.tau_int / expected, 1.0, 3.0 * rel_sd)
        << "tau_int " << e.tau_int << " against " << expected << ", lag " << e.truncation_lag;
  }
}

TEST(EffectiveSampleSize, HolesGiveNoPairsAndDoNotShiftLags) {
  // An AR(1) series with every third value removed keeps its autocorrelation at each lag.
  const std::size_t n = 60000;
  const double phi = 0.7;
  const std::vector<double> full = ar1(n, phi, 3);
  std::vector<double> x;
  std::vector<std::int64_t> index;
  for (std::size_t k = 0; k < n; ++k) {
    if (k % 3 == 2) continue;
    x.push_back(full[k]);
    index.push_back(static_cast<std::int64_t>(k));
  }
  const std::vector<double> rho = autocorrelation(x, index, 3);
  // Pairs at lag k exist for (2/3)^2 or 1/3 of the grid, and the divisor is n: the estimate is
  // the fraction of pairs times phi^k. Lag 1: pairs (0,1) of each triple, 1/3 of the grid, over
  // 2/3 of the values: 1/2 phi; lag 3: every value pairs, phi^3.
  EXPECT_NEAR(rho[1], 0.5 * phi, 0.02);
  EXPECT_NEAR(rho[3], std::pow(phi, 3), 0.02);
}

TEST(HacVariance, OfWhiteTermsIsTheirSumOfSquaresAndOfConstantTermsGrowsWithTheBandwidth) {
  const std::vector<double> psi = {1.0, -1.0, 1.0, -1.0};
  const std::vector<std::int64_t> index = consecutive(4);
  EXPECT_DOUBLE_EQ(hac_variance(psi, index, 0), 4.0);
  // L = 1: 4 + 2 * (1/2) * (-3) = 1.
  EXPECT_DOUBLE_EQ(hac_variance(psi, index, 1), 1.0);
  const std::vector<double> same = {1.0, 1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(hac_variance(same, index, 1), 4.0 + 2.0 * 0.5 * 3.0);
}

// The lag sums by brute force over the pairs, in long double (64-bit significand: its rounding is
// 2^11 times finer than the double sums it checks).
struct PairSums {
  std::vector<long double> g;  // g(0..max_lag)
};
PairSums brute_force_pair_sums(const std::vector<double>& x, const std::vector<std::int64_t>& index, double mean,
                               std::size_t max_lag) {
  PairSums p;
  p.g.assign(max_lag + 1, 0.0L);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i; j < x.size() && static_cast<std::size_t>(index[j] - index[i]) <= max_lag; ++j) {
      p.g[static_cast<std::size_t>(index[j] - index[i])] +=
          (static_cast<long double>(x[i]) - mean) * (static_cast<long double>(x[j]) - mean);
    }
  }
  return p;
}

// An AR(1) series on n grid steps with a tenth of them missing at random.
struct GappedSeries {
  std::vector<double> x;
  std::vector<std::int64_t> index;
};
GappedSeries gapped_ar1(std::size_t n, double phi, unsigned seed) {
  const std::vector<double> full = ar1(n, phi, seed);
  std::mt19937_64 rng(seed + 1);
  std::bernoulli_distribution missing(0.1);
  GappedSeries s;
  for (std::size_t k = 0; k < n; ++k) {
    if (missing(rng)) continue;
    s.x.push_back(full[k]);
    s.index.push_back(static_cast<std::int64_t>(k));
  }
  return s;
}

// rho_0..rho_max_lag of the series by brute force (the sums in long double, about its own mean).
std::vector<double> brute_force_rho(const GappedSeries& s, std::size_t max_lag) {
  double mean = 0.0;
  for (double v : s.x) mean += v;
  mean /= static_cast<double>(s.x.size());
  const PairSums p = brute_force_pair_sums(s.x, s.index, mean, max_lag);
  std::vector<double> rho(max_lag + 1);
  for (std::size_t k = 0; k <= max_lag; ++k) rho[k] = static_cast<double>(p.g[k] / p.g[0]);
  return rho;
}

TEST(Autocorrelation, MatchesTheBruteForcePairSumsAtEveryLagDirectAndByFft) {
  // Lags 0-31 are summed directly, from 32 on by FFT in chunks of 1024 (0-1023, 1024-2047,
  // 2048-3071): 2600 lags cross both chunk boundaries and the end of the span's last block.
  const GappedSeries s = gapped_ar1(6000, 0.9, 5);
  const std::size_t max_lag = 2600;
  const std::vector<double> rho = autocorrelation(s.x, s.index, max_lag);
  const std::vector<double> expected = brute_force_rho(s, max_lag);
  // Relative to g(0): the direct sums' rounding is at most n eps = 6e-13 (|sum d_i d_{i+k}| <=
  // g(0)), the FFT's about eps log2(2048) per block, 2.4e-15 over the 6 blocks.
  for (std::size_t k = 0; k <= max_lag; ++k) ASSERT_NEAR(rho[k], expected[k], 1e-12) << "lag " << k;
}

TEST(Autocorrelation, LagsBeyondAShortSpanAreExactlyZeroByFftToo) {
  // About 300 grid steps, a tenth missing: the FFT's first chunk (lags 0-1023) reaches past the
  // span's last lag, and a second chunk (1024-2047) starts past it. Lags without a pair sum to 0
  // exactly.
  const GappedSeries s = gapped_ar1(300, 0.8, 13);
  const auto last_lag = static_cast<std::size_t>(s.index.back() - s.index.front());
  const std::size_t max_lag = 1500;
  const std::vector<double> rho = autocorrelation(s.x, s.index, max_lag);
  const std::vector<double> expected = brute_force_rho(s, last_lag);
  // Relative to g(0), as above: the direct sums' rounding at most n u (u = 2^-53, n the values,
  // about 270: 3e-14), the FFT's about u log2(2048) for its one block.
  const double bound = (static_cast<double>(s.x.size()) + 11.0) * 0x1p-53;
  for (std::size_t k = 0; k <= last_lag; ++k) ASSERT_NEAR(rho[k], expected[k], bound) << "lag " << k;
  for (std::size_t k = last_lag + 1; k <= max_lag; ++k) ASSERT_EQ(rho[k], 0.0) << "lag " << k;
}

TEST(HacVariance, MatchesTheBruteForceBartlettSumPastTheFftsFirstLag) {
  const GappedSeries s = gapped_ar1(6000, 0.95, 9);
  const std::size_t bandwidth = 1500;
  const PairSums p = brute_force_pair_sums(s.x, s.index, 0.0, bandwidth);
  long double expected = p.g[0];
  long double scale = p.g[0];  // what the rounding is relative to: g(0) per lag
  for (std::size_t k = 1; k <= bandwidth; ++k) {
    const long double w = 1.0L - static_cast<long double>(k) / static_cast<long double>(bandwidth + 1);
    expected += 2.0L * w * p.g[k];
    scale += 2.0L * w * p.g[0];
  }
  EXPECT_NEAR(hac_variance(s.x, s.index, bandwidth), static_cast<double>(expected),
              1e-12 * static_cast<double>(scale));
}

TEST(HacCovariance, MatchesTheBruteForceBartlettSumsAndTheScalarVariance) {
  // Three correlated AR(1) components on a grid with a tenth of it missing and two stretches
  // longer than the bandwidth missing (windows that empty), over more than two of the running
  // sums' 65536-epoch blocks. Against the Bartlett-weighted pair sums by brute force in long
  // double, relative to sum_i |psi_i|^2 (1 + 2 L), the sums' scale: the running sums lose about
  // eps per update within a block (2^16 updates at most, ~1e-11 in the worst case, typically
  // sqrt of that), the bound 1e-10; and each diagonal entry against hac_variance, which forms its
  // lag sums by FFT.
  const GappedSeries a = gapped_ar1(150000, 0.95, 21), b = gapped_ar1(150000, 0.8, 22);
  std::vector<double> psi[3];
  std::vector<std::int64_t> index;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    const std::int64_t k = a.index[i];
    if ((k > 40000 && k < 40400) || (k > 131000 && k < 132500)) continue;
    index.push_back(k);
    psi[0].push_back(a.x[i]);
    psi[1].push_back(0.6 * a.x[i] + b.x[std::min(i, b.x.size() - 1)]);
    psi[2].push_back(-0.3 * a.x[i] + 0.1);
  }
  for (const std::size_t bandwidth : {0UL, 37UL, 300UL}) {
    long double expected[3][3] = {}, scale = 0.0L;
    for (std::size_t i = 0; i < index.size(); ++i) {
      for (int r = 0; r < 3; ++r) scale += static_cast<long double>(psi[r][i]) * psi[r][i] * (1.0L + 2.0L * bandwidth);
      for (std::size_t j = i; j < index.size() && index[j] - index[i] <= static_cast<std::int64_t>(bandwidth); ++j) {
        const auto lag = static_cast<long double>(index[j] - index[i]);
        const long double w = 1.0L - lag / static_cast<long double>(bandwidth + 1);
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) {
            const long double pair = static_cast<long double>(psi[r][i]) * psi[c][j];
            expected[r][c] += w * pair;
            if (j != i) expected[c][r] += w * pair;
          }
        }
      }
    }
    const Eigen::Matrix3d s = hac_covariance({psi[0], psi[1], psi[2]}, index, bandwidth);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(s(r, c), static_cast<double>(expected[r][c]), 1e-10 * static_cast<double>(scale))
            << "L " << bandwidth << ", entry " << r << c;
      }
      EXPECT_NEAR(s(r, r), hac_variance(psi[r], index, bandwidth), 1e-10 * static_cast<double>(scale)) << "L " << bandwidth;
    }
  }
}

}  // namespace
}  // namespace attcal::calibration
