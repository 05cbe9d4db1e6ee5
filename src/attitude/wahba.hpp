// SPDX-License-Identifier: MIT
#pragma once
// Private to the attitude module: the closed-form solution of Wahba's problem on a checked epoch
// (closed_form.hpp has the mathematics), shared by solve_closed_form and the Gauss-Helmert
// adjustment's start.

#include <Eigen/Core>
#include <Eigen/SVD>

#include "fixed_epoch.hpp"

namespace attcal::attitude::internal {

/// R (LL -> BF) minimising sum_k w_k |b_k - R l_k|^2, w_k = 3 / (tr C_l,kk + tr C_b,kk).
template <int K>
Eigen::Matrix3d wahba_rotation(const FixedEpoch<K>& epoch) {
  Eigen::Matrix3d profile = Eigen::Matrix3d::Zero();
  for (Eigen::Index k = 0; k < epoch.baselines(); ++k) {
    const double variance_sum = epoch.cov_ll_m2.template block<3, 3>(3 * k, 3 * k).trace() +
                                epoch.cov_bf_m2.template block<3, 3>(3 * k, 3 * k).trace();
    profile.noalias() += (3.0 / variance_sum) * epoch.bf_m.col(k) * epoch.ll_m.col(k).transpose();
  }
  // A square matrix needs no QR preconditioning before the Jacobi sweeps.
  const Eigen::JacobiSVD<Eigen::Matrix3d, Eigen::NoQRPreconditioner> svd(profile, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  if (u.determinant() * v.determinant() < 0.0) u.col(2) = -u.col(2);
  return u * v.transpose();
}

}  // namespace attcal::attitude::internal
