// SPDX-License-Identifier: MIT
// Issue 6, item 4, the binning itself on synthetic series with known answers: bin edges
// (centred on multiples of the width, heading across north), the statistics per bin, and the
// standard error's use of the autocorrelation.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "attcal/calibration/error_bins.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::calibration {
namespace {

Time at(double s) { return Time::from_calendar({2020, 1, 1, 0, 0, 0.0}, TimeScale::gpst).plus_seconds(s); }

struct Synthetic {
  GnssSeries series;
  std::vector<ComparedEpoch> compared;
  Differences differences() const { return {series, compared}; }
};

/// n epochs at 1 Hz; heading, roll from the callbacks (degrees), difference from `d` (radians).
template <class H, class R, class D>
Synthetic synthetic(std::size_t n, H heading_deg, R roll_deg, D d) {
  Synthetic s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    attitude::MarineAttitude a{deg_to_rad(heading_deg(t)), 0.0, deg_to_rad(roll_deg(t))};
    s.series.time.push_back(at(t));
    s.series.attitude.push_back(a);
    // The sensor off the GNSS attitude by d(t) (to its last bits, which the bins do not see).
    const Eigen::Vector3d x = d(t);
    s.compared.push_back({i, {a.heading_rad + x[0], a.pitch_rad + x[1], a.roll_rad + x[2]}});
  }
  return s;
}

TEST(ErrorBins, HeadingBinsWrapAcrossNorth) {
  // Headings 350..369 (wrapped) in one bin centred on north: [-15, 15).
  const Synthetic s = synthetic(
      20, [](double t) { return std::fmod(350.0 + t, 360.0); }, [](double) { return 0.0; },
      [](double) { return Eigen::Vector3d(1e-4, 0.0, 0.0); });
  const ErrorBins b = bin_errors(s.differences(), s.series, {});
  ASSERT_EQ(b.heading.bins.size(), 1u);
  const ErrorBin& bin = b.heading.bins[0];
  EXPECT_DOUBLE_EQ(bin.centre, 0.0);
  EXPECT_DOUBLE_EQ(bin.low, -15.0);
  EXPECT_EQ(bin.epochs, 20u);
  // Circular mean of 350..9 is 359.5.
  EXPECT_NEAR(bin.variable_mean, 359.5, 1e-9);
  // Each difference is the sensor's heading (the GNSS one + 1e-4, rounded to half a unit in the
  // last place of a heading below 2 pi: 2^-51 rad) less the GNSS one.
  EXPECT_NEAR(bin.heading.mean_rad, 1e-4, std::ldexp(1.0, -51));
  EXPECT_TRUE(b.speed.bins.empty());
  EXPECT_EQ(b.speed.epochs_without_value, 20u);
}

TEST(ErrorBins, SpeedBinsCentredOnWholeKnotsShowALinearError) {
  // Speed 4.6 .. 8.4 kn over 400 epochs, heading error 0.01 rad per kn: each bin's mean is
  // 0.01 times its mean speed exactly (no noise).
  const std::size_t n = 400;
  const Synthetic s = synthetic(
      n, [](double) { return 90.0; }, [](double) { return 0.0; },
      [n](double t) { return Eigen::Vector3d(0.01 * (4.6 + 3.8 * t / static_cast<double>(n)), 0.0, 0.0); });
  std::vector<double> speed;
  for (std::size_t i = 0; i < n; ++i) speed.push_back((4.6 + 3.8 * static_cast<double>(i) / static_cast<double>(n)) * 1852.0 / 3600.0);
  const ErrorBins b = bin_errors(s.differences(), s.series, speed, {}, "test");
  ASSERT_EQ(b.speed.bins.size(), 4u);  // centres 5, 6, 7, 8 kn: [4.5, 5.5) holds 4.6 .. 5.5
  EXPECT_DOUBLE_EQ(b.speed.bins.front().centre, 5.0);
  for (const ErrorBin& bin : b.speed.bins) {
    EXPECT_NEAR(bin.heading.mean_rad, 0.01 * bin.variable_mean, 1e-12);
    EXPECT_GE(bin.variable_mean, bin.low);
    EXPECT_LT(bin.variable_mean, bin.high);
  }
  EXPECT_EQ(b.speed_source, "test");
}

TEST(ErrorBins, StandardErrorUsesTheEffectiveSampleSize) {
  // AR(1) with phi = 0.8 in one bin: n_eff ~ n (1 - phi) / (1 + phi) = n / 9, so se ~ 3 se_white.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> z(0.0, 1e-4);
  const std::size_t n = 20000;
  std::vector<double> x(n);
  double prev = 0.0;
  for (std::size_t i = 0; i < n; ++i) x[i] = prev = 0.8 * prev + z(rng);
  const Synthetic s = synthetic(
      n, [](double) { return 10.0; }, [](double) { return 0.0; },
      [&x](double t) { return Eigen::Vector3d(x[static_cast<std::size_t>(t)], 0.0, 0.0); });
  const ErrorBins b = bin_errors(s.differences(), s.series, {});
  ASSERT_EQ(b.heading.bins.size(), 1u);
  const BinAngleStatistics& h = b.heading.bins[0].heading;
  // Geyer's estimate of tau_int = 9 on 20000 values is within about 10 % (its sd, Sokal's
  // sqrt(2 (2M + 1) / n) tau with M ~ 20 lags: ~9 %); allow 25 %, i.e. 12.5 % on its root.
  EXPECT_NEAR(h.se_rad / h.se_white_rad, 3.0, 3.0 * 0.125);
  EXPECT_NEAR(static_cast<double>(h.n) / h.n_eff, 9.0, 9.0 * 0.25);
}

TEST(ErrorBins, RejectsWidthsThatAreNotPositiveOrDoNotDivide360) {
  const Synthetic s = synthetic(
      3, [](double) { return 0.0; }, [](double) { return 0.0; }, [](double) { return Eigen::Vector3d::Zero().eval(); });
  ErrorBinOptions o;
  o.heading_width_deg = 25.0;
  EXPECT_THROW(bin_errors(s.differences(), s.series, {}, o), std::invalid_argument);
  o = {};
  o.speed_width_kn = 0.0;
  EXPECT_THROW(bin_errors(s.differences(), s.series, {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace attcal::calibration
