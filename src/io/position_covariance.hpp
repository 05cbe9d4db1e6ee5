// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Turning the standard deviations that position files print into a usable 3x3 covariance:
/// RTKLIB's signed square roots, and the floor that keeps every covariance invertible.

#include <Eigen/Core>

namespace attcal::io::detail {

/// Covariance from a printed "signed square root": RTKLIB writes an off-diagonal covariance c as
/// sign(c) sqrt(|c|) (sqvar() in solution.c), so c = sign(v) v^2. For a standard deviation (v >= 0)
/// this is the variance v^2. Units: metres in, m^2 out.
constexpr double signed_square(double v) { return v < 0.0 ? -v * v : v * v; }

/// What floor_covariance changed.
struct CovarianceFloor {
  bool variances_floored = false;    ///< a diagonal variance was below the floor and raised to it
  bool eigenvalues_floored = false;  ///< after that, an eigenvalue was below the floor and raised
};

/// Conditions a symmetric 3x3 covariance (any frame, m^2) in place:
/// 1. every diagonal variance below floor_m2 is raised to floor_m2 (RTKLIB prints 0.0000 for
///    fixed solutions and reference files);
/// 2. if the matrix then has an eigenvalue below floor_m2 (it is not positive definite, or is
///    nearly singular, as rounded or zeroed columns make it), it is rebuilt from its eigenvectors
///    with those eigenvalues raised to floor_m2. The test is exact and cheap: every principal
///    minor of cov - floor_m2 I must be non-negative; the eigen-decomposition runs only when not.
/// floor_m2 must be positive.
CovarianceFloor floor_covariance(Eigen::Matrix3d& cov, double floor_m2);

}  // namespace attcal::io::detail
