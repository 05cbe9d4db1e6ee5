// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The direct solution (method.md eq. 3-7): attitude from antennas 1, 2 and 3 alone, no
/// covariance, no iteration. It gives starting values and a cross-check.
///
/// The paper's eq. 3-7 assume b2 = (0, L12, 0) and b3 in the BF x-y plane: h and p then follow
/// from the direction of u2 = R^T b2 (eq. 4-5, with eq. 5's sign corrected to +, method.md item 1)
/// and r from u3 rotated by R1(p) R3(h) (eq. 6-7). Table 1's antenna 2 is off the BF y axis
/// (method.md item 3), so the same idea is applied in its general, TRIAD form: in each frame an
/// orthonormal triad is built from the baselines to antennas 2 and 3,
///     t1 = g2 / |g2|,   t3 = (g2 x g3) / |g2 x g3|,   t2 = t3 x t1,
/// (g = b in BF, g = l in LL), and R = T_bf T_ll^T with T = [t1 t2 t3] maps the LL triad onto
/// the BF one. With the paper's BF assumptions this reduces to eq. 4-7; for noiseless data it is
/// exact for any surveyed coordinates. Antenna 2's direction is fitted exactly; antenna 3 only
/// fixes the rotation about it, so the solution is not a least-squares one.

#include <Eigen/Core>
#include <limits>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/observations.hpp"
#include "attcal/attitude/rejection.hpp"

namespace attcal::attitude {

struct DirectSolution {
  Rejection rejection = Rejection::none;
  /// Attitude in the paper's convention, radians: h and r in (-pi, pi], p in [-pi/2, pi/2].
  /// NaN when rejected.
  PaperAngles angles{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::quiet_NaN()};
  /// The same attitude as the LL -> BF rotation matrix (b = R l). NaN when rejected.
  Eigen::Matrix3d r_ll_to_bf = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());

  bool ok() const { return rejection == Rejection::none; }
};

/// Direct solution from baselines 0 and 1 of obs (antennas 2 and 3; ll_m in LL, bf_m in BF,
/// metres). The covariances and any further antennas are not used, and not checked. Rejections:
/// too_few_antennas, inconsistent_sizes (ll_m and bf_m column counts differ), non_finite_input
/// (in the two baselines used), degenerate_geometry (the two baselines (nearly) parallel in
/// either frame: spread below 1e-3, see the Gauss-Helmert header).
DirectSolution solve_direct(const EpochObservations& obs);

}  // namespace attcal::attitude
