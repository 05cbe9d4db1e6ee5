// SPDX-License-Identifier: MIT
#pragma once
// Private to the attitude module. The linearised condition equations of the Gauss-Helmert model
// (gauss_helmert.hpp, eq. 11-16) as the adjustment forms them, for matrices of any size, fixed
// (FixedEpoch) or dynamic.

#include <Eigen/Core>

#include "attcal/attitude/conventions.hpp"

namespace attcal::attitude::internal {

/// Columns 0-2 of *aw: A at the adjusted l's (eq. 12); column 3: w = R l_obs - b_obs (eq. 14
/// with Pope's correction, which for conditions linear in L reduces to the observed l and b).
template <int K, typename AW>
void fill_design(const RotationDerivatives& d, const Eigen::Matrix<double, 3, K>& ll_adjusted,
                 const Eigen::Matrix<double, 3, K>& ll_obs, const Eigen::Matrix<double, 3, K>& bf_obs, AW* aw) {
  for (Eigen::Index k = 0; k < ll_obs.cols(); ++k) {
    const Eigen::Vector3d l = ll_adjusted.col(k);
    auto rows = aw->template middleRows<3>(3 * k);
    rows.col(0).noalias() = d.d_h * l;
    rows.col(1).noalias() = d.d_p * l;
    rows.col(2).noalias() = d.d_r * l;
    rows.col(3).noalias() = d.r * ll_obs.col(k) - bf_obs.col(k);
  }
}

/// Lower triangle of M = Rb C_l Rb^T + C_b, block by block: M_ij = R C_l,ij R^T + C_b,ij.
template <typename Cov>
void fill_m(const Eigen::Matrix3d& r, const Cov& cov_ll, const Cov& cov_bf, Cov* m) {
  const Eigen::Index k = cov_ll.rows() / 3;
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      const Eigen::Matrix3d rc = r * cov_ll.template block<3, 3>(3 * i, 3 * j);
      m->template block<3, 3>(3 * i, 3 * j).noalias() = rc * r.transpose();
      m->template block<3, 3>(3 * i, 3 * j) += cov_bf.template block<3, 3>(3 * i, 3 * j);
    }
  }
}

}  // namespace attcal::attitude::internal
