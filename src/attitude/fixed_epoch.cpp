// SPDX-License-Identifier: MIT
#include "fixed_epoch.hpp"

namespace attcal::attitude::internal {

Rejection check_shape(const EpochObservations& obs, bool with_covariance) {
  const Eigen::Index k = obs.baselines();
  if (obs.bf_m.cols() != k) return Rejection::inconsistent_sizes;
  if (k < 2) return Rejection::too_few_antennas;
  if (with_covariance) {
    const Eigen::Index rows = 3 * k;
    if (obs.cov_ll_m2.rows() != rows || obs.cov_ll_m2.cols() != rows || obs.cov_bf_m2.rows() != rows ||
        obs.cov_bf_m2.cols() != rows) {
      return Rejection::inconsistent_sizes;
    }
  }
  return Rejection::none;
}

}  // namespace attcal::attitude::internal
