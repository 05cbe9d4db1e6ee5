// SPDX-License-Identifier: MIT
// Reduction for display against brute force: each bucket's epochs found again from its own
// definition (equal intervals of time), their minimum and maximum by a plain scan.
#include "attcal/report/display_series.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace attcal::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(DisplaySeries, FewEpochsAreKeptWithBreaksAtGaps) {
  const std::vector<double> x = {0, 1, 2, 3, 8, 9, 10};  // a 5 s gap at 1 s spacing
  const std::vector<std::vector<double>> y = {{1, 2, 3, 4, 5, 6, 7}, {7, kNaN, 5, 4, 3, 2, 1}};
  const DisplaySeries d = reduce_for_display(x, y, 10);
  EXPECT_FALSE(d.reduced);
  EXPECT_EQ(d.epochs, 7u);
  EXPECT_EQ(d.x, (std::vector<double>{0, 1, 2, 3, 5.5, 8, 9, 10}));
  ASSERT_EQ(d.y.size(), 2u);
  EXPECT_TRUE(std::isnan(d.y[0][4]) && std::isnan(d.y[1][4]));
  EXPECT_EQ(d.y[0][5], 5.0);
  EXPECT_TRUE(std::isnan(d.y[1][1]));
}

TEST(DisplaySeries, EachBucketKeepsItsMinimumAndMaximumInTimeOrder) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(0.9, 1.1), value(-100.0, 100.0);
  const std::size_t n = 20000, buckets = 150;
  std::vector<double> x(n);
  std::vector<std::vector<double>> y(2, std::vector<double>(n));
  double t = 1000.0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = t += step(rng);
    y[0][i] = value(rng);
    y[1][i] = (i % 97 == 0) ? kNaN : std::sin(0.01 * static_cast<double>(i)) + 1e-3 * value(rng);
  }
  const DisplaySeries d = reduce_for_display(x, y, buckets);
  ASSERT_TRUE(d.reduced);
  ASSERT_EQ(d.x.size(), 2 * buckets);  // no gaps: every bucket holds ~133 epochs
  for (std::size_t b = 0; b < buckets; ++b) {
    // The bucket's epochs by its definition.
    std::vector<std::size_t> in;
    for (std::size_t i = 0; i < n; ++i) {
      const double f = (x[i] - x.front()) / (x.back() - x.front());
      if (std::min(buckets - 1, static_cast<std::size_t>(f * static_cast<double>(buckets))) == b) in.push_back(i);
    }
    ASSERT_FALSE(in.empty());
    EXPECT_EQ(d.x[2 * b], x[in.front()]);
    EXPECT_EQ(d.x[2 * b + 1], x[in.back()]);
    for (std::size_t s = 0; s < 2; ++s) {
      std::size_t lo = in.front(), hi = in.front();
      while (std::isnan(y[s][lo])) hi = ++lo;
      for (std::size_t i : in) {
        if (std::isnan(y[s][i])) continue;
        if (y[s][i] < y[s][lo]) lo = i;
        if (y[s][i] > y[s][hi]) hi = i;
      }
      EXPECT_EQ(d.y[s][2 * b], y[s][std::min(lo, hi)]) << "bucket " << b << " series " << s;
      EXPECT_EQ(d.y[s][2 * b + 1], y[s][std::max(lo, hi)]) << "bucket " << b << " series " << s;
    }
  }
  // So the extremes of the whole series are drawn.
  EXPECT_EQ(*std::max_element(d.y[0].begin(), d.y[0].end()), *std::max_element(y[0].begin(), y[0].end()));
  EXPECT_EQ(*std::min_element(d.y[0].begin(), d.y[0].end()), *std::min_element(y[0].begin(), y[0].end()));
}

TEST(DisplaySeries, EmptyBucketsOfAGapBreakTheLine) {
  // 0..999 s, nothing from 1000 to 2999 s, 3000..3999 s: 40 buckets of 100 s, 20 of them empty.
  std::vector<double> x;
  for (int i = 0; i < 4000; ++i) {
    if (i < 1000 || i >= 3000) x.push_back(i);
  }
  const std::vector<std::vector<double>> y = {std::vector<double>(x.size(), 1.0)};
  const DisplaySeries d = reduce_for_display(x, y, 40);
  ASSERT_EQ(d.x.size(), 2 * 20 + 1);
  EXPECT_EQ(d.x[20], 0.5 * (999.0 + 3000.0));
  EXPECT_TRUE(std::isnan(d.y[0][20]));
  EXPECT_EQ(std::count_if(d.y[0].begin(), d.y[0].end(), [](double v) { return std::isnan(v); }), 1);
}

TEST(DisplaySeries, ASeriesWithoutValueInABucketIsNaNThere) {
  std::vector<double> x(100), a(100, 2.0), b(100, kNaN);
  for (std::size_t i = 0; i < 100; ++i) x[i] = static_cast<double>(i);
  b[99] = 4.0;
  const DisplaySeries d = reduce_for_display(x, {a, b}, 2);
  ASSERT_EQ(d.x.size(), 4u);
  EXPECT_TRUE(std::isnan(d.y[1][0]) && std::isnan(d.y[1][1]));
  EXPECT_EQ(d.y[1][2], 4.0);
  EXPECT_EQ(d.y[1][3], 4.0);
  EXPECT_EQ(d.y[0], (std::vector<double>{2.0, 2.0, 2.0, 2.0}));
}

TEST(DisplaySeries, MeanPerBucketForTheTrack) {
  std::vector<double> x(1000), lat(1000);
  for (std::size_t i = 0; i < 1000; ++i) {
    x[i] = static_cast<double>(i);
    lat[i] = 0.001 * static_cast<double>(i) + (i % 2 ? 1e-6 : -1e-6);
  }
  lat[5] = kNaN;
  const DisplaySeries d = mean_per_bucket(x, {lat}, 10);
  ASSERT_EQ(d.x.size(), 10u);
  for (std::size_t b = 0; b < 10; ++b) {
    double sx = 0.0, sy = 0.0;
    int n = 0;
    for (std::size_t i = 100 * b; i < 100 * (b + 1); ++i) {
      sx += x[i];
      if (!std::isnan(lat[i])) {
        sy += lat[i];
        ++n;
      }
    }
    EXPECT_DOUBLE_EQ(d.x[b], sx / 100.0);
    EXPECT_NEAR(d.y[0][b], sy / n, 1e-15);
  }
  EXPECT_FALSE(mean_per_bucket(x, {lat}, 1000).reduced);
}

}  // namespace
}  // namespace attcal::report
