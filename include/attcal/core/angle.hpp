// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Angle units and wrapping. Inside the library every angle is in radians; degrees and arc
/// seconds appear only at the boundary (files, reports), converted with these functions.

#include <cmath>
#include <numbers>

namespace attcal {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kArcsecPerRad = 3600.0 * 180.0 / std::numbers::pi;

constexpr double deg_to_rad(double deg) { return deg / kDegPerRad; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }
constexpr double arcsec_to_rad(double arcsec) { return arcsec / kArcsecPerRad; }
constexpr double rad_to_arcsec(double rad) { return rad * kArcsecPerRad; }

/// Wraps an angle (radians) into (-pi, pi].
inline double wrap_pi(double rad) {
  if (rad > -kPi && rad <= kPi) return rad;   // what remainder gives for these, without its cost
  double a = std::remainder(rad, 2.0 * kPi);  // [-pi, pi]
  return a == -kPi ? kPi : a;
}

/// Wraps an angle (radians) into [0, 2 pi).
inline double wrap_two_pi(double rad) {
  if (rad >= 0.0 && rad < 2.0 * kPi) return rad;  // what fmod gives for these
  double a = std::fmod(rad, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a >= 2.0 * kPi ? 0.0 : a;
}

/// Wraps an angle (degrees) into (-180, 180].
inline double wrap_180_deg(double deg) {
  double a = std::remainder(deg, 360.0);
  return a == -180.0 ? 180.0 : a;
}

/// Wraps an angle (degrees) into [0, 360).
inline double wrap_360_deg(double deg) {
  double a = std::fmod(deg, 360.0);
  if (a < 0.0) a += 360.0;
  return a >= 360.0 ? 0.0 : a;
}

}  // namespace attcal
