// SPDX-License-Identifier: MIT
#include "attcal/calibration/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace attcal::calibration {
namespace {

TEST(RunningStatistics, EmptyIsNaN) {
  const RunningStatistics s;
  EXPECT_EQ(s.count(), 0U);
  EXPECT_TRUE(std::isnan(s.mean()));
  EXPECT_TRUE(std::isnan(s.variance()));
  EXPECT_TRUE(std::isnan(s.standard_deviation()));
  EXPECT_TRUE(std::isnan(s.min()));
  EXPECT_TRUE(std::isnan(s.max()));
  EXPECT_TRUE(std::isnan(s.rms()));
}

TEST(RunningStatistics, SingleValue) {
  RunningStatistics s;
  s.add(-2.5);
  EXPECT_EQ(s.count(), 1U);
  EXPECT_EQ(s.mean(), -2.5);
  EXPECT_EQ(s.variance(), 0.0);
  EXPECT_EQ(s.min(), -2.5);
  EXPECT_EQ(s.max(), -2.5);
  EXPECT_EQ(s.rms(), 2.5);
}

TEST(RunningStatistics, VarianceIsThePopulationOne) {
  RunningStatistics s;
  for (double x : {1.0, 2.0, 3.0, 4.0}) s.add(x);
  EXPECT_DOUBLE_EQ(s.mean(), 2.5);
  EXPECT_DOUBLE_EQ(s.variance(), 1.25);  // sum of squared deviations 5, divided by n = 4 (not 3)
  EXPECT_DOUBLE_EQ(s.min(), 1.0);
  EXPECT_DOUBLE_EQ(s.max(), 4.0);
  EXPECT_DOUBLE_EQ(s.rms(), std::sqrt(30.0 / 4.0));
}

TEST(RunningStatistics, RmsSquaredIsMeanSquaredPlusVariance) {
  RunningStatistics s;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(3.0, 0.5);
  for (int i = 0; i < 1000; ++i) s.add(noise(rng));
  const double lhs = s.rms() * s.rms();
  const double rhs = s.mean() * s.mean() + s.variance();
  EXPECT_NEAR(lhs, rhs, 4e-16 * rhs);
}

// Welford against a two-pass computation in long double on 1e6 values of mean 1e4, with
// spreads of 1 and 0.01, where the one-pass sum-of-squares formula loses 6 to 12 of its 16
// digits (the squares are 1e8 to 1e12 times the variance). The shifted update keeps both the
// mean and the variance to a relative 1e-12: its rounding is of order eps per step on the
// spread itself, accumulating to well under sqrt(n) eps = 1e-13 in practice.
class WelfordLargeMean : public ::testing::TestWithParam<double> {};

TEST_P(WelfordLargeMean, MatchesTwoPassToOnePartIn1e12) {
  constexpr int kN = 1'000'000;
  const double spread = GetParam();
  std::mt19937_64 rng(20240601);
  std::normal_distribution<double> value(1e4, spread);
  std::vector<double> xs(kN);
  for (double& x : xs) x = value(rng);

  RunningStatistics s;
  double sum = 0.0, sum_sq = 0.0;
  for (double x : xs) {
    s.add(x);
    sum += x;
    sum_sq += x * x;
  }

  long double ref_sum = 0.0L;
  for (double x : xs) ref_sum += x;
  const long double ref_mean = ref_sum / kN;
  long double ref_m2 = 0.0L;
  for (double x : xs) ref_m2 += (x - ref_mean) * (x - ref_mean);
  const auto ref_var = static_cast<double>(ref_m2 / kN);

  EXPECT_EQ(s.count(), static_cast<std::size_t>(kN));
  EXPECT_LT(std::abs(s.mean() - static_cast<double>(ref_mean)) / static_cast<double>(ref_mean), 1e-12);
  EXPECT_LT(std::abs(s.variance() - ref_var) / ref_var, 1e-12);

  const double naive_var = sum_sq / kN - (sum / kN) * (sum / kN);
  EXPECT_GT(std::abs(naive_var - ref_var) / ref_var, 1e-8) << "the test data must defeat the naive formula";
}

INSTANTIATE_TEST_SUITE_P(Spreads, WelfordLargeMean, ::testing::Values(1.0, 0.01));

// The shift is the first value; an outlier there must not cost accuracy on the rest.
TEST(RunningStatistics, FirstValueFarFromTheRest) {
  RunningStatistics s;
  s.add(-1e6);
  for (int i = 0; i < 999; ++i) s.add(1e4 + (i % 2 == 0 ? 1.0 : -1.0));
  long double mean = (-1e6L + 999 * 1e4L + 1.0L) / 1000;  // 500 (+1) and 499 (-1) alternate
  long double m2 = (-1e6L - mean) * (-1e6L - mean) + 500 * (1e4L + 1 - mean) * (1e4L + 1 - mean) +
                   499 * (1e4L - 1 - mean) * (1e4L - 1 - mean);
  EXPECT_NEAR(s.mean(), static_cast<double>(mean), 1e-12 * std::abs(static_cast<double>(mean)));
  EXPECT_NEAR(s.variance(), static_cast<double>(m2 / 1000), 1e-12 * static_cast<double>(m2 / 1000));
  EXPECT_EQ(s.min(), -1e6);
  EXPECT_EQ(s.max(), 1e4 + 1.0);
}

}  // namespace
}  // namespace attcal::calibration
