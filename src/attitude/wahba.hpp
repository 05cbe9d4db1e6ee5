// SPDX-License-Identifier: MIT
#pragma once
// Private to the attitude module: the closed-form solution of Wahba's problem on a checked epoch
// (closed_form.hpp has the mathematics), shared by solve_closed_form and the Gauss-Helmert
// adjustment's start.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "fixed_epoch.hpp"

namespace attcal::attitude::internal {

/// The eigen-decomposition of B^T B serves when its second eigenvalue is at least this fraction of
/// its first (s_2 / s_1 >= 1e-2 for the profile matrix): its eigenvectors then lose at most
/// ~eps / 1e-4 ~ 2e-12 rad (closed_form.hpp).
inline constexpr double kMinEigenRatio = 1e-4;

/// R (LL -> BF) minimising sum_k w_k |b_k - R l_k|^2, w_k = 3 / (tr C_l,kk + tr C_b,kk).
template <int K>
Eigen::Matrix3d wahba_rotation(const FixedEpoch<K>& epoch) {
  Eigen::Matrix3d profile = Eigen::Matrix3d::Zero();
  for (Eigen::Index k = 0; k < epoch.baselines(); ++k) {
    const double variance_sum = epoch.cov_ll_m2.template block<3, 3>(3 * k, 3 * k).trace() +
                                epoch.cov_bf_m2.template block<3, 3>(3 * k, 3 * k).trace();
    profile.noalias() += (3.0 / variance_sum) * epoch.bf_m.col(k) * epoch.ll_m.col(k).transpose();
  }
  // U and V from the eigenvectors of B^T B, descending, where its second eigenvalue is well
  // clear of rounding; the SVD otherwise (closed_form.hpp).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(profile.transpose() * profile);
  if (eig.eigenvalues()[1] >= kMinEigenRatio * eig.eigenvalues()[2]) {
    Eigen::Matrix3d v;
    v.col(0) = eig.eigenvectors().col(2);
    v.col(1) = eig.eigenvectors().col(1);
    v.col(2) = v.col(0).cross(v.col(1));
    Eigen::Matrix3d u;
    u.col(0) = (profile * v.col(0)).normalized();
    u.col(1) = profile * v.col(1);
    u.col(1) = (u.col(1) - u.col(1).dot(u.col(0)) * u.col(0)).normalized();
    u.col(2) = u.col(0).cross(u.col(1));
    return u * v.transpose();
  }
  // A square matrix needs no QR preconditioning before the Jacobi sweeps.
  const Eigen::JacobiSVD<Eigen::Matrix3d, Eigen::NoQRPreconditioner> svd(profile, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  if (u.determinant() * v.determinant() < 0.0) u.col(2) = -u.col(2);
  return u * v.transpose();
}

}  // namespace attcal::attitude::internal
