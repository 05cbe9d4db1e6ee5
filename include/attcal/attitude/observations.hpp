// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// One epoch's observations for the attitude estimators (method.md eq. 8): for the antennas
/// i = 2..n (n >= 3), l_i, the coordinates of antenna i in the LL frame at antenna 1 (metres),
/// and b_i, its surveyed BF coordinates relative to antenna 1 (metres). Both are observations
/// with covariances; the two sets are independent of each other (GNSS and the dock survey).
///
/// Stacking order everywhere: baseline k (antenna k + 2) occupies rows 3k..3k+2 as (x, y, z).

#include <Eigen/Core>

namespace attcal::attitude {

struct EpochObservations {
  Eigen::Matrix3Xd ll_m;   ///< column k: l of antenna k + 2, LL frame (x east, y north, z up), m
  Eigen::Matrix3Xd bf_m;   ///< column k: b of antenna k + 2, BF frame (x stbd, y fwd, z up), m
  /// Full covariance of the stacked l's (m^2), 3(n-1) square. Baselines formed from per-antenna
  /// positions correlate through antenna 1: C(l_i, l_j) = C_1 + [i = j] C_i (method.md item 6).
  Eigen::MatrixXd cov_ll_m2;
  /// Full covariance of the stacked b's (m^2), 3(n-1) square.
  Eigen::MatrixXd cov_bf_m2;

  /// Number of baselines, n - 1.
  Eigen::Index baselines() const { return ll_m.cols(); }
};

}  // namespace attcal::attitude
