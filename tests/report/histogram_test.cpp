// SPDX-License-Identifier: MIT
// Histograms against numpy.histogram(values, bins="fd" / "sturges") (numpy 1.24, Debian 12), whose
// quartiles are the same type 7 and whose last bin is closed the same way.
#include "attcal/report/histogram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace attcal::report {
namespace {

TEST(Histogram, FreedmanDiaconisOnOneToHundredAsNumpy) {
  // IQR 75.25 - 25.75 = 49.5, h = 99 / 100^(1/3) = 21.33, ceil(99 / 21.33) = 5 bins.
  std::vector<double> v(100);
  std::iota(v.begin(), v.end(), 1.0);
  const Histogram h = histogram(v);
  const std::vector<double> edges = {1.0, 20.8, 40.6, 60.4, 80.2, 100.0};
  ASSERT_EQ(h.edges.size(), edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) EXPECT_NEAR(h.edges[k], edges[k], 1e-12);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{20, 20, 20, 20, 20}));
}

TEST(Histogram, CountsAsNumpyOnAnIrregularSample) {
  // i = 0..1499, x = ((i^2 * 7919) mod 1009) / 8 + (i mod 7) / 4: exact binary fractions.
  std::vector<double> v;
  for (long long i = 0; i < 1500; ++i) v.push_back(static_cast<double>((i * i * 7919) % 1009) / 8.0 + static_cast<double>(i % 7) * 0.25);
  const Histogram h = histogram(v);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{94, 130, 132, 126, 122, 136, 122, 130, 120, 137, 121, 130}));
  EXPECT_EQ(h.edges.front(), 0.0);
  EXPECT_EQ(h.edges.back(), 125.0);
}

TEST(Histogram, ZeroInterquartileRangeFallsBackToSturges) {
  const std::vector<double> v = {0, 0, 0, 0, 0, 0, 0, 1};
  const Histogram h = histogram(v);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{7, 0, 0, 1}));  // numpy bins="sturges": ceil(log2 8) + 1
  EXPECT_EQ(h.edges, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
}

TEST(Histogram, AnOutlierIsHeldToTheMostBins) {
  // numpy gives 233 bins of 0.215 here; the page holds them to kMaxHistogramBins.
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i * 0.01);
  v.push_back(50.0);
  const Histogram h = histogram(v);
  EXPECT_EQ(h.counts.size(), kMaxHistogramBins);
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), std::size_t{0}), v.size());
  EXPECT_EQ(h.counts.back(), 1u);
}

TEST(Histogram, EveryValueInTheBinItsEdgesSay) {
  std::vector<double> v;
  for (int i = 0; i < 5000; ++i) v.push_back(std::sin(0.37 * i) * 40.0 + std::cos(0.011 * i) * 5.0);
  v.push_back(std::numeric_limits<double>::quiet_NaN());
  const Histogram h = histogram(v);
  std::vector<std::size_t> brute(h.counts.size(), 0);
  for (double x : v) {
    if (std::isnan(x)) continue;
    std::size_t k = 0;
    while (k + 1 < h.counts.size() && !(x < h.edges[k + 1])) ++k;
    ASSERT_GE(x, h.edges[k]);
    ++brute[k];
  }
  EXPECT_EQ(h.counts, brute);
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), std::size_t{0}), v.size() - 1);
}

TEST(Histogram, DegenerateSamples) {
  EXPECT_TRUE(histogram(std::vector<double>{}).edges.empty());
  EXPECT_TRUE(histogram(std::vector<double>{std::numeric_limits<double>::quiet_NaN()}).counts.empty());
  const Histogram same = histogram(std::vector<double>{2.5, 2.5, 2.5});
  EXPECT_EQ(same.counts, (std::vector<std::size_t>{3}));
  EXPECT_EQ(same.edges, (std::vector<double>{2.5, 2.5}));
}

}  // namespace
}  // namespace attcal::report
