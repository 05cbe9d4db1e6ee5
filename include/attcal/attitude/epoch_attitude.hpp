// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The attitude of one GNSS epoch as the rest of attcal sees it: marine angles with their
/// precision, or the reason the epoch has none.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "attcal/attitude/conventions.hpp"
#include "attcal/time/time.hpp"

namespace attcal::attitude {

struct EpochAttitude {
  Time time;                 ///< the epoch, GPST
  bool solved = false;
  std::string status;        ///< "ok", or why the epoch has no attitude
  MarineAttitude attitude;   ///< marine convention, radians (solved epochs)
  /// A-priori covariance (sigma0 = 1) of marine (heading, pitch, roll), radians^2: the
  /// adjustment's covariance of (h, p, r) with the sign of h turned (heading = -h).
  Eigen::Matrix3d covariance_rad2 = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Square root of the a-posteriori variance factor (1 when the covariances are right).
  double sigma0 = std::numeric_limits<double>::quiet_NaN();
  bool global_test_passed = true;
  int antennas = 0;              ///< antennas used
  std::string excluded_antenna;  ///< antenna removed by data snooping, or empty

  /// Standard deviations of heading, pitch, roll, radians.
  Eigen::Vector3d sd_rad() const { return covariance_rad2.diagonal().cwiseSqrt(); }
};

}  // namespace attcal::attitude
