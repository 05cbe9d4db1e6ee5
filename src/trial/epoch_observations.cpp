// SPDX-License-Identifier: MIT
#include "attcal/trial/epoch_observations.hpp"

#include <cassert>

#include "attcal/geodesy/local_level.hpp"

namespace attcal::trial {

attitude::EpochObservations epoch_observations(std::span<const io::PositionRecord* const> records,
                                               std::span<const Eigen::Vector3d> bf_m, double survey_sigma_m,
                                               io::BaselineCovariance model) {
  assert(records.size() == bf_m.size() && records.size() >= 1);
  const auto m = static_cast<Eigen::Index>(records.size() - 1);
  const geodesy::LocalLevelFrame ll(records[0]->ecef_m);
  const Eigen::Matrix3d c1 = ll.covariance_to_ll(records[0]->cov_ecef_m2);

  attitude::EpochObservations obs;
  obs.ll_m.resize(3, m);
  obs.bf_m.resize(3, m);
  obs.cov_ll_m2.resize(3 * m, 3 * m);
  const bool correlated = model == io::BaselineCovariance::correlated;
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(i + 1);
    obs.ll_m.col(i) = ll.to_ll(records[k]->ecef_m);
    obs.bf_m.col(i) = bf_m[k] - bf_m[0];
    for (Eigen::Index j = 0; j < m; ++j) {
      obs.cov_ll_m2.block<3, 3>(3 * i, 3 * j) = (i == j || correlated) ? c1 : Eigen::Matrix3d::Zero();
    }
    obs.cov_ll_m2.block<3, 3>(3 * i, 3 * i) += ll.covariance_to_ll(records[k]->cov_ecef_m2);
  }
  obs.cov_bf_m2 = Eigen::MatrixXd::Identity(3 * m, 3 * m) * (survey_sigma_m * survey_sigma_m);
  return obs;
}

}  // namespace attcal::trial
