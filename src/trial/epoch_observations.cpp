// SPDX-License-Identifier: MIT
#include "attcal/trial/epoch_observations.hpp"

#include <cassert>
#include <vector>

#include "attcal/geodesy/local_level.hpp"

namespace attcal::trial {

attitude::EpochObservations epoch_observations(std::span<const io::PositionRecord* const> records,
                                               std::span<const Eigen::Vector3d> bf_m, double survey_sigma_m,
                                               io::BaselineCovariance model, geodesy::Geodetic* antenna1) {
  assert(records.size() == bf_m.size() && records.size() >= 1);
  const auto m = static_cast<Eigen::Index>(records.size() - 1);
  const geodesy::LocalLevelFrame ll(records[0]->ecef_m, io::geodetic_of(*records[0]));
  if (antenna1 != nullptr) *antenna1 = ll.origin_geodetic();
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

attitude::EpochObservations epoch_observations(const GnssEpoch& epoch, std::span<const std::size_t> use,
                                               const AntennaGeometry& geometry, io::BaselineCovariance model,
                                               geodesy::Geodetic* antenna1) {
  assert(!use.empty() && use[0] == 0);
  std::vector<const io::PositionRecord*> records;
  std::vector<Eigen::Vector3d> bf;
  for (const std::size_t a : use) {
    records.push_back(epoch.antenna[a]);
    bf.push_back(geometry.bf_m[a]);
  }
  if (epoch.baseline_covariance_ecef_m2 == nullptr) {
    return epoch_observations(records, bf, geometry.survey_sigma_m, model, antenna1);
  }

  const auto m = static_cast<Eigen::Index>(use.size() - 1);
  const geodesy::LocalLevelFrame ll(records[0]->ecef_m, io::geodetic_of(*records[0]));
  if (antenna1 != nullptr) *antenna1 = ll.origin_geodetic();
  const Eigen::MatrixXd& c = *epoch.baseline_covariance_ecef_m2;
  attitude::EpochObservations obs;
  obs.ll_m.resize(3, m);
  obs.bf_m.resize(3, m);
  obs.cov_ll_m2.resize(3 * m, 3 * m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(i + 1);
    obs.ll_m.col(i) = ll.to_ll(records[k]->ecef_m);
    obs.bf_m.col(i) = bf[k] - bf[0];
    const auto row = static_cast<Eigen::Index>(3 * (use[k] - 1));
    for (Eigen::Index j = 0; j < m; ++j) {
      const auto col = static_cast<Eigen::Index>(3 * (use[static_cast<std::size_t>(j + 1)] - 1));
      obs.cov_ll_m2.block<3, 3>(3 * i, 3 * j) = ll.covariance_to_ll(c.block<3, 3>(row, col));
    }
  }
  obs.cov_ll_m2 = (0.5 * (obs.cov_ll_m2 + obs.cov_ll_m2.transpose())).eval();  // eval: no aliasing
  obs.cov_bf_m2 = Eigen::MatrixXd::Identity(3 * m, 3 * m) * (geometry.survey_sigma_m * geometry.survey_sigma_m);
  return obs;
}

}  // namespace attcal::trial
