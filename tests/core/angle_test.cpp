// SPDX-License-Identifier: MIT
#include "attcal/core/angle.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace attcal {
namespace {

TEST(Angle, UnitConversionsRoundTrip) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_arcsec(arcsec_to_rad(17.25)), 17.25);
  EXPECT_DOUBLE_EQ(rad_to_arcsec(deg_to_rad(1.0)), 3600.0);
}

TEST(Angle, WrapPiIsHalfOpenAtMinusPi) {
  EXPECT_DOUBLE_EQ(wrap_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), kPi);
  EXPECT_NEAR(wrap_pi(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_pi(-7.0), -7.0 + 2.0 * kPi, 1e-15);
}

TEST(Angle, WrapTwoPiStaysInRange) {
  EXPECT_DOUBLE_EQ(wrap_two_pi(0.0), 0.0);
  EXPECT_NEAR(wrap_two_pi(-0.1), 2.0 * kPi - 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(wrap_two_pi(2.0 * kPi), 0.0);
  EXPECT_LT(wrap_two_pi(-1e-18), 2.0 * kPi);
}

// The in-range shortcuts of wrap_pi and wrap_two_pi return exactly what the general formulas
// (remainder, fmod) give, at the ends of the ranges, their neighbours and signed zeros too.
TEST(Angle, WrapShortcutsAgreeBitForBitWithTheGeneralFormulas) {
  const auto by_remainder = [](double x) {
    const double a = std::remainder(x, 2.0 * kPi);
    return a == -kPi ? kPi : a;
  };
  const auto by_fmod = [](double x) {
    double a = std::fmod(x, 2.0 * kPi);
    if (a < 0.0) a += 2.0 * kPi;
    return a >= 2.0 * kPi ? 0.0 : a;
  };
  std::vector<double> xs = {0.0, -0.0, 1e-300, -1e-300, 1.0, -1.0, 3.0, -3.0, 6.0, 7.0, -7.0, 1e6};
  for (double edge : {kPi, -kPi, 2.0 * kPi, -2.0 * kPi}) {
    xs.push_back(edge);
    xs.push_back(std::nextafter(edge, 0.0));
    xs.push_back(std::nextafter(edge, 10.0 * edge));
  }
  for (int i = -2000; i <= 2000; ++i) xs.push_back(i * 0.00314159);
  for (double x : xs) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(wrap_pi(x)), std::bit_cast<std::uint64_t>(by_remainder(x))) << x;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(wrap_two_pi(x)), std::bit_cast<std::uint64_t>(by_fmod(x))) << x;
  }
  EXPECT_TRUE(std::isnan(wrap_pi(std::nan(""))));
  EXPECT_TRUE(std::isnan(wrap_two_pi(std::nan(""))));
}

TEST(Angle, HeadingDifferencesWrapAcrossNorth) {
  EXPECT_DOUBLE_EQ(wrap_180_deg(359.5 - 0.5), -1.0);
  EXPECT_DOUBLE_EQ(wrap_180_deg(0.5 - 359.5), 1.0);
  EXPECT_DOUBLE_EQ(wrap_180_deg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap_180_deg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap_360_deg(-0.25), 359.75);
  EXPECT_DOUBLE_EQ(wrap_360_deg(360.0), 0.0);
}

}  // namespace
}  // namespace attcal
