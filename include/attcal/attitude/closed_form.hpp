// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The closed-form least-squares attitude over all antennas: Wahba's problem (Wahba 1965),
///     minimise  J(R) = sum_k w_k |b_k - R l_k|^2   over rotations R (LL -> BF),
/// solved by the SVD of the attitude profile matrix (Markley 1988, "Attitude determination
/// using vector observations and the singular value decomposition"):
///     B = sum_k w_k b_k l_k^T = U S V^T,   R = U diag(1, 1, det U det V) V^T,
/// the determinant factor making R a proper rotation when B is rank 2 (three antennas, which are
/// always coplanar) or the data are noisy. Where B is well conditioned the decomposition is
/// read from the eigenvectors of B^T B = V S^2 V^T (Eigen's closed form for 3 x 3,
/// SelfAdjointEigenSolver::computeDirect, a fraction of the Jacobi sweeps' cost): with v_1, v_2
/// those of the two largest eigenvalues, u_i = B v_i / s_i (u_2 re-orthogonalised) and the third
/// columns u_1 x u_2 and v_1 x v_2, R = U V^T is the rotation above, never using the smallest
/// singular value, which is zero for three antennas. Its eigenvectors lose eps s_1^2 / s_2^2, so
/// it serves only while s_2 / s_1 >= 1e-2 (wahba.hpp: within ~2e-12 rad of the SVD's R there);
/// a narrower array, whose B has s_2 / s_1 down to the square of its width over its length, goes
/// to the SVD.
///
/// Weights. Baseline k's misclosure b_k - R l_k has covariance R C_l,kk R^T + C_b,kk, whose mean
/// variance per coordinate is s_k^2 = (tr C_l,kk + tr C_b,kk) / 3 (the trace is invariant under
/// R); the weight is w_k = 1 / s_k^2 (1/m^2). Correlations between coordinates and between
/// baselines are ignored: this is the rigorous solution only for isotropic, independent errors.
/// The Gauss-Helmert adjustment (gauss_helmert.hpp) starts from it and uses the full covariance.

#include <Eigen/Core>
#include <limits>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/observations.hpp"
#include "attcal/attitude/rejection.hpp"

namespace attcal::attitude {

struct ClosedFormSolution {
  Rejection rejection = Rejection::none;
  /// Attitude in the paper's convention, radians: h and r in (-pi, pi], p in [-pi/2, pi/2].
  /// NaN when rejected.
  PaperAngles angles{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::quiet_NaN()};
  /// The same attitude as the LL -> BF rotation matrix (b = R l). NaN when rejected.
  Eigen::Matrix3d r_ll_to_bf = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());

  bool ok() const { return rejection == Rejection::none; }
};

/// Closed-form (Wahba, SVD) attitude from all baselines of obs (ll_m in LL, bf_m in BF, metres;
/// covariances in m^2, used for the weights above). The input is checked as for the
/// Gauss-Helmert adjustment: too_few_antennas, inconsistent_sizes, non_finite_input,
/// bad_covariance (either covariance not symmetric positive definite), degenerate_geometry.
ClosedFormSolution solve_closed_form(const EpochObservations& obs);

}  // namespace attcal::attitude
