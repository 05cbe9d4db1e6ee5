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

}  // namespace
}  // namespace attcal::calibration
