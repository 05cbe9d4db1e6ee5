// SPDX-License-Identifier: MIT
#include "attcal/core/angle.hpp"

#include <gtest/gtest.h>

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
