// SPDX-License-Identifier: MIT
#pragma once
// Domain assertions that know the mathematics: rotations compared by the angle of R1^T R2,
// headings compared across 0/360.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "attcal/attitude/conventions.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::testing {

inline ::testing::AssertionResult RotationNear(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b,
                                               double tol_arcsec) {
  const double angle = rad_to_arcsec(attitude::rotation_angle_between(a, b));
  if (angle <= tol_arcsec) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "rotations differ by " << angle << "\" (tolerance " << tol_arcsec
                                       << "\")";
}

/// Angles (radians) equal modulo 2 pi within a tolerance in arc seconds.
inline ::testing::AssertionResult AngleNear(double a_rad, double b_rad, double tol_arcsec) {
  const double d = rad_to_arcsec(std::abs(wrap_pi(a_rad - b_rad)));
  if (d <= tol_arcsec) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "angles " << rad_to_deg(a_rad) << " and " << rad_to_deg(b_rad)
                                       << " deg differ by " << d << "\" (tolerance " << tol_arcsec << "\")";
}

}  // namespace attcal::testing

#define EXPECT_ROTATION_NEAR(a, b, tol_arcsec) EXPECT_TRUE(::attcal::testing::RotationNear(a, b, tol_arcsec))
#define EXPECT_ANGLE_NEAR(a, b, tol_arcsec) EXPECT_TRUE(::attcal::testing::AngleNear(a, b, tol_arcsec))
