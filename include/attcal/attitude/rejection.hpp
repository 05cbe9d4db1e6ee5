// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Why an attitude estimator gave no solution for an epoch. Every estimator (direct, closed
/// form, Gauss-Helmert) checks its input the same way, in this order, and reports the first
/// failure; a rejected result carries NaN angles, never a number that could be mistaken for a
/// solution.

#include <string_view>

namespace attcal::attitude {

enum class Rejection {
  none,                 ///< solved
  too_few_antennas,     ///< fewer than 3 antennas (2 baselines)
  degenerate_geometry,  ///< antennas (nearly) collinear in the LL or BF frame, or normal matrix singular
  non_finite_input,     ///< a coordinate or covariance element is NaN or infinite
  bad_covariance,       ///< a covariance is not symmetric positive definite
  inconsistent_sizes,   ///< ll_m, bf_m and the covariances disagree in size
  weak_geometry,        ///< (Gauss-Helmert) an angle's predicted sd above max_angle_sd_rad: N ill conditioned
};

/// Short human text for reports and the `status` column: "ok", "fewer than 3 antennas",
/// "collinear or degenerate antenna geometry", ...
std::string_view to_string(Rejection rejection);

}  // namespace attcal::attitude
