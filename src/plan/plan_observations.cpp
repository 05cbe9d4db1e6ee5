// SPDX-License-Identifier: MIT
#include "attcal/plan/plan_observations.hpp"

#include <vector>

#include "attcal/geodesy/geodetic.hpp"
#include "attcal/geodesy/local_level.hpp"
#include "attcal/io/position_record.hpp"
#include "attcal/trial/epoch_observations.hpp"

namespace attcal::plan {

attitude::EpochObservations plan_observations(const PlanModel& model,
                                              const attitude::PaperAngles& angles) {
  const Eigen::Vector3d origin = geodesy::ecef_from_geodetic({0.0, 0.0, 0.0});
  const geodesy::LocalLevelFrame ll(origin);
  const Eigen::Matrix3d ecef_from_ll = ll.ll_from_ecef().transpose();
  const Eigen::Matrix3d ll_from_bf = attitude::rotation_ll_to_bf(angles).transpose();
  const Eigen::Matrix3d cov_enu = model.gnss_sigma_enu_m.cwiseAbs2().asDiagonal();
  const Eigen::Matrix3d cov_ecef = ecef_from_ll * cov_enu * ecef_from_ll.transpose();

  std::vector<io::PositionRecord> records(model.bf_m.size());
  std::vector<const io::PositionRecord*> pointers;
  for (std::size_t i = 0; i < records.size(); ++i) {
    records[i].ecef_m = origin + ecef_from_ll * (ll_from_bf * (model.bf_m[i] - model.bf_m[0]));
    records[i].cov_ecef_m2 = cov_ecef;
    records[i].quality = io::PositionQuality::fixed;
    pointers.push_back(&records[i]);
  }
  return trial::epoch_observations(pointers, model.bf_m, model.survey_sigma_m, model.covariance);
}

}  // namespace attcal::plan
