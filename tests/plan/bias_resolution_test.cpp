// SPDX-License-Identifier: MIT
#include "attcal/plan/bias_resolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "attcal/core/angle.hpp"

namespace attcal::plan {
namespace {

// n_eff = n^2 / sum_{i,j} rho^|i-j|, summed term by term.
double brute_force_effective_samples(int n, double rho) {
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) sum += std::pow(rho, std::abs(i - j));
  }
  return static_cast<double>(n) * n / sum;
}

TEST(BiasResolution, EffectiveSamplesMatchTheDoubleSum) {
  for (const int n : {1, 2, 7, 60, 500}) {
    for (const double rho : {0.0, 0.1, 0.5, 0.9, 0.999}) {
      const double expected = brute_force_effective_samples(n, rho);
      EXPECT_NEAR(effective_samples(n, rho), expected, 1e-10 * expected)
          << "n " << n << " rho " << rho;
    }
  }
}

TEST(BiasResolution, EffectiveSamplesLimits) {
  EXPECT_DOUBLE_EQ(effective_samples(3600, 0.0), 3600.0);  // white
  // tau >> dt: about duration / (2 tau); 3600 s at 1 Hz with tau = 30 s: n (1 - rho) / (1 + rho).
  const double rho = std::exp(-1.0 / 30.0);
  EXPECT_NEAR(effective_samples(3600, rho), 3600 * (1 - rho) / (1 + rho),
              0.01 * 3600 * (1 - rho) / (1 + rho));
  EXPECT_NEAR(effective_samples(3600, rho), 3600 / (2 * 30.0), 0.01 * 60);
  // Correlation far longer than the trial: the whole trial is about one sample.
  EXPECT_NEAR(effective_samples(1e8, std::exp(-1e-12)), 1.0, 1e-3);
}

TEST(BiasResolution, NormalQuantiles) {
  EXPECT_NEAR(two_sided_z(0.95), 1.959963985, 1e-6);
  EXPECT_NEAR(two_sided_z(0.99), 2.575829304, 1e-6);
  EXPECT_NEAR(two_sided_z(0.6826894921), 1.0, 1e-6);
}

TEST(BiasResolution, WhiteErrorsFollowTheStatedFormula) {
  io::PlanSection s;
  s.duration_s = 1800.5;  // floor: 1800 epochs at 1 Hz
  s.rate_hz = 1.0;
  s.sensor_noise_heading_arcsec = 60.0;
  s.sensor_noise_pitch_arcsec = 0.0;
  s.sensor_noise_roll_arcsec = 30.0;
  const Eigen::Vector3d gnss = Eigen::Vector3d(20.0, 30.0, 40.0) / kArcsecPerRad;
  const BiasResolution b = resolvable_bias(gnss, s);
  EXPECT_DOUBLE_EQ(b.epochs, 1800.0);
  EXPECT_DOUBLE_EQ(b.effective_epochs, 1800.0);
  const Eigen::Vector3d got = b.resolvable_rad * kArcsecPerRad;
  EXPECT_NEAR(got.x(), 1.959964 * std::sqrt(20.0 * 20 + 60 * 60) / std::sqrt(1800.0), 1e-5);
  EXPECT_NEAR(got.y(), 1.959964 * 30.0 / std::sqrt(1800.0), 1e-5);
  EXPECT_NEAR(got.z(), 1.959964 * 50.0 / std::sqrt(1800.0), 1e-5);
}

TEST(BiasResolution, CorrelatedErrorsNeedALongerTrial) {
  io::PlanSection white, correlated;
  correlated.correlation_time_s = 20.0;
  const Eigen::Vector3d gnss = Eigen::Vector3d::Constant(20.0 / kArcsecPerRad);
  const BiasResolution w = resolvable_bias(gnss, white), c = resolvable_bias(gnss, correlated);
  EXPECT_GT(c.resolvable_rad.x(), 5.0 * w.resolvable_rad.x());  // sqrt(2 tau / dt) ~ 6.3
  // With correlated errors the white trial's resolution takes n / n_eff times as long; n_eff is
  // not exactly proportional to n (its end term is a relative 2 rho / (n (1 - rho^2)) = 0.6 %
  // here), so the two agree to 1 %.
  io::PlanSection longer = correlated;
  longer.duration_s = white.duration_s * c.epochs / c.effective_epochs;
  EXPECT_NEAR(resolvable_bias(gnss, longer).resolvable_rad.x(), w.resolvable_rad.x(),
              0.01 * w.resolvable_rad.x());
}

// The model's claim, checked by simulation: the sd of the mean of n Gauss-Markov samples is
// sigma / sqrt(n_eff). 4000 trials of 400 samples; the sample sd's relative SE is 1/sqrt(2 * 4000).
TEST(BiasResolution, StandardErrorOfTheMeanMatchesSimulatedGaussMarkovErrors) {
  const int n = 400, trials = 4000;
  const double rho = std::exp(-1.0 / 5.0), sigma = 1.0;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  double sum2 = 0;
  for (int t = 0; t < trials; ++t) {
    double x = sigma * normal(rng), mean = 0;  // stationary start
    for (int k = 0; k < n; ++k) {
      mean += x / n;
      x = rho * x + sigma * std::sqrt(1 - rho * rho) * normal(rng);
    }
    sum2 += mean * mean;
  }
  const double sd = std::sqrt(sum2 / trials);
  EXPECT_NEAR(sd / (sigma / std::sqrt(effective_samples(n, rho))), 1.0,
              4.0 / std::sqrt(2.0 * trials));
}

}  // namespace
}  // namespace attcal::plan
